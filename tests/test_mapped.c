/* tests/test_mapped.c — the mapped angle scheme (solver.method = mapped, MATH.md §6):
 * the Hertz limit exactly, the published check values, lam on the stiff cells of MATH §6
 * against an independent reference (the spectral scheme at n = 1536 and 2048,
 * Richardson with its order 4, computed once and recorded below) and on moderate cells
 * against the spectral scheme at n = 300/450 (computed here), the full problem against
 * the enriched scheme (KINSOL and the bracket), honesty of the estimate on a seeded
 * grid, and the Cauchy-correction cache under concurrent solves. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>

#include "impcontact.h"
#include "level/solver.h"
#include "tap.h"

static double level_lam(const ic_disc_type *t, size_t n, double alpha0, double beta0, ic_level *keep) {
  ic_level L;
  if (ic_level_init(&L, t, n, ic_punch_cylinder())) return NAN;
  double lam = NAN;
  if (ic_level_solve_linear(&L, beta0, alpha0) == IC_OK) lam = L.x[L.m - 1];
  if (keep) *keep = L;
  else ic_level_free(&L);
  return lam;
}

typedef struct {
  int st;
  double lam, est, est_pmax, n, rho, est_a0;
  char method[16];
} answer;

/* The default scene (the full problem) with sets applied, or (nondimensional) an empty
 * scene with them. */
static answer solve_sets(int physical, const char *const *sets) {
  ic_scene *sc;
  answer o = {.lam = NAN, .est = NAN, .n = NAN, .rho = NAN};
  if (ic_scene_new(&sc)) return o.st = IC_ENOMEM, o;
  int st = physical ? ic_scene_load_default(sc) : IC_OK;
  for (size_t i = 0; !st && sets[i]; i += 2) st = ic_scene_set(sc, sets[i], sets[i + 1]);
  ic_result *r = NULL;
  if (!st) st = ic_solve(sc, &r);
  o.st = st;
  if (st) printf("# status %d: %s\n", st, r ? ic_result_message(r) : "");
  if (!st) {
    ic_result_get(r, "lam", &o.lam);
    ic_result_get(r, "error_estimate.lam", &o.est);
    ic_result_get(r, "error_estimate.p_max", &o.est_pmax);
    ic_result_get(r, "error_estimate.a0", &o.est_a0);
    ic_result_get(r, "a0_over_aH", &o.rho);
    ic_result_get(r, "n", &o.n);
    snprintf(o.method, sizeof o.method, "%s", ic_result_method(r));
  }
  ic_result_free(r);
  ic_scene_free(sc);
  return o;
}

static answer solve_ab(double alpha0, double beta0, const char *tol) {
  char a[32], b[32];
  snprintf(a, sizeof a, "%.17g", alpha0);
  snprintf(b, sizeof b, "%.17g", beta0);
  const char *sets[] = {"model.alpha0", a, "model.beta0", b, "solver.method", "mapped", "solver.tol", tol, NULL};
  return solve_sets(0, sets);
}

/* beta0 = 0 exactly: p* = (2/pi) sin(th) = (2/pi) sin(g(t)) is not a finite sum of the
 * modes, but its coefficients fall faster than geometrically (Bessel-like in a/4). */
static void hertz_limit(void) {
  const size_t Ks[] = {16, 24, 32};
  for (size_t i = 0; i < 3; i++) {
    ic_level L;
    double lam = level_lam(&ic_disc_mapped, Ks[i], 0.5, 0.0, &L);
    double worst = 0.0;
    for (double s = -0.999; s < 1.0; s += 0.037) {
      double p = ic_level_pressure(&L, s), want = 2.0 / M_PI * sqrt((1.0 - s) * (1.0 + s));
      worst = fmax(worst, fabs(p - want));
    }
    ic_level_free(&L);
    tap_ok(fabs(lam - 1.0) <= 1e-13 && worst <= 1e-13,
           "Hertz limit beta0 = 0 at K = %zu: |lam - 1| = %.1e, max |p* - (2/pi) sqrt(1-s^2)| = %.1e",
           Ks[i], fabs(lam - 1.0), worst);
  }
}

/* MATH §5: lam to the 12 digits published. */
static void published(void) {
  static const double cells[][3] = {{0.5, 2, 1.77027555755}, {0.1, 0.5, 1.01873168696}};
  for (size_t i = 0; i < 2; i++) {
    answer o = solve_ab(cells[i][0], cells[i][1], "1e-10");
    double err = fabs(o.lam - cells[i][2]) / cells[i][2];
    tap_ok(!o.st && err <= 5e-12 && o.est <= 1e-10,
           "published value alpha0 = %g, beta0 = %g: lam %.12f (rel %.1e), n = %g, estimate %.1e",
           cells[i][0], cells[i][1], o.lam, err, o.n, o.est);
  }
}

/* The stiff cells of MATH §6.  Reference: the spectral scheme at n = 1536 and 2048 (its
 * levels, 15 digits), lam extrapolated with ratio 4/3 and order 4.  Uncertainty: a tenth
 * of the extrapolation's step (3.1e-11, 2.3e-11, 1.2e-12, 2.2e-13, 1.1e-13); the mapped
 * scheme at K = 128 lies 6.8e-13, 7.9e-13, 4e-15, 4e-15, 9e-15 from these. */
typedef struct {
  double alpha0, beta0, lam, unc;
} ref_cell;
static const ref_cell stiff_refs[] = {
    {0.01, 1e4, 5.67216594593998, 3.1e-12},   {0.001, 1e4, 1.07243758236235, 2.3e-12},
    {10, 1e3, 1426.14343551766, 1.2e-13},     {0.01, 1e2, 1.06214097210294, 3e-14},
    {100, 1e2, 157.43152889705, 2e-14},
};

static void stiff_cells(void) {
  for (size_t i = 0; i < sizeof stiff_refs / sizeof *stiff_refs; i++) {
    const ref_cell *c = &stiff_refs[i];
    static const char *const tols[] = {"1e-8", "1e-10"};
    for (size_t k = 0; k < 2; k++) {
      answer o = solve_ab(c->alpha0, c->beta0, tols[k]);
      double err = fabs(o.lam - c->lam) / c->lam, tol = atof(tols[k]);
      tap_ok(!o.st && err <= tol + c->unc && o.est + c->unc >= err,
             "stiff cell alpha0 = %g, beta0 = %g, tol %s: K = %g, error %.1e against the spectral "
             "reference (+- %.0e), estimate %.1e",
             c->alpha0, c->beta0, tols[k], o.n, err, c->unc, o.est);
    }
  }
}

/* Moderate cells: the spectral scheme at n = 300 and 450, Richardson (test_schemes.c's
 * ref_fine: 3e-15 for beta0 <= 5). */
static void moderate_cells(void) {
  static const double cells[][2] = {{0.05, 5}, {2, 2}, {50, 0.01}, {1e-3, 1}, {0.3, 10}};
  double f = pow(1.5, 4) - 1;
  for (size_t i = 0; i < sizeof cells / sizeof *cells; i++) {
    double a = cells[i][0], b = cells[i][1];
    double la = level_lam(&ic_disc_spectral, 300, a, b, NULL), lb = level_lam(&ic_disc_spectral, 450, a, b, NULL);
    double ref = lb + (lb - la) / f, unc = fabs(lb - la) / f / fabs(ref) + 1e-14;
    answer o = solve_ab(a, b, "1e-10");
    double err = fabs(o.lam - ref) / ref;
    tap_ok(!o.st && err <= 1e-10 + unc && o.est + unc >= err,
           "moderate cell alpha0 = %g, beta0 = %g, tol 1e-10: K = %g, error %.1e (reference +- %.0e), "
           "estimate %.1e",
           a, b, o.n, err, unc, o.est);
  }
}

/* The default physical scene (the full problem): mapped against enriched, each with KINSOL
 * and with the bracket. */
static void full_problem(void) {
  static const char *const nls[] = {"kinsol", "bracket"};
  answer m[2], e[2];
  for (size_t i = 0; i < 2; i++) {
    const char *sm[] = {"solver.method", "mapped", "solver.nonlinear", nls[i], "solver.tol", "1e-10", NULL};
    const char *se[] = {"solver.method", "enriched", "solver.nonlinear", nls[i], "solver.tol", "1e-10", NULL};
    m[i] = solve_sets(1, sm);
    e[i] = solve_sets(1, se);
  }
  for (size_t i = 0; i < 2; i++) {
    double d = fabs(m[i].rho - e[i].rho) / e[i].rho;
    tap_ok(!m[i].st && !e[i].st && d <= m[i].est_a0 + e[i].est_a0,
           "full problem (%s): a0/a_H %.15g (mapped, K = %g, estimate %.1e) against %.15g (enriched, "
           "estimate %.1e): %.1e apart",
           nls[i], m[i].rho, m[i].n, m[i].est_a0, e[i].rho, e[i].est_a0, d);
  }
  double d = fabs(m[0].rho - m[1].rho) / m[0].rho;
  tap_ok(d <= 1e-13 && m[0].n == m[1].n, "full problem: KINSOL and the bracket agree (%.1e apart, K = %g)", d,
         m[0].n);
}

/* Estimate >= true error on a seeded grid, alpha0 in [1e-4, 1e3], beta0 in [1e-3, 1e5],
 * log-uniform, at tol 1e-6 and 1e-8.  The truth is the scheme itself at K = 128, whose
 * distance to K = 96 bounds its own error (allowed for). */
static void honesty(void) {
  enum { CELLS = 24 };
  unsigned seed = 16;
  size_t bad = 0, solves = 0;
  double ratios[2 * CELLS];
  size_t nr = 0;
  for (size_t c = 0; c < CELLS; c++) {
    seed = seed * 1103515245u + 12345u;
    double a = pow(10.0, -4.0 + 7.0 * (double)(seed >> 8 & 0xffff) / 65535.0);
    seed = seed * 1103515245u + 12345u;
    double b = pow(10.0, -3.0 + 8.0 * (double)(seed >> 8 & 0xffff) / 65535.0);
    double truth = level_lam(&ic_disc_mapped, 128, a, b, NULL);
    double unc = fabs(level_lam(&ic_disc_mapped, 96, a, b, NULL) - truth) / truth + 1e-14;
    static const char *const tols[] = {"1e-6", "1e-8"};
    for (size_t k = 0; k < 2; k++) {
      answer o = solve_ab(a, b, tols[k]);
      double err = fabs(o.lam - truth) / truth;
      solves++;
      if (o.st || o.est + unc < err) {
        bad++;
        printf("# alpha0 = %.6g, beta0 = %.6g, tol %s: status %d, K = %g, estimate %.2e, error %.2e\n", a, b,
               tols[k], o.st, o.n, o.est, err);
      }
      if (err > 1e-13 && err > 10 * unc) ratios[nr++] = o.est / err;
    }
  }
  for (size_t i = 1; i < nr; i++)
    for (size_t j = i; j > 0 && ratios[j - 1] > ratios[j]; j--) {
      double x = ratios[j];
      ratios[j] = ratios[j - 1], ratios[j - 1] = x;
    }
  tap_ok(bad == 0, "honesty: %zu solves on a seeded grid, estimate of lam >= its error in all but %zu "
                   "(estimate/error: median %.0f, max %.0f over %zu resolved errors)",
         solves, bad, nr ? ratios[nr / 2] : 0.0, nr ? ratios[nr - 1] : 0.0, nr);
}

/* Several threads building the same K for the first time share one cache entry. */
static int thread_solve(void *arg) {
  double *out = arg;
  *out = level_lam(&ic_disc_mapped, 52, 0.01, 1e4, NULL); /* a K no other test uses */
  return 0;
}

static void threads(void) {
  enum { T = 4 };
  thrd_t th[T];
  double lam[T];
  for (int i = 0; i < T; i++) thrd_create(&th[i], thread_solve, &lam[i]);
  for (int i = 0; i < T; i++) thrd_join(th[i], NULL);
  double again = level_lam(&ic_disc_mapped, 52, 0.01, 1e4, NULL);
  int same = 1;
  for (int i = 0; i < T; i++) same &= lam[i] == again;
  tap_ok(same && isfinite(again), "%d threads on a fresh K share the Cauchy correction: bit-identical lam %.15g",
         T, again);
}

int main(void) {
  hertz_limit();
  published();
  stiff_cells();
  moderate_cells();
  full_problem();
  honesty();
  threads();
  return tap_done();
}
