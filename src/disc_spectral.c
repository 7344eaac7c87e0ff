/* src/disc_spectral.c — Chebyshev-U collocation with the Cauchy part exact and the
 * exponential kernel integrated against the basis (product integration),
 * reduced by the problem's symmetry.
 *
 * The punch is symmetric, so p* is even: p*(s) = sqrt(1-s^2) sum_{k<K} c_k U_{2k}(s)
 * (the odd coefficients, and the paper's regularising gamma0n, vanish; MATH.md §4).
 * With s = cos(th), p*(cos th) = sum_k c_k sin((2k+1) th), and
 *
 *   (1/pi) PV int sqrt(1-e^2) U_j(e)/(s-e) de = T_{j+1}(s)      (exact),
 *   int p* = (pi/2) c_0                                           (24),
 *   p*(+-1) = 0                                                   (25, built in),
 *
 *   G_k(s) = int_0^pi sin(ph) sin((2k+1) ph) sgn(s - cos ph) exp(-|s - cos ph|/alpha0) dph.
 *
 * Both sides of the equation are odd in s, so it is collocated at the K
 * positive zeros of T_{2K}, s_i = cos((2i+1) pi/(4K)) — the points of the
 * unreduced scheme of degree 2K-1, at which the Cauchy images T_1, T_3, ...
 * are discretely orthogonal (a well-conditioned Hertz block):
 *
 *   sum_k c_k [T_{2k+1}(s_i) + beta0 G_k(s_i)] - (2/pi) lam s_i = 0,   (pi/2) c_0 = 1.
 *
 * Against the unreduced scheme this quarters the assembly and cuts the LU
 * by eight, with the same solution.
 *
 * The kernel jumps at e = s_i but is separable on either side of the jump:
 * exp(-|s - e|/alpha0) = exp(-(e - s)/alpha0) for e > s, so the part of G_k
 * from above s_i obeys
 *
 *   U_k(s_i) = exp(-(s_{i-1} - s_i)/alpha0) U_k(s_{i-1}) + (integral over [s_i, s_{i-1}]),
 *
 * and likewise the part from below, swept the other way.  The panels between
 * consecutive points (angles (2j+1) pi/(4K), half a wavelength of the highest
 * basis function) are integrated by 12-point Gauss–Legendre
 * (gsl_integration_glfixed), graded geometrically towards both ends when
 * alpha0 is below the panel's width (the kernel is then a boundary layer of
 * width alpha0, MATH.md §4).  Every factor is at most 1, so the sweeps are
 * stable for any alpha0, and the assembly costs O(K^2) nodes-times-modes
 * instead of O(K^3) for integrating every row separately.  Every panel's
 * integrand is analytic, so the quadrature error is at rounding level; what
 * limits the convergence is the solution itself: phi = p* / sqrt(1-s^2)
 * carries (1-s) log(1-s) terms at the edges (MATH.md §4), so lam converges
 * like K^-4 (tests/test_schemes.c).
 *
 * Resolution n = K (number of coefficients); unknowns x[0..K-1] = c_k, x[K] = lam.
 */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_integration.h>

#include "discretisation.h"
#include "impcontact.h"

#define GL_POINTS 12
#define PANEL_CUTS 64 /* graded cuts per panel end: alpha down to 2^-64 of the width */

typedef struct {
  double *s, *th;      /* collocation points and their angles */
  double gx[GL_POINTS], gw[GL_POINTS]; /* Gauss–Legendre on [-1, 1] */
  double *row, *drow;  /* sweep accumulators (N) */
  double ph[(2 * PANEL_CUTS + 1) * GL_POINTS], w[(2 * PANEL_CUTS + 1) * GL_POINTS]; /* panel nodes */
} spec_state;

static int spec_init(ic_disc *d) {
  size_t N = d->n;
  spec_state *st = calloc(1, sizeof *st);
  if (!st) return IC_ENOMEM;
  st->s = malloc(N * sizeof(double));
  st->th = malloc(N * sizeof(double));
  st->row = malloc(N * sizeof(double));
  st->drow = malloc(N * sizeof(double));
  gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc(GL_POINTS);
  if (!st->s || !st->th || !st->row || !st->drow || !gl) {
    free(st->s), free(st->th), free(st->row), free(st->drow), free(st);
    if (gl) gsl_integration_glfixed_table_free(gl);
    return IC_ENOMEM;
  }
  for (size_t q = 0; q < GL_POINTS; q++) gsl_integration_glfixed_point(-1, 1, q, &st->gx[q], &st->gw[q], gl);
  gsl_integration_glfixed_table_free(gl);
  for (size_t i = 0; i < N; i++) {
    st->th[i] = (double)(2 * i + 1) * M_PI / (double)(4 * N);
    st->s[i] = cos(st->th[i]);
  }
  d->state = st;
  d->m = N + 1;
  return IC_OK;
}

static void spec_release(ic_disc *d) {
  spec_state *st = d->state;
  free(st->s), free(st->th), free(st->row), free(st->drow), free(st);
}

static int spec_constant(const ic_disc *d, double *M0, double *b) {
  const spec_state *st = d->state;
  size_t N = d->n, m = d->m;
  memset(M0, 0, m * m * sizeof(double));
  memset(b, 0, m * sizeof(double));
  for (size_t k = 0; k < N; k++)
    for (size_t i = 0; i < N; i++) M0[i + k * m] = cos((double)(2 * k + 1) * st->th[i]);
  for (size_t i = 0; i < N; i++) M0[i + N * m] = -2.0 / M_PI * st->s[i];
  M0[N + 0 * m] = M_PI / 2.0;
  b[N] = 1.0;
  return IC_OK;
}

/* Nodes and weights of the panel [a, b] (angles), graded towards both ends
 * in e = cos(angle) on the scale alpha: sub-panels of widths alpha, 2 alpha,
 * 4 alpha, ... from each end, so that the kernel varies by at most a factor
 * e^(2^k) over a sub-panel where it is already below e^(-2^k).  The weight
 * includes the Jacobian and the sin(angle) of sqrt(1-e^2). */
static size_t panel_nodes(const spec_state *st, double a, double b, double alpha, double *ph,
                          double *w) {
  double ea = cos(a), eb = cos(b), width = ea - eb;
  double cuts[2 * PANEL_CUTS + 2];
  size_t nc = 0;
  cuts[nc++] = a;
  if (width > 4.0 * alpha) {
    double lo[PANEL_CUTS], hi[PANEL_CUTS];
    size_t nl = 0;
    for (double dist = alpha; dist < 0.5 * width && nl < PANEL_CUTS; dist *= 2.0) {
      lo[nl] = acos(ea - dist);
      hi[nl] = acos(eb + dist);
      nl++;
    }
    for (size_t k = 0; k < nl; k++) cuts[nc++] = lo[k];
    for (size_t k = nl; k-- > 0;) cuts[nc++] = hi[k];
  }
  cuts[nc++] = b;
  size_t n = 0;
  for (size_t c = 0; c + 1 < nc; c++) {
    double half = 0.5 * (cuts[c + 1] - cuts[c]), mid = 0.5 * (cuts[c + 1] + cuts[c]);
    for (size_t q = 0; q < GL_POINTS; q++) {
      ph[n] = mid + half * st->gx[q];
      w[n] = half * st->gw[q] * sin(ph[n]);
      n++;
    }
  }
  return n;
}

/* Add to acc (and dacc) the panel [a, b]'s contribution sum_q w_q exp(-z_q/alpha)
 * sin((2k+1) ph_q), z_q = sign (cos ph_q - s) >= 0, for k < K. */
static void panel_add(spec_state *st, size_t K, double a, double b, double s, double sign,
                      double alpha, double *acc, double *dacc) {
  size_t nq = panel_nodes(st, a, b, alpha, st->ph, st->w);
  for (size_t q = 0; q < nq; q++) {
    double z = sign * (cos(st->ph[q]) - s);
    if (z < 0) z = 0; /* rounding at the panel's own end */
    double wk = st->w[q] * exp(-z / alpha), dwk = wk * z;
    if (wk == 0.0) continue;
    /* sin((2k+3) ph) = 2 cos(2 ph) sin((2k+1) ph) - sin((2k-1) ph) */
    double c2 = 2.0 * cos(2.0 * st->ph[q]), sc = sin(st->ph[q]), sp = -sc;
    if (dacc)
      for (size_t k = 0; k < K; k++) {
        acc[k] += wk * sc;
        dacc[k] += dwk * sc;
        double nx = c2 * sc - sp;
        sp = sc;
        sc = nx;
      }
    else
      for (size_t k = 0; k < K; k++) {
        acc[k] += wk * sc;
        double nx = c2 * sc - sp;
        sp = sc;
        sc = nx;
      }
  }
}

/* The sweeps: breakpoints th_j = (2j+1) pi/(4K), j = 0..2K-1 (the zeros of
 * T_2K, of which j < K are the collocation points), plus 0 and pi. */
static int spec_kernel(const ic_disc *d, double alpha0, double *K, double *dK) {
  spec_state *st = d->state;
  size_t N = d->n, m = d->m;
  memset(K, 0, m * m * sizeof(double));
  if (dK) memset(dK, 0, m * m * sizeof(double));
  if (!(alpha0 > 0)) return IC_OK; /* alpha0 = 0: the kernel term vanishes */
  double *U = st->row, *U1 = dK ? st->drow : NULL;
  double a2 = alpha0 * alpha0;
  /* from above (e > s, sgn(s - e) = -1), sweeping down in e */
  memset(U, 0, N * sizeof(double));
  if (U1) memset(U1, 0, N * sizeof(double));
  for (size_t i = 0; i < N; i++) {
    if (i > 0) {
      double delta = st->s[i - 1] - st->s[i], rho = exp(-delta / alpha0);
      for (size_t k = 0; k < N; k++) {
        if (U1) U1[k] = rho * (U1[k] + delta * U[k]);
        U[k] *= rho;
      }
    }
    panel_add(st, N, i ? st->th[i - 1] : 0.0, st->th[i], st->s[i], +1.0, alpha0, U, U1);
    for (size_t k = 0; k < N; k++) {
      K[i + k * m] = -U[k];
      if (dK) dK[i + k * m] = -U1[k] / a2;
    }
  }
  /* from below (e < s, sgn = +1), sweeping up in e from e = -1 */
  memset(U, 0, N * sizeof(double));
  if (U1) memset(U1, 0, N * sizeof(double));
  for (size_t j = 2 * N; j-- > 0;) {
    double thj = (double)(2 * j + 1) * M_PI / (double)(4 * N), sj = cos(thj);
    double thn = j + 1 < 2 * N ? (double)(2 * j + 3) * M_PI / (double)(4 * N) : M_PI;
    if (j + 1 < 2 * N) {
      double delta = sj - cos(thn), rho = exp(-delta / alpha0);
      for (size_t k = 0; k < N; k++) {
        if (U1) U1[k] = rho * (U1[k] + delta * U[k]);
        U[k] *= rho;
      }
    }
    panel_add(st, N, thj, thn, sj, -1.0, alpha0, U, U1);
    if (j < N)
      for (size_t k = 0; k < N; k++) {
        K[j + k * m] += U[k];
        if (dK) dK[j + k * m] += U1[k] / a2;
      }
  }
  return IC_OK;
}

static double spec_pressure(const ic_disc *d, const double *x, double s) {
  size_t N = d->n;
  if (fabs(s) >= 1) return 0.0;
  double th = acos(s), c2 = 2.0 * cos(2.0 * th), sc = sin(th), sp = -sc, sum = 0.0;
  for (size_t k = 0; k < N; k++) {
    sum += x[k] * sc;
    double nx = c2 * sc - sp;
    sp = sc;
    sc = nx;
  }
  return sum;
}

const ic_disc_type ic_disc_spectral = {
    .name = "spectral",
    .order = 4.0,
    .extrapolate = 1,
    .n_min = 2,
    .n_max = 4096,
    .init = spec_init,
    .release = spec_release,
    .constant_part = spec_constant,
    .kernel_part = spec_kernel,
    .pressure = spec_pressure,
};
