/* tests/test_winkler.c — checks of the Winkler-layer discretisation (src/scheme/winkler.c).
 *
 * Standalone: prints "ok N - ..." / "not ok N - ..." and exits nonzero on a
 * failure.  Build:
 *   gcc -std=c11 -Wall -Wextra -Iinclude -Isrc tests/test_winkler.c src/scheme/winkler.c \
 *       $(pkg-config --cflags --libs gsl) -lm
 *
 * The equation (doc/theory.md §2, Winkler limit):
 *   (1/pi) PV int p*(e)/(s-e) de - 2 kappa p*'(s) = (2/pi) lam s,  int p* = 1,  p*(+-1) = 0.
 *
 * Reference facts used below, derived here so the tests stand on their own.
 *
 * (R) Reciprocity.  With A p = (1/pi) PV int p(e)/(s-e) de, A is skew
 *     (int w A p = -int p A w) and A[s/sqrt(1-s^2)] = -1.  Multiplying the
 *     equation by w = s/sqrt(1-s^2) and integrating (p* = 0 at the edges):
 *       lam = 1 + 2 kappa int_{-1}^{1} p*(s) (1-s^2)^{-3/2} ds
 *           = 1 + 2 kappa int_0^pi p*(cos th) / sin^2 th  dth.
 *     An exact identity of the continuous problem, not of the scheme.
 * (H) kappa -> 0.  With p* ~ (2/pi) sqrt(1-s^2) the integral in (R) diverges
 *     like 2 (2/pi) log(1/delta) at the edges, cut off by the edge zone
 *     delta ~ kappa where the layer term takes over (there sqrt(delta) ~
 *     kappa/sqrt(delta)).  So lam - 1 = (4/pi) kappa (log(1/kappa) + c),
 *     c = O(1), and p*(0) -> 2/pi.
 * (W) kappa -> inf.  -2 kappa p*' = (2/pi) lam s gives p* = (lam/(2 pi kappa))(1-s^2);
 *     int p* = 1 gives lam = 3 pi kappa / 2 and p* = (3/4)(1-s^2).  The
 *     Cauchy term of p0 = (3/4)(1-s^2) is (3/(4 pi))[(1-s^2) log((1+s)/(1-s)) + 2 s],
 *     O(1) against kappa p*' = O(kappa).  Next order: p* = p0 + q/kappa,
 *     lam = 3 pi kappa/2 + lam1 with 2 q' = A p0 - (2/pi) lam1 s,
 *     q(+-1) = 0, int q = 0 <=> int s q' = 0, which gives
 *     (3/(8 pi)) (int s (1-s^2) log((1+s)/(1-s)) ds + 4/3) = (2/(3 pi)) lam1;
 *     the integral is 2 - 4/3 = 2/3, so lam1 = 9/8:
 *       lam = 3 pi kappa/2 + 9/8 + O(1/kappa),  max |p* - p0| = O(1/kappa).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_linalg.h>

#include "disc/discretisation.h"
#include "impcontact.h"

static const double PI = 3.14159265358979323846;

static int n_test = 0, n_fail = 0;

static void check(int pass, const char *fmt, double a, double b) {
  n_test++;
  if (!pass) n_fail++;
  printf("%s %d - ", pass ? "ok" : "not ok", n_test);
  printf(fmt, a, b);
  printf("\n");
}

/* ------------------------------------------------------------ solving */

typedef struct {
  ic_disc d;
  double *x; /* solution, d.m entries */
  double seconds;
} wsol;

static void wsol_free(wsol *w) {
  if (w->d.state) w->d.type->release(&w->d);
  free(w->x);
  memset(w, 0, sizeof *w);
}

/* Assemble (M0 + kappa K) x = b for resolution n and solve by GSL LU. */
static int wsol_solve(wsol *w, size_t n, double kappa) {
  memset(w, 0, sizeof *w);
  w->d.type = &ic_disc_winkler;
  w->d.n = n;
  w->d.punch = *ic_punch_cylinder();
  clock_t t0 = clock();
  if (w->d.type->init(&w->d) != IC_OK) return 1;
  size_t m = w->d.m;
  double *M0 = malloc(m * m * sizeof(double)), *K = malloc(m * m * sizeof(double));
  double *b = malloc(m * sizeof(double));
  w->x = malloc(m * sizeof(double));
  gsl_matrix *A = gsl_matrix_alloc(m, m);
  gsl_permutation *P = gsl_permutation_alloc(m);
  int rc = 1, sg;
  if (!M0 || !K || !b || !w->x || !A || !P) goto out;
  if (w->d.type->constant_part(&w->d, M0, b) != IC_OK) goto out;
  if (w->d.type->kernel_part(&w->d, 0.5, K, NULL) != IC_OK) goto out;
  for (size_t i = 0; i < m; i++)
    for (size_t j = 0; j < m; j++) gsl_matrix_set(A, i, j, M0[i + j * m] + kappa * K[i + j * m]);
  gsl_vector_view bv = gsl_vector_view_array(b, m), xv = gsl_vector_view_array(w->x, m);
  if (gsl_linalg_LU_decomp(A, P, &sg) || gsl_linalg_LU_solve(A, P, &bv.vector, &xv.vector)) goto out;
  rc = 0;
out:
  w->seconds = (double)(clock() - t0) / CLOCKS_PER_SEC;
  free(M0), free(K), free(b);
  gsl_matrix_free(A);
  gsl_permutation_free(P);
  return rc;
}

static double wsol_lam(const wsol *w) { return w->x[w->d.m - 1]; }
static double wsol_p(const wsol *w, double s) { return w->d.type->pressure(&w->d, w->x, s); }

static double lam_at(size_t n, double kappa) {
  wsol w;
  double lam = NAN;
  if (wsol_solve(&w, n, kappa) == 0) lam = wsol_lam(&w);
  wsol_free(&w);
  return lam;
}

/* ------------------------------------------- quadrature of the log kernel */

typedef struct {
  size_t j;
} tj_par;

static double f_tj(double e, void *par) {
  size_t j = ((tj_par *)par)->j;
  if (e > 1) e = 1;
  if (e < -1) e = -1;
  return cos((double)j * acos(e));
}

/* int_{-1}^{1} T_j(e) log|s-e| de by GSL qaws, split at e = s so the log
 * singularity sits at an endpoint of each piece. */
static double logint_qaws(size_t j, double s, gsl_integration_workspace *ws) {
  tj_par par = {j};
  gsl_function F = {f_tj, &par};
  double total = 0, r, err;
  if (s > -1) { /* [-1, s]: log(s - e) = log(b - x) */
    gsl_integration_qaws_table *t = gsl_integration_qaws_table_alloc(0, 0, 0, 1);
    gsl_integration_qaws(&F, -1, s, t, 1e-15, 1e-13, ws->limit, ws, &r, &err);
    gsl_integration_qaws_table_free(t);
    total += r;
  }
  if (s < 1) { /* [s, 1]: log(e - s) = log(x - a) */
    gsl_integration_qaws_table *t = gsl_integration_qaws_table_alloc(0, 0, 1, 0);
    gsl_integration_qaws(&F, s, 1, t, 1e-15, 1e-13, ws->limit, ws, &r, &err);
    gsl_integration_qaws_table_free(t);
    total += r;
  }
  return total;
}

/* Collocation point i of the scheme, as documented in src/scheme/winkler.c. */
static double wk_node(size_t n, size_t i) { return cos((double)i * PI / (double)n); }

/* Max |pi M0[i][j] - int T_j log|s_i - e|| over the given rows and columns. */
static double logint_error(size_t n, const size_t *rows, size_t nr, const size_t *cols, size_t nc) {
  ic_disc d = {0};
  d.type = &ic_disc_winkler;
  d.n = n;
  d.punch = *ic_punch_cylinder();
  if (d.type->init(&d) != IC_OK) return INFINITY;
  size_t m = d.m;
  double *M0 = malloc(m * m * sizeof(double)), *b = malloc(m * sizeof(double)), worst = INFINITY;
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(4000);
  if (M0 && b && ws && d.type->constant_part(&d, M0, b) == IC_OK) {
    worst = 0;
    for (size_t a = 0; a < nr; a++)
      for (size_t c = 0; c < nc; c++) {
        size_t i = rows[a], j = cols[c];
        double ref = logint_qaws(j, wk_node(n, i), ws);
        double e = fabs(PI * M0[i + j * m] - ref);
        if (!(e <= worst)) worst = e; /* NaN propagates as failure */
      }
  }
  gsl_integration_workspace_free(ws);
  free(M0), free(b);
  d.type->release(&d);
  return worst;
}

/* --------------------------------- independent scheme: P1 collocation */

/* Second discretisation of the same integrated equation
 *   (1/pi) int p log|s-e| de - 2 kappa p - (lam/pi) s^2 - g s - C = 0,
 * sharing no code or formula with src/scheme/winkler.c: p piecewise linear on
 * the graded nodes t_k = -cos(k pi/M) with p(t_0) = p(t_M) = 0, collocation
 * at all M+1 nodes, trapezoidal int p = 1.  The log integrals of the hat
 * functions are elementary.  Second order in 1/M; Richardson-extrapolated in
 * the test. */

/* int_a^b log|s-e| de and int_a^b (e-s) log|s-e| de. */
static double ulog(double u) { return u == 0 ? 0 : log(fabs(u)); }
static void seg_logint(double a, double b, double s, double *J0, double *J1) {
  double A = a - s, B = b - s;
  *J0 = (B * ulog(B) - B) - (A * ulog(A) - A);
  *J1 = (0.5 * B * B * ulog(B) - 0.25 * B * B) - (0.5 * A * A * ulog(A) - 0.25 * A * A);
}

static double p1_lam(size_t M, double kappa, double *p_mid) {
  size_t m = M + 2; /* p_1..p_{M-1}, C, g, lam */
  double *t = malloc((M + 1) * sizeof(double));
  gsl_matrix *A = gsl_matrix_calloc(m, m);
  gsl_vector *b = gsl_vector_calloc(m), *x = gsl_vector_alloc(m);
  gsl_permutation *P = gsl_permutation_alloc(m);
  double lam = NAN;
  int sg;
  if (!t || !A || !b || !x || !P) goto out;
  for (size_t k = 0; k <= M; k++) t[k] = -cos((double)k * PI / (double)M);
  for (size_t i = 0; i <= M; i++) {
    double s = t[i];
    for (size_t k = 1; k < M; k++) {
      double J0, J1, v = 0, a = t[k - 1], c = t[k], e = t[k + 1];
      seg_logint(a, c, s, &J0, &J1); /* rising half (e - a)/(c - a) */
      v += (J1 + (s - a) * J0) / (c - a);
      seg_logint(c, e, s, &J0, &J1); /* falling half (e' - e)/(e - c) */
      v += ((e - s) * J0 - J1) / (e - c);
      gsl_matrix_set(A, i, k - 1, v / PI - (i == k ? 2.0 * kappa : 0.0));
    }
    gsl_matrix_set(A, i, M - 1, -1.0);
    gsl_matrix_set(A, i, M, -s);
    gsl_matrix_set(A, i, M + 1, -s * s / PI);
  }
  for (size_t k = 1; k < M; k++) gsl_matrix_set(A, M + 1, k - 1, 0.5 * (t[k + 1] - t[k - 1]));
  gsl_vector_set(b, M + 1, 1.0);
  if (gsl_linalg_LU_decomp(A, P, &sg) || gsl_linalg_LU_solve(A, P, b, x)) goto out;
  lam = gsl_vector_get(x, M + 1);
  if (p_mid) *p_mid = gsl_vector_get(x, M / 2 - 1); /* t_{M/2} = 0 for even M */
out:
  free(t);
  gsl_matrix_free(A);
  gsl_vector_free(b), gsl_vector_free(x);
  gsl_permutation_free(P);
  return lam;
}

/* -------------------------------------------------- integrals of p* */

static double f_recip(double th, void *par) {
  const wsol *w = par;
  double st = sin(th);
  return wsol_p(w, cos(th)) / (st * st);
}

/* 1 + 2 kappa int_0^pi p*(cos th)/sin^2 th dth, identity (R). */
static double lam_reciprocity(const wsol *w, double kappa) {
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(2000);
  gsl_function F = {f_recip, (void *)w};
  double r = NAN, err;
  if (ws) gsl_integration_qags(&F, 0, PI, 1e-14, 1e-13, 2000, ws, &r, &err);
  gsl_integration_workspace_free(ws);
  return 1 + 2 * kappa * r;
}

/* int p* by Gauss-Legendre, exact for the polynomial of degree n. */
static double p_integral(const wsol *w) {
  size_t q = w->d.n / 2 + 4;
  gsl_integration_glfixed_table *tab = gsl_integration_glfixed_table_alloc(q);
  double sum = 0, xi, wi;
  for (size_t i = 0; i < q; i++) {
    gsl_integration_glfixed_point(-1, 1, i, &xi, &wi, tab);
    sum += wi * wsol_p(w, xi);
  }
  gsl_integration_glfixed_table_free(tab);
  return sum;
}

/* ------------------------------------------------------------------ main */

int main(void) {
  gsl_set_error_handler_off(); /* the test reads the status codes itself */
  const ic_disc_type *T = &ic_disc_winkler;

  /* Table and interface. */
  {
    ic_disc d = {0};
    d.type = T;
    d.n = T->n_min - 1;
    int r1 = T->init(&d);
    d.n = T->n_max + 1;
    int r2 = T->init(&d);
    check(r1 == IC_EINVAL && r2 == IC_EINVAL, "init rejects n outside [n_min, n_max] (status %g, %g)",
          r1, r2);
    d.n = 10;
    int r3 = T->init(&d);
    check(r3 == IC_OK && d.m == 14, "init at n = 10 gives a square system of size n + 4 (m = %g, status %g)",
          (double)d.m, r3);
    size_t m = d.m;
    double *K1 = malloc(m * m * sizeof(double)), *K2 = malloc(m * m * sizeof(double));
    double *dK = malloc(m * m * sizeof(double));
    double diff = 0, dmax = 0;
    for (size_t i = 0; i < m * m; i++) dK[i] = 1.0; /* must be overwritten */
    T->kernel_part(&d, 0.1, K1, dK);
    T->kernel_part(&d, 7.0, K2, NULL);
    for (size_t i = 0; i < m * m; i++) {
      diff = fmax(diff, fabs(K1[i] - K2[i]));
      dmax = fmax(dmax, fabs(dK[i]));
    }
    check(diff == 0 && dmax == 0, "K does not depend on alpha0 (max diff %g) and dK = 0 (max %g)", diff, dmax);
    free(K1), free(K2), free(dK);
    T->release(&d);
  }

  /* Closed forms of int T_j log|s-e| against adaptive quadrature. */
  {
    size_t rows[25], cols[25];
    for (size_t i = 0; i <= 24; i++) rows[i] = cols[i] = i;
    double e1 = logint_error(24, rows, 25, cols, 25);
    check(e1 < 1e-13, "log integrals of T_j, n = 24, all rows and columns: max error %.2e (tol %.0e)", e1, 1e-13);
    size_t n = 1024;
    size_t r2[] = {0, 1, 2, 3, 300, 512, 1021, 1023, 1024};
    size_t c2[] = {0, 1, 2, 3, 7, 64, 255, 511, 1000, 1023, 1024};
    double e2 = logint_error(n, r2, sizeof r2 / sizeof *r2, c2, sizeof c2 / sizeof *c2);
    check(e2 < 1e-12, "log integrals of T_j, n = 1024, edge and interior rows, j up to n: max error %.2e (tol %.0e)",
          e2, 1e-12);
  }

  /* Side conditions and symmetry. */
  {
    double kaps[] = {0.01, 0.1, 1.0, 10.0};
    double worst_edge = 0, worst_int = 0, worst_g = 0, worst_sym = 0;
    for (size_t k = 0; k < 4; k++) {
      wsol w;
      if (wsol_solve(&w, 64, kaps[k])) worst_edge = INFINITY;
      else {
        worst_edge = fmax(worst_edge, fmax(fabs(wsol_p(&w, 1.0)), fabs(wsol_p(&w, -1.0))));
        worst_int = fmax(worst_int, fabs(p_integral(&w) - 1.0));
        worst_g = fmax(worst_g, fabs(w.x[w.d.m - 2]));
        for (double s = 0.05; s < 1; s += 0.1) worst_sym = fmax(worst_sym, fabs(wsol_p(&w, s) - wsol_p(&w, -s)));
      }
      wsol_free(&w);
    }
    check(worst_edge < 1e-12, "p*(+-1) = 0 (25), n = 64, kappa = 0.01..10: max |p*(+-1)| = %.2e (tol %.0e)",
          worst_edge, 1e-12);
    check(worst_int < 1e-12, "int p* = 1 (24), n = 64, kappa = 0.01..10: max error %.2e (tol %.0e)", worst_int,
          1e-12);
    check(worst_g < 1e-12 && worst_sym < 1e-12,
          "symmetric punch: tilt unknown g = %.2e and max |p*(s) - p*(-s)| = %.2e vanish", worst_g, worst_sym);
  }

  /* kappa -> 0: Hertz, lam - 1 = (4/pi) kappa (log(1/kappa) + c) by (H). */
  {
    double kaps[] = {1e-2, 1e-3, 1e-4}, dl[3], dp[3], c[3];
    int good = 1;
    for (size_t k = 0; k < 3; k++) {
      wsol w;
      if (wsol_solve(&w, 512, kaps[k])) good = 0;
      else {
        dl[k] = wsol_lam(&w) - 1.0;
        dp[k] = wsol_p(&w, 0.0) - 2.0 / PI;
        c[k] = dl[k] / (4.0 / PI * kaps[k]) - log(1.0 / kaps[k]);
      }
      wsol_free(&w);
    }
    good = good && dl[0] > 0 && dl[1] > 0 && dl[2] > 0 && dl[1] < 0.2 * dl[0] && dl[2] < 0.2 * dl[1];
    check(good, "kappa = 1e-2, 1e-3, 1e-4 (n = 512): lam - 1 = %.3e, ..., %.3e, positive and shrinking", dl[0],
          dl[2]);
    int good2 = dp[0] > 0 && dp[1] > 0 && dp[2] > 0 && dp[1] < 0.2 * dp[0] && dp[2] < 0.2 * dp[1];
    check(good2, "kappa = 1e-2 .. 1e-4: p*(0) - 2/pi = %.3e, ..., %.3e, positive and shrinking", dp[0], dp[2]);
    int good3 = fabs(c[1] - c[2]) < 0.1 && c[2] > 0 && c[2] < 2;
    check(good3, "lam - 1 = (4/pi) kappa (log(1/kappa) + c): c = %.4f at 1e-3, %.4f at 1e-4 (settles, O(1))", c[1],
          c[2]);
  }

  /* kappa -> inf: pure Winkler, lam = 3 pi kappa/2 + 9/8 + O(1/kappa) by (W). */
  {
    double kaps[] = {10, 100, 1000}, ratio[3], dev[3], shape[3];
    int good = 1;
    for (size_t k = 0; k < 3; k++) {
      wsol w;
      if (wsol_solve(&w, 64, kaps[k])) good = 0;
      else {
        double l0 = 1.5 * PI * kaps[k];
        ratio[k] = wsol_lam(&w) / l0;
        dev[k] = wsol_lam(&w) - l0 - 9.0 / 8.0;
        shape[k] = 0;
        for (double s = -1; s <= 1.0001; s += 0.01)
          shape[k] = fmax(shape[k], fabs(wsol_p(&w, s) - 0.75 * (1 - s * s)));
      }
      wsol_free(&w);
    }
    check(good && fabs(ratio[2] - 1) < fabs(ratio[1] - 1) && fabs(ratio[1] - 1) < fabs(ratio[0] - 1) &&
              fabs(ratio[2] - 1) < 1e-3,
          "kappa = 10, 100, 1000: lam/(3 pi kappa/2) - 1 = %.2e, ..., %.2e -> 0", ratio[0] - 1, ratio[2] - 1);
    check(good && fabs(dev[0]) < 0.02 / kaps[0] && fabs(dev[1]) < 0.02 / kaps[1] && fabs(dev[2]) < 0.02 / kaps[2],
          "lam - 3 pi kappa/2 - 9/8 = O(1/kappa): %.2e at kappa = 10, %.2e at 1000", dev[0], dev[2]);
    check(good && shape[1] < 0.2 * shape[0] && shape[2] < 0.2 * shape[1] && shape[2] < 1e-3,
          "shape -> (3/4)(1-s^2): max deviation %.2e at kappa = 10, %.2e at 1000", shape[0], shape[2]);
  }

  /* Independent checks at moderate kappa. */
  {
    double kaps[] = {0.1, 1.0};
    for (size_t k = 0; k < 2; k++) {
      wsol w;
      if (wsol_solve(&w, 256, kaps[k])) {
        check(0, "solve at kappa = %g, n = %g", kaps[k], 256);
        continue;
      }
      double lam = wsol_lam(&w), p0 = wsol_p(&w, 0.0);
      /* (R) weights the edges by (1-s^2)^{-3/2}, where p* itself is only
       * O(n^-4) accurate, so its residual shrinks like ~n^-3, slower than lam. */
      double res[3];
      size_t nr[] = {64, 256, 1024};
      for (size_t i = 0; i < 3; i++) {
        wsol v;
        res[i] = wsol_solve(&v, nr[i], kaps[k]) ? INFINITY : fabs(lam_reciprocity(&v, kaps[k]) - wsol_lam(&v));
        wsol_free(&v);
      }
      check(res[1] < res[0] / 20 && res[2] < res[1] / 20 && res[2] < 1e-8 * lam,
            "reciprocity identity (R) at kappa = %g: |lam - (1 + 2 kappa int p*/(1-s^2)^1.5)| -> 0, %.2e at n = 1024",
            kaps[k], res[2]);
      /* P1 collocation, Richardson on M, 2M, 4M (error ~ c2/M^2 + c3/M^3 + ...). */
      double pm[3], l1[3];
      size_t Ms[] = {256, 512, 1024};
      for (size_t i = 0; i < 3; i++) l1[i] = p1_lam(Ms[i], kaps[k], &pm[i]);
      double r1 = (4 * l1[1] - l1[0]) / 3, r2 = (4 * l1[2] - l1[1]) / 3, rr = (8 * r2 - r1) / 7;
      double q1 = (4 * pm[1] - pm[0]) / 3, q2 = (4 * pm[2] - pm[1]) / 3, qq = (8 * q2 - q1) / 7;
      check(fabs(rr - lam) < 1e-7 * lam,
            "P1 collocation (M = 256..1024, extrapolated) agrees on lam at kappa = %g: rel. diff %.2e", kaps[k],
            fabs(rr - lam) / lam);
      check(fabs(qq - p0) < 1e-7,
            "P1 collocation agrees on p*(0) at kappa = %g: diff %.2e", kaps[k], fabs(qq - p0));
      printf("# kappa = %g: lam = %.15g (Chebyshev n = 256), %.15g (P1 M = 1024), %.15g (P1 extrapolated)\n",
             kaps[k], lam, l1[2], rr);
      wsol_free(&w);
    }
  }

  /* Observed order of convergence of lam from three n. */
  {
    double kaps[] = {0.3, 1.0, 10.0};
    for (size_t k = 0; k < 3; k++) {
      double ref = lam_at(1024, kaps[k]);
      double e1 = fabs(lam_at(16, kaps[k]) - ref), e2 = fabs(lam_at(32, kaps[k]) - ref),
             e3 = fabs(lam_at(64, kaps[k]) - ref);
      double p1 = log2(e1 / e2), p2 = log2(e2 / e3);
      printf("# kappa = %g: |lam_n - lam_1024| = %.3e (16), %.3e (32), %.3e (64)\n", kaps[k], e1, e2, e3);
      /* kappa = 0.3 is pre-asymptotic at n = 16 (edge zone not yet resolved). */
      if (kaps[k] >= 1)
        check(p1 >= T->order && p1 < 9, "observed order at kappa = %g, n = 16 -> 32: %.2f", kaps[k], p1);
      check(p2 >= T->order && p2 < 9, "observed order at kappa = %g, n = 32 -> 64: %.2f", kaps[k], p2);
    }
  }

  /* Timing of assembly + solve (diagnostic only). */
  for (size_t n = 32; n <= 128; n *= 2) {
    wsol w;
    double best = INFINITY;
    for (int rep = 0; rep < 5; rep++) {
      if (wsol_solve(&w, n, 1.0) == 0) best = fmin(best, w.seconds);
      wsol_free(&w);
    }
    printf("# n = %zu: assembly + LU solve %.2e s (CPU)\n", n, best);
  }

  printf("1..%d\n", n_test);
  return n_fail ? 1 : 0;
}
