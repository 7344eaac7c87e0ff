/* src/scheme/paper.c — the paper's Gauss–Chebyshev scheme, eqs (27)–(28), sign-corrected.
 *
 * p*(s) = sqrt(1-s^2) phi(s) (26).  Unknowns phi(eta_k), k = 1..n, the
 * regularising constant gamma0n and lam:
 *
 *   gamma0n + (1/pi) sum_k phi_k w_k / (s_m - eta_k)
 *           + beta0 sum_k phi_k w_k sgn(s_m - eta_k) exp(-|s_m - eta_k|/alpha0)
 *           - lam f(s_m) = 0,                              m = 1..n+1   (27)
 *   sum_k phi_k w_k = 1                                                  (28)
 *
 *   eta_k = cos(k pi/(n+1)),  w_k = pi/(n+1) sin^2(k pi/(n+1)),
 *   s_m   = cos((2m-1) pi/(2n+2))   (the paper prints the argument without pi).
 *
 * f is the punch's right-hand side (src/punch/punch.h); the paper's punch is the cylinder.
 * The paper writes the Cauchy term with the opposite sign to the right-hand
 * side; doc/theory.md §2 checks the sign against Hertz (beta0 = 0 must give
 * lam = 1, p* = (2/pi) sqrt(1-s^2)), which this form satisfies exactly.
 * The exponential kernel jumps at e = s, so the plain sum converges like
 * n^-2 (doc/theory.md §4).  Kept unchanged as the baseline.
 *
 * Unknown layout: x[0..n-1] = phi_k, x[n] = gamma0n, x[n+1] = lam.
 */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "disc/discretisation.h"
#include "impcontact.h"

typedef struct {
  double *eta, *w, *s; /* nodes (n), weights (n), collocation points (n+1) */
} paper_state;

static int paper_init(ic_disc *d) {
  size_t n = d->n;
  paper_state *st = calloc(1, sizeof *st);
  if (!st) return IC_ENOMEM;
  st->eta = malloc(n * sizeof(double));
  st->w = malloc(n * sizeof(double));
  st->s = malloc((n + 1) * sizeof(double));
  if (!st->eta || !st->w || !st->s) {
    free(st->eta), free(st->w), free(st->s), free(st);
    return IC_ENOMEM;
  }
  for (size_t k = 1; k <= n; k++) {
    double th = (double)k * M_PI / (double)(n + 1);
    st->eta[k - 1] = cos(th);
    st->w[k - 1] = M_PI / (double)(n + 1) * sin(th) * sin(th);
  }
  for (size_t m = 1; m <= n + 1; m++)
    st->s[m - 1] = cos((double)(2 * m - 1) * M_PI / (double)(2 * n + 2));
  d->state = st;
  d->m = n + 2;
  return IC_OK;
}

static void paper_release(ic_disc *d) {
  paper_state *st = d->state;
  free(st->eta), free(st->w), free(st->s), free(st);
}

static int paper_constant(const ic_disc *d, double *M0, double *b) {
  const paper_state *st = d->state;
  size_t n = d->n, m = d->m;
  memset(M0, 0, m * m * sizeof(double));
  memset(b, 0, m * sizeof(double));
  for (size_t i = 0; i <= n; i++) {
    for (size_t k = 0; k < n; k++) M0[i + k * m] = st->w[k] / (M_PI * (st->s[i] - st->eta[k]));
    M0[i + n * m] = 1.0;                      /* gamma0n */
    M0[i + (n + 1) * m] = -ic_punch_rhs(&d->punch, st->s[i]); /* lam moved to the left */
  }
  for (size_t k = 0; k < n; k++) M0[(n + 1) + k * m] = st->w[k]; /* (28) */
  b[n + 1] = 1.0;
  return IC_OK;
}

static int paper_kernel(const ic_disc *d, double alpha0, double *K, double *dK) {
  const paper_state *st = d->state;
  size_t n = d->n, m = d->m;
  memset(K, 0, m * m * sizeof(double));
  if (dK) memset(dK, 0, m * m * sizeof(double));
  for (size_t k = 0; k < n; k++)
    for (size_t i = 0; i <= n; i++) {
      double z = st->s[i] - st->eta[k], az = fabs(z);
      double e = alpha0 > 0 ? exp(-az / alpha0) : 0.0;
      double sg = z >= 0 ? 1.0 : -1.0;
      K[i + k * m] = st->w[k] * sg * e;
      if (dK && alpha0 > 0) dK[i + k * m] = st->w[k] * sg * e * az / (alpha0 * alpha0);
    }
  return IC_OK;
}

/* sum_{j=1}^{n} cos(j x), by the Dirichlet kernel (n where x = 0 mod 2 pi). */
static double cos_sum(size_t n, double x) {
  double h = sin(0.5 * x);
  if (fabs(h) < 1e-13) return (double)n;
  return sin(0.5 * (double)n * x) * cos(0.5 * (double)(n + 1) * x) / h;
}

/* phi is interpolated by the polynomial of degree n-1 through the nodes:
 * phi = sum_j c_j U_j with c_j = (2/pi) sum_k w_k phi_k U_j(eta_k)
 * (discrete orthogonality of U_j at the zeros of U_n).  With s = cos(th),
 * sqrt(1-s^2) U_j(s) = sin((j+1) th), and the sum over j has a closed form,
 * so one evaluation costs O(n). */
static double paper_pressure(const ic_disc *d, const double *x, double s) {
  const paper_state *st = d->state;
  size_t n = d->n;
  if (fabs(s) >= 1) return 0.0;
  double th = acos(s), sum = 0.0;
  for (size_t k = 0; k < n; k++) {
    double thk = (double)(k + 1) * M_PI / (double)(n + 1);
    double acc = 0.5 * (cos_sum(n, thk - th) - cos_sum(n, thk + th));
    sum += st->w[k] * x[k] * acc / sin(thk);
  }
  return (2.0 / M_PI) * sum;
}

/* The nodes nest when n doubles: n -> 2n + 1, the partner (n - 1)/2, the ratio of the
 * node spacings (n + 1)/(nc + 1). */
static size_t paper_next(size_t n) { return 2 * n + 1; }
static size_t paper_coarse(size_t n) { return (n - 1) / 2; }
static double paper_ratio(size_t n, size_t nc) { return (double)(n + 1) / (double)(nc + 1); }
static const size_t paper_study[] = {15, 31, 63, 127, 255, 511, 1023, 0};

const ic_disc_type ic_disc_paper = {
    .name = "paper",
    .init = paper_init,
    .release = paper_release,
    .constant_part = paper_constant,
    .kernel_part = paper_kernel,
    .pressure = paper_pressure,
    .models = IC_DISC_KERNEL,
    .winkler_form = NULL, /* the ansatz sqrt(1-s^2) phi has no Winkler form */
    .n_min = 2,
    .n_max = 8191,
    .n_max_default = 4095,
    .n_first = 31,
    .next_n = paper_next,
    .coarse_n = paper_coarse,
    .ratio = paper_ratio,
    .levels = 3,
    .estimate = ic_estimate_order,
    .order = 2.0,
    .samples_kernel = 1,
    .rate = 1.5, /* 0.75 of the order, with a margin of 10 %, at most 4x ahead */
    .margin = 1.1,
    .cap = 4.0,
    .study_n = paper_study,
};
