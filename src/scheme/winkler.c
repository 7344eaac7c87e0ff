/* src/scheme/winkler.c — Winkler layer (t = 0): Chebyshev-T collocation of the integrated equation.
 *
 * The problem (doc/theory.md §2, Winkler limit; the paper's model (18),
 * W = p/k, with (24) and (25)):
 *
 *   (1/pi) PV int_{-1}^{1} p*(e)/(s-e) de - 2 kappa p*'(s) = lam f(s),   |s| < 1,
 *   int p* = 1 (24),   p*(+-1) = 0 (25),   kappa = mu / (2 k (1-nu) a0) > 0,
 *
 * f the punch's right-hand side (src/punch/punch.h).
 *
 * Why not the paper's ansatz p* = sqrt(1-s^2) phi: for kappa > 0 the layer
 * term dominates at the edges and p* vanishes linearly there, so phi would
 * carry a 1/sqrt singularity.  Near s = 1 a linear edge c (1-s) makes the
 * Cauchy term contain c (1-s) log(1-s)/pi, which -2 kappa p*' must balance:
 * p* = c1 (1-s) + c2 (1-s)^2 log(1-s) + ..., continuously differentiable.
 * A plain polynomial basis suits that.
 *
 * Formulation.  (d/ds)(1/pi) int p*(e) log|s-e| de is the Cauchy term, so
 * integrating once in s gives the second-kind equation
 *
 *   (1/pi) int_{-1}^{1} p*(e) log|s-e| de - 2 kappa p*(s) - lam F(s) - g s - C = 0   (W)
 *
 * with F the punch's antiderivative of f and C the constant of integration.
 * g is the coefficient of a constant added to the right-hand side of the
 * differentiated equation (a tilt of the punch): it gives the system one
 * unknown for the one condition of (24), (25) that the symmetric punch makes
 * redundant, so both edge conditions are
 * imposed as equations and the system is square for every n (without g a
 * symmetric collocation set leaves even n singular).  For the symmetric punch
 * g = 0 to rounding, like the paper's gamma0n (doc/theory.md §4): it is a check,
 * not an error estimate.  The kernel is integrable, (W) holds on the closed
 * interval and no PV is needed.
 *
 * Discretisation.  p*(s) = sum_{j=0}^{N} a_j T_j(s), N = d->n; (W) is
 * collocated at the N+1 Chebyshev-Lobatto points s_i = cos(phi_i),
 * phi_i = i pi / N, i = 0..N, edges included (W holds there by continuity);
 * p*(1) = 0, p*(-1) = 0 and int p* = sum a_j mu_j = 1 close the system
 * (mu_j = int T_j = 2/(1-j^2) for even j, 0 for odd j).  Why the edges:
 * with p*(+-1) = 0, (W) at s = +-1 is a condition on the smoothed quantity
 * int p* log|1-+e|, not on the edge values where the polynomial misses the
 * (1-s)^2 log(1-s) term.  Measured, lam converges like n^-5.5 .. n^-6 with
 * the Lobatto set against n^-4 with the Gauss set cos((2i+1) pi/(2N+2)).
 *
 * Unknown layout: x[0..N] = a_j, x[N+1] = C, x[N+2] = g, x[N+3] = lam; m = N+4.
 * Row layout: rows 0..N collocation of (W) at s_i, row N+1 p*(1) = 0,
 * row N+2 p*(-1) = 0, row N+3 int p* = 1 (b = 1 there, 0 elsewhere).
 * In the interface's form (M0 + kappa K) x = b: M0 holds the log integrals and
 * the C, g, lam columns; K holds -2 T_j(s_i) (the discretised -2 p*, i.e. the
 * integrated form of -2 p*'), nothing else; alpha0 plays no part and dK = 0.
 *
 * Exact log integrals.  I_j(s) = int_{-1}^{1} T_j(e) log|s-e| de.  Let F_j be
 * an antiderivative of T_j.  Integrating by parts,
 *
 *   I_j(s) = (F_j(1) - F_j(s)) log(1-s) + (F_j(s) - F_j(-1)) log(1+s) - G_j(s),
 *   G_j(s) = int_{-1}^{1} (F_j(s) - F_j(e)) / (s-e) de   (a polynomial),
 *
 * where the log terms come from the Cauchy transform of F_j split as
 * F_j(s) log((1+s)/(1-s)) - G_j(s); any constant in F_j cancels.  Each log is
 * multiplied by a factor that vanishes at its own endpoint, so nothing
 * cancels catastrophically near s = +-1.  With R_k(s) = int (T_k(s) - T_k(e))/(s-e) de,
 * the three-term recurrence of T_k gives
 *
 *   R_0 = 0,  R_1 = 2,  R_{k+1} = 2 s R_k - R_{k-1} + 2 mu_k,
 *
 * (stable for |s| <= 1: its homogeneous solutions are T_k and U_k), and
 *
 *   F_0 = T_1,       G_0 = R_1 = 2,
 *   F_1 = T_2/4,     G_1 = R_2/4 = s,
 *   F_j = T_{j+1}/(2(j+1)) - T_{j-1}/(2(j-1)),  G_j = R_{j+1}/(2(j+1)) - R_{j-1}/(2(j-1)),  j >= 2.
 *
 * j = 0 reproduces (1-s) log(1-s) + (1+s) log(1+s) - 2.  The differences
 * F_j(+-1) - F_j(s) are formed from 1 - cos(k phi) = 2 sin^2(k phi/2) and
 * cos(k phi) - cos(k pi) = 2 sin(k (pi+phi)/2) sin(k (pi-phi)/2), and
 * log(1-+s) from sin(phi/2), cos(phi/2), so points next to the edges keep
 * full accuracy.  Assembly costs O(N^2).  tests/test_winkler.c checks the
 * entries against adaptive quadrature (GSL qaws, split at e = s).
 *
 * Convergence.  The (1-s)^2 log(1-s) edge terms bound the Chebyshev
 * coefficients by j^-5 (p* itself converges like n^-4).  lam converges like
 * n^-5.5 .. n^-6 (a log factor) once n resolves the edge zone, measured for
 * kappa = 0.01 .. 10 against n = 2048; .order = 5 is the rate an error
 * estimate may safely assume.  For small kappa p* changes from the Hertz
 * square root to the linear edge over 1 - |s| ~ kappa, i.e. an angle
 * ~ sqrt(kappa), so the rate sets in for n >~ 10/sqrt(kappa); before that the
 * error is irregular (changes sign) though already small.  Rounding:
 * entries are exact to ~1e-15 absolute up to n = 4096 (checked against a
 * long double evaluation); lam to ~1e-14 relative.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "disc/discretisation.h"
#include "impcontact.h"

static const double WK_PI = 3.14159265358979323846;

typedef struct {
  size_t N;      /* polynomial degree = d->n */
  double *phi;   /* collocation angles phi_i, i = 0..N */
  double *s;     /* collocation points s_i = cos(phi_i) */
} winkler_state;

static int winkler_init(ic_disc *d) {
  size_t N = d->n;
  if (N < ic_disc_winkler.n_min || N > ic_disc_winkler.n_max) return IC_EINVAL;
  winkler_state *st = calloc(1, sizeof *st);
  if (!st) return IC_ENOMEM;
  st->N = N;
  st->phi = malloc((N + 1) * sizeof(double));
  st->s = malloc((N + 1) * sizeof(double));
  if (!st->phi || !st->s) {
    free(st->phi);
    free(st->s);
    free(st);
    return IC_ENOMEM;
  }
  for (size_t i = 0; i <= N; i++) {
    st->phi[i] = (double)i * WK_PI / (double)N;
    /* sin form: the set is exactly symmetric and s_0 = 1, s_N = -1 exactly. */
    st->s[i] = sin(0.5 * WK_PI * ((double)N - 2.0 * (double)i) / (double)N);
  }
  d->state = st;
  d->m = N + 4;
  return IC_OK;
}

static void winkler_release(ic_disc *d) {
  winkler_state *st = d->state;
  if (!st) return;
  free(st->phi);
  free(st->s);
  free(st);
  d->state = NULL;
}

/* int_{-1}^{1} T_j = 2/(1-j^2) for even j, 0 for odd j. */
static double cheb_mean(size_t j) {
  if (j % 2) return 0.0;
  double x = (double)j;
  return 2.0 / (1.0 - x * x);
}

/* 1 - T_k(s) and T_k(s) - T_k(-1) at s = cos(phi), free of cancellation at the edges. */
static double one_minus_T(size_t k, double phi) {
  double h = sin(0.5 * (double)k * phi);
  return 2.0 * h * h;
}
static double T_minus_Tm1(size_t k, double phi) {
  double x = (double)k;
  return 2.0 * sin(0.5 * x * (WK_PI + phi)) * sin(0.5 * x * (WK_PI - phi));
}

static int winkler_constant(const ic_disc *d, double *M0, double *b) {
  const winkler_state *st = d->state;
  size_t N = st->N, m = d->m;
  /* R_k(s_i), k = 0..N+1; local so that a const ic_disc stays unmodified. */
  double *R = malloc((N + 2) * sizeof(double));
  if (!R) return IC_ENOMEM;
  memset(M0, 0, m * m * sizeof(double));
  memset(b, 0, m * sizeof(double));
  for (size_t i = 0; i <= N; i++) {
    double s = st->s[i], phi = st->phi[i];
    /* log(1-s) = log 2 + 2 log sin(phi/2), log(1+s) = log 2 + 2 log cos(phi/2).
     * At s = +-1 the log is infinite but its factor vanishes like (1-+s):
     * the limit of the product is 0, so the log is set to 0 there. */
    double lm = i == 0 ? 0.0 : log(2.0) + 2.0 * log(sin(0.5 * phi));
    double lp = i == N ? 0.0 : log(2.0) + 2.0 * log(cos(0.5 * phi));
    R[0] = 0.0;
    R[1] = 2.0;
    for (size_t k = 1; k <= N; k++) R[k + 1] = 2.0 * s * R[k] - R[k - 1] + 2.0 * cheb_mean(k);
    for (size_t j = 0; j <= N; j++) {
      double dplus, dminus, G;
      if (j == 0) {
        dplus = 1.0 - s;
        dminus = 1.0 + s;
        G = 2.0;
      } else if (j == 1) {
        dplus = 0.25 * one_minus_T(2, phi);
        dminus = -0.25 * one_minus_T(2, phi);
        G = s;
      } else {
        double cp = 0.5 / (double)(j + 1), cm = 0.5 / (double)(j - 1);
        dplus = cp * one_minus_T(j + 1, phi) - cm * one_minus_T(j - 1, phi);
        dminus = cp * T_minus_Tm1(j + 1, phi) - cm * T_minus_Tm1(j - 1, phi);
        G = cp * R[j + 1] - cm * R[j - 1];
      }
      M0[i + j * m] = (dplus * lm + dminus * lp - G) / WK_PI;
    }
    M0[i + (N + 1) * m] = -1.0;             /* C */
    M0[i + (N + 2) * m] = -s;               /* g */
    M0[i + (N + 3) * m] = -ic_punch_rhs_primitive(&d->punch, s); /* lam moved to the left */
  }
  for (size_t j = 0; j <= N; j++) {
    M0[(N + 1) + j * m] = 1.0;                    /* p*(1) = 0   (25) */
    M0[(N + 2) + j * m] = (j % 2) ? -1.0 : 1.0;   /* p*(-1) = 0  (25) */
    M0[(N + 3) + j * m] = cheb_mean(j);           /* int p* = 1  (24) */
  }
  b[N + 3] = 1.0;
  free(R);
  return IC_OK;
}

/* -2 p*(s_i): the layer term of (W).  No alpha0 in the Winkler model. */
static int winkler_kernel(const ic_disc *d, double alpha0, double *K, double *dK) {
  const winkler_state *st = d->state;
  size_t N = st->N, m = d->m;
  (void)alpha0;
  memset(K, 0, m * m * sizeof(double));
  if (dK) memset(dK, 0, m * m * sizeof(double));
  for (size_t j = 0; j <= N; j++)
    for (size_t i = 0; i <= N; i++) K[i + j * m] = -2.0 * cos((double)j * st->phi[i]);
  return IC_OK;
}

/* Clenshaw summation of sum a_j T_j(s); zero outside the contact. */
static double winkler_pressure(const ic_disc *d, const double *x, double s) {
  const winkler_state *st = d->state;
  size_t N = st->N;
  if (fabs(s) > 1.0) return 0.0;
  double b1 = 0.0, b2 = 0.0;
  for (size_t j = N; j >= 1; j--) {
    double b0 = 2.0 * s * b1 - b2 + x[j];
    b2 = b1;
    b1 = b0;
  }
  return s * b1 - b2 + x[0];
}

static const size_t winkler_study[] = {8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256, 0};

const ic_disc_type ic_disc_winkler = {
    .name = "winkler",
    .init = winkler_init,
    .release = winkler_release,
    .constant_part = winkler_constant,
    .kernel_part = winkler_kernel,
    .pressure = winkler_pressure,
    .models = IC_DISC_WINKLER,
    .winkler_form = &ic_disc_winkler,
    .automatic = 1,
    .n_min = 4,
    .n_max = 4096,
    .n_first = 12,
    .next_n = ic_seq_growth_next,
    .coarse_n = ic_seq_growth_coarse,
    .ratio = ic_seq_ratio,
    .levels = 3,
    .estimate = ic_estimate_order,
    .order = 5.0,
    .rate = 3.75, /* 0.75 of the order, with a margin of 10 %, at most 4x ahead */
    .margin = 1.1,
    .cap = 4.0,
    .study_n = winkler_study,
};
