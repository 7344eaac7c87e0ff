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
 * The kernel jumps at e = s_i, so G_k is integrated piecewise: the range is
 * split at ph_i = acos(s_i), graded towards it on the scale alpha0 (the kernel
 * is a boundary layer of width alpha0, MATH.md §4), cut where the kernel has
 * decayed below 1e-18 relative, and each piece short enough for the
 * oscillation of sin((2K-1) ph) is integrated by fixed Gauss–Legendre
 * (gsl_integration_glfixed).  Every piece's integrand is analytic, so the
 * quadrature error is at rounding level; what limits the convergence is the
 * solution itself: phi = p* / sqrt(1-s^2) carries (1-s) log(1-s) terms at the
 * edges (MATH.md §4), so lam converges like K^-4 (tests/test_schemes.c).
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

#define GL_POINTS 24
#define KERNEL_CUT 41.5 /* exp(-41.5) ~ 1e-18 */

typedef struct {
  double *s, *th;      /* collocation points and their angles */
  double gx[GL_POINTS], gw[GL_POINTS]; /* Gauss–Legendre on [-1, 1] */
  double *row, *drow;  /* scratch rows (N) */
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

/* Accumulate sum over Gauss nodes in [a, b] (angles) of
 * w * sin(ph) * sign * exp(-|s - cos ph|/alpha) * sin((2k+1) ph) into row (and drow).
 * The recurrence runs for all nodes of the piece side by side: independent
 * chains the compiler can vectorise, instead of one latency-bound chain. */
static void integrate_piece(const spec_state *st, size_t N, double s, double alpha, double sign,
                            double a, double b, double *row, double *drow) {
  double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double kw[GL_POINTS], dkw[GL_POINTS], c2[GL_POINTS], sc[GL_POINTS], sp[GL_POINTS];
  for (size_t q = 0; q < GL_POINTS; q++) {
    double ph = mid + half * st->gx[q];
    double z = fabs(s - cos(ph));
    double e = exp(-z / alpha);
    kw[q] = half * st->gw[q] * sin(ph) * sign * e;
    dkw[q] = kw[q] * z / (alpha * alpha);
    /* sin((2k+3) ph) = 2 cos(2 ph) sin((2k+1) ph) - sin((2k-1) ph) */
    c2[q] = 2.0 * cos(2.0 * ph);
    sc[q] = sin(ph);
    sp[q] = -sc[q];
  }
  for (size_t k = 0; k < N; k++) {
    double acc = 0.0, dacc = 0.0;
    for (size_t q = 0; q < GL_POINTS; q++) {
      acc += kw[q] * sc[q];
      dacc += dkw[q] * sc[q];
      double nx = c2[q] * sc[q] - sp[q];
      sp[q] = sc[q];
      sc[q] = nx;
    }
    row[k] += acc;
    if (drow) drow[k] += dacc;
  }
}

/* Integrate over the angles whose e = cos(ph) lie between s (distance 0) and
 * the far end e_far, graded in distance |e - s| on the scale alpha. */
static void integrate_side(const spec_state *st, size_t N, double s, double alpha, double sign,
                           double e_far, double *row, double *drow) {
  double span = fabs(e_far - s);
  if (span <= 0) return;
  double dir = e_far > s ? 1.0 : -1.0;
  /* 24 Gauss points resolve a piece of 30/N in angle: sin((2N-1) ph) then has
   * degree-47 accuracy to rounding (checked: lam unchanged to 2e-16 from 16/N). */
  double lmax = 30.0 / (double)N;
  if (lmax > 0.5) lmax = 0.5;
  double dist = 0.0, step = alpha / 16.0;
  while (dist < span) {
    double next = dist + step;
    if (next > span || span - next < 0.25 * step) next = span;
    double e0 = s + dir * dist, e1 = s + dir * next;
    if (e0 > 1) e0 = 1;
    if (e0 < -1) e0 = -1;
    if (e1 > 1) e1 = 1;
    if (e1 < -1) e1 = -1;
    double p0 = acos(e0), p1 = acos(e1);
    double lo = fmin(p0, p1), hi = fmax(p0, p1);
    size_t pieces = (size_t)ceil((hi - lo) / lmax);
    if (pieces < 1) pieces = 1;
    double h = (hi - lo) / (double)pieces;
    for (size_t k = 0; k < pieces; k++)
      integrate_piece(st, N, s, alpha, sign, lo + (double)k * h, lo + (double)(k + 1) * h, row, drow);
    dist = next;
    step *= 3.0;
  }
}

static int spec_kernel(const ic_disc *d, double alpha0, double *K, double *dK) {
  const spec_state *st = d->state;
  size_t N = d->n, m = d->m;
  memset(K, 0, m * m * sizeof(double));
  if (dK) memset(dK, 0, m * m * sizeof(double));
  if (!(alpha0 > 0)) return IC_OK; /* alpha0 = 0: the kernel term vanishes */
  double reach = KERNEL_CUT * alpha0;
  for (size_t i = 0; i < N; i++) {
    double s = st->s[i];
    memset(st->row, 0, N * sizeof(double));
    if (dK) memset(st->drow, 0, N * sizeof(double));
    /* e > s: sgn(s - e) = -1; e < s: +1 */
    integrate_side(st, N, s, alpha0, -1.0, fmin(1.0, s + reach), st->row, dK ? st->drow : NULL);
    integrate_side(st, N, s, alpha0, +1.0, fmax(-1.0, s - reach), st->row, dK ? st->drow : NULL);
    for (size_t j = 0; j < N; j++) {
      K[i + j * m] = st->row[j];
      if (dK) dK[i + j * m] = st->drow[j];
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
