/* src/level/complete.c — complete contact of a flat punch with sharp corners (punch.profile = flat,
 * punch.R = 0): the contact is the whole flat, |x| <= b, and the pressure is square-root
 * singular at both corners (doc/theory.md, "Complete contact of a sharp flat").
 *
 * With the width fixed at b, s = x/b and p*(s) = b p(b s)/P, the flat face (g' = 0, no tilt)
 * gives the homogeneous form of the contact equation (24),
 *
 *   (1/pi) PV int p*(e)/(s-e) de + beta0 int p*(e) sgn(s-e) e^{-|s-e|/alpha0} de = 0,
 *   int p* = 1,
 *
 * alpha0 and beta0 evaluated at a0 = b.  There is no end condition (25): the solution is
 * sought in the class with inverse-square-root ends,
 *
 *   p*(s) = (1/sqrt(1-s^2)) sum_j c_j T_j(s),   j = 0, 2, 4, ... (symmetric),
 *
 * in which (1/pi) PV int T_j(e)/(sqrt(1-e^2) (s-e)) de = -U_{j-1}(s) for j >= 1 and 0 for
 * j = 0 (the sign convention of (1/pi) PV int sqrt(1-e^2) U_j(e)/(s-e) de = T_{j+1}(s) that
 * the schemes use), and int p* = pi c_0.  So c_0 = 1/pi, and on a plane boundary (beta0 = 0)
 * p* = 1/(pi sqrt(1-s^2)), p = P/(pi sqrt(b^2-x^2)).  The layer's term of mode j is
 *
 *   K_j(s) = int_0^pi cos(j phi) sgn(s - cos phi) e^{-|s - cos phi|/alpha0} dphi,
 *
 * smooth in phi but for the kink at phi = acos(s): composite Gauss-Legendre on each side,
 * graded toward the kink on the scale alpha0 of the exponential.  The odd equation is collocated at the m - 1 zeros of T_{2m-2} in (0, 1) for the
 * m - 1 unknowns c_2, ..., c_{2m-2}: a dense system, factored by UMFPACK (linsolve.h).
 *
 * Outputs: the edge coefficient C = lim_{|x| -> b} sqrt(b^2 - x^2) p(x) = P sum_j c_j
 * (C/P = 1/pi on a plane boundary; the stress intensity of the corner in the convention
 * p ~ K/sqrt(2 pi r), r = b - |x|, is K = C sqrt(pi/b)), and the centre pressure
 * p(0) = (P/b) p*(0).  Both are judged by the ladder m = 8, 12, 16, 24, ...: the
 * estimate of the last level is its difference from the level before, scaled by the
 * observed ratio of successive differences (an algebraic or geometric rate alike).
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "impcontact.h"
#include "level/complete.h"
#include "linalg/linsolve.h"
#include "util/util.h"

/* int_lo^hi cos(j phi) e^{-|s - cos phi|/alpha0} dphi for j = 0, 2, ..., 2(m-1), added into
 * K with the sign sg: composite Gauss-Legendre (GSL's nodes, 20 per panel) on panels graded
 * geometrically away from the kink at `kink` (lo or hi) on the decay's scale, and no longer
 * than the highest mode's half period, so that every panel sees a smooth integrand. */
static void kernel_side(double s, double alpha0, size_t m, double lo, double hi, double kink, double sg,
                        const gsl_integration_glfixed_table *gl, double *K) {
  double L = hi - lo;
  if (!(L > 0)) return;
  double sk = sin(kink), scale = alpha0 / fmax(sk, sqrt(alpha0)); /* the decay's width in phi */
  double hmax = fmin(0.25, 3.0 / (double)(2 * m));
  double h = fmin(fmin(0.25 * scale, hmax), L), at = 0.0;
  while (at < L) {
    double step = fmin(h, L - at);
    double a = kink == lo ? lo + at : hi - at - step, b = a + step;
    for (size_t q = 0; q < gl->n; q++) {
      double x, w;
      gsl_integration_glfixed_point(a, b, q, &x, &w, gl);
      double wexp = sg * w * exp(-fabs(s - cos(x)) / alpha0);
      /* cos(2q x) by the recurrence of cos(k x) in steps of 2 */
      double c2 = cos(2.0 * x), cprev = c2, ccur = 1.0; /* cos(-2x), cos(0) */
      for (size_t j = 0; j < m; j++) {
        K[j] += wexp * ccur;
        double cnext = 2.0 * c2 * ccur - cprev;
        cprev = ccur, ccur = cnext;
      }
    }
    at += step;
    h = fmin(2.0 * h, hmax);
  }
}

/* K_j(s) of the header, for j = 0, 2, ..., 2(m-1), into K[0..m-1]. */
static void kernel_row(double s, double alpha0, size_t m, const gsl_integration_glfixed_table *gl, double *K) {
  double phis = acos(s);
  memset(K, 0, m * sizeof *K);
  kernel_side(s, alpha0, m, 0.0, phis, phis, -1.0, gl, K);
  kernel_side(s, alpha0, m, phis, M_PI, phis, 1.0, gl, K);
}

int ic_complete_coefficients(double alpha0, double beta0, size_t m, double *c) {
  if (m < 1) return IC_EINVAL;
  memset(c, 0, m * sizeof *c);
  c[0] = 1.0 / M_PI;
  if (m == 1 || beta0 == 0.0) return IC_OK;
  size_t nu = m - 1; /* unknowns c_2 .. c_{2m-2} */
  /* dense column-major nu*nu, factored by UMFPACK like every other system (linsolve.h) */
  double *A = malloc((nu * nu + 2 * nu + m) * sizeof(double));
  double *rhs = A ? A + nu * nu : NULL, *x = A ? rhs + nu : NULL, *K = A ? x + nu : NULL;
  gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc(20);
  ic_lu *lu = NULL;
  int st = (A && gl) ? ic_lu_new(&lu, nu) : IC_ENOMEM;
  for (size_t i = 0; st == IC_OK && i < nu; i++) {
    /* the zeros of T_{2m-2} in (0, 1) */
    double th = (double)(2 * i + 1) * M_PI / (double)(4 * nu);
    double s = cos(th);
    kernel_row(s, alpha0, m, gl, K);
    for (size_t q = 1; q < m; q++) {
      /* U_{2q-1}(cos th) = sin(2q th)/sin th */
      double U = sin((double)(2 * q) * th) / sin(th);
      A[i + (q - 1) * nu] = -U + beta0 * K[q];
    }
    rhs[i] = -c[0] * beta0 * K[0];
  }
  double rcond;
  if (st == IC_OK && (ic_lu_factor(lu, A, &rcond) || ic_lu_solve(lu, rhs, x))) st = IC_ESING;
  for (size_t q = 1; st == IC_OK && q < m; q++) {
    c[q] = x[q - 1];
    if (!isfinite(c[q])) st = IC_ESING;
  }
  ic_lu_free(lu);
  if (gl) gsl_integration_glfixed_table_free(gl);
  free(A);
  return st;
}

double ic_complete_edge(const double *c, size_t m) {
  double e = 0.0;
  for (size_t q = m; q-- > 0;) e += c[q];
  return e;
}

double ic_complete_pstar(const double *c, size_t m, double s) {
  if (fabs(s) > 1.0) return 0.0;
  if (fabs(s) == 1.0) return INFINITY;
  double th = acos(s), sum = 0.0;
  for (size_t q = m; q-- > 0;) sum += c[q] * cos((double)(2 * q) * th);
  return sum / sqrt(1.0 - s * s);
}

/* The ladder's resolutions: about 1.5x apart. */
void ic_complete_free(ic_complete *cc) {
  free(cc->c);
  memset(cc, 0, sizeof *cc);
}
