/* tests/test_schemes.c — the discretisations of the simplified problem:
 * nodes and weights, Hertz exactness, observed orders, published check values
 * (doc/theory.md §5), agreement of the methods, honesty of the estimate, and
 * which scheme solver.method = auto settles on (enriched, else mapped). */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "impcontact.h"
#include "disc/discretisation.h"
#include "level/solver.h"
#include "tap.h"

static double lam_at(const ic_disc_type *t, size_t n, double alpha0, double beta0, double *p0) {
  ic_level L;
  if (ic_level_init(&L, t, n, ic_punch_cylinder())) return NAN;
  double lam = NAN;
  if (ic_level_solve_linear(&L, beta0, alpha0) == IC_OK) {
    lam = L.x[L.m - 1];
    if (p0) *p0 = ic_level_pressure(&L, 0.0);
  }
  ic_level_free(&L);
  return lam;
}

/* Solve through the public API with extra scene keys. */
static int solve_scene(const char *text, ic_result **r) {
  ic_scene *sc;
  ic_scene_new(&sc);
  int st = ic_scene_read_string(sc, text, "<test>");
  if (st == IC_OK) st = ic_solve(sc, r);
  else *r = NULL;
  ic_scene_free(sc);
  return st;
}

/* Reference lam: the extrapolated spectral solve at n = 256 (error ~1e-14). */
static double ref_lam(double alpha0, double beta0) {
  char text[256];
  snprintf(text, sizeof text, "[model]\nalpha0 = %.17g\nbeta0 = %.17g\n[solver]\nn = 256\n", alpha0, beta0);
  ic_result *r;
  double lam = NAN;
  if (solve_scene(text, &r) == IC_OK) ic_result_get(r, "lam", &lam);
  ic_result_free(r);
  return lam;
}

/* A far finer reference: the spectral scheme at n = 300 and 450, Richardson
 * with its order 4.  Against the same at n = 600/900 it agrees to 3e-15
 * relative for beta0 <= 5 (3e-13 at beta0 = 100); the API's n = 256 value
 * (ref_lam) is off by up to 5e-14 at beta0 = 5, too close to the enriched
 * scheme's 1e-12 rounding floor for a ratio test. */
static double ref_fine_solve(double alpha0, double beta0, double *p0) {
  double pa = NAN, pb = NAN;
  double la = lam_at(&ic_disc_spectral, 300, alpha0, beta0, &pa);
  double lb = lam_at(&ic_disc_spectral, 450, alpha0, beta0, &pb);
  double f = pow(1.5, 4) - 1;
  if (p0) *p0 = pb + (pb - pa) / f;
  return lb + (lb - la) / f;
}

/* ref_fine, each (alpha0, beta0) solved once: several sections use the same scenes. */
static double ref_fine(double alpha0, double beta0, double *p0) {
  static struct {
    double a, b, lam, p0;
  } memo[32];
  static size_t used;
  for (size_t i = 0; i < used; i++)
    if (memo[i].a == alpha0 && memo[i].b == beta0) {
      if (p0) *p0 = memo[i].p0;
      return memo[i].lam;
    }
  double p = NAN, lam = ref_fine_solve(alpha0, beta0, &p);
  if (used < sizeof memo / sizeof *memo) memo[used].a = alpha0, memo[used].b = beta0, memo[used].lam = lam,
                                          memo[used++].p0 = p;
  if (p0) *p0 = p;
  return lam;
}

/* Solve alpha0, beta0 with extra [solver] lines; lam, its estimate, n and the scheme used. */
typedef struct {
  int st;
  double lam, est, n, p0;
  char method[32];
  char warning[512]; /* the first warning, if any */
} solved;

static solved solve_ab(double alpha0, double beta0, const char *solver_lines) {
  char text[512];
  snprintf(text, sizeof text, "[model]\nalpha0 = %.17g\nbeta0 = %.17g\n[solver]\n%s", alpha0, beta0,
           solver_lines);
  ic_result *r;
  solved o = {.lam = NAN, .est = NAN, .n = NAN, .p0 = NAN};
  o.st = solve_scene(text, &r);
  if (o.st == IC_OK) {
    ic_result_get(r, "lam", &o.lam);
    ic_result_get(r, "error_estimate.lam", &o.est);
    ic_result_get(r, "n", &o.n);
    ic_result_pressure(r, 0.0, &o.p0);
  }
  snprintf(o.method, sizeof o.method, "%s", r ? ic_result_method(r) : "");
  snprintf(o.warning, sizeof o.warning, "%s",
           r && ic_result_warning_count(r) ? ic_result_warning(r, 0) : "");
  ic_result_free(r);
  return o;
}

int main(void) {
  /* The paper scheme's own Gauss–Chebyshev weights (scheme/paper.c, w_k below (28)), through
   * the scheme's interface.  Its pressure interpolates phi by c_j = (2/pi) sum_k w_k phi_k
   * U_j(eta_k); for phi_k = 1 that gives p* = sqrt(1-s^2) exactly only if sum_k w_k
   * U_j(eta_k) = (pi/2) delta_j0 for every j < n, i.e. only if the weights integrate
   * sqrt(1-x^2) x^j exactly for j < n (a weight of the wrong shape or scale breaks it).
   * The normalisation row (28) of the assembled system, sum_k w_k phi_k = 1, must hold
   * the same weights: sum_k w_k = int sqrt(1-x^2) = pi/2. */
  for (size_t n = 2; n <= 64; n = 2 * n + 1) {
    ic_disc d;
    double worst = INFINITY, wsum = NAN;
    if (ic_disc_init(&d, &ic_disc_paper, n, ic_punch_cylinder()) == IC_OK) {
      double *x = calloc(d.m, sizeof *x), *M0 = malloc(d.m * d.m * sizeof *M0), *b = malloc(d.m * sizeof *b);
      if (x && M0 && b && d.type->constant_part(&d, M0, b) == IC_OK) {
        worst = 0, wsum = 0;
        for (size_t k = 0; k < n; k++) x[k] = 1.0, wsum += M0[(n + 1) + k * d.m];
        for (int i = 0; i <= 200; i++) {
          double s = -1 + i / 100.0, e = fabs(d.type->pressure(&d, x, s) - sqrt(fmax(0, 1 - s * s)));
          if (e > worst) worst = e;
        }
      }
      free(x), free(M0), free(b);
      ic_disc_release(&d);
    }
    tap_ok(worst <= 1e-13, "paper n = %zu: its weights interpolate phi = 1 to p* = sqrt(1-s^2) to %.1e", n, worst);
    tap_rel(wsum, M_PI / 2, 1e-14, "paper: the weights of its row (28) sum to int sqrt(1-x^2) = pi/2");
  }
  /* Hertz: beta0 = 0 is exact for every scheme at every n (the enriched one
   * to its rounding level: rcond ~1e-11 at n = 31, the edge functions being
   * nearly dependent on the polynomial modes; measured 4e-14). */
  {
    const ic_disc_type *types[] = {&ic_disc_paper, &ic_disc_spectral, &ic_disc_enriched};
    const double tols[] = {1e-13, 1e-13, 1e-12};
    for (int i = 0; i < 3; i++) {
      ic_level L;
      ic_level_init(&L, types[i], 31, ic_punch_cylinder());
      ic_level_solve_linear(&L, 0.0, 0.5);
      double worst = 0;
      for (int k = 0; k <= 40; k++) {
        double s = -1 + k / 20.0, e = fabs(ic_level_pressure(&L, s) - 2 / M_PI * sqrt(fmax(0, 1 - s * s)));
        if (e > worst) worst = e;
      }
      tap_rel(L.x[L.m - 1], 1.0, tols[i], types[i]->name);
      tap_ok(worst < tols[i], "%s: beta0 = 0 gives p* = (2/pi) sqrt(1-s^2) to %.1e", types[i]->name, worst);
      ic_level_free(&L);
    }
  }
  /* Published check values (doc/theory.md §5), within each scheme's error at its n. */
  {
    double ref1 = 1.77027555755, ref2 = 1.01873168696, p0;
    double l = lam_at(&ic_disc_paper, 1023, 0.5, 2.0, &p0);
    tap_rel(l, ref1, 1e-6, "paper n = 1023: lam(0.5, 2) within 1e-6 of 1.77027555755");
    tap_rel(p0, 0.61458540266, 1e-5, "paper n = 1023: p*(0) for (0.5, 2)");
    l = lam_at(&ic_disc_spectral, 128, 0.5, 2.0, &p0);
    tap_rel(l, ref1, 5e-10, "spectral n = 128 (degree 255): lam(0.5, 2)");
    tap_rel(p0, 0.61458540266, 5e-10, "spectral n = 128: p*(0) for (0.5, 2)");
    l = lam_at(&ic_disc_spectral, 128, 0.1, 0.5, &p0);
    tap_rel(l, ref2, 5e-10, "spectral n = 128: lam(0.1, 0.5)");
    tap_rel(p0, 0.63841754834, 5e-10, "spectral n = 128: p*(0) for (0.1, 0.5)");
    l = ref_lam(0.5, 2.0);
    tap_rel(l, ref1, 2e-11, "spectral extrapolated n = 256: lam(0.5, 2) to the 11 published digits");
    l = ref_lam(0.1, 0.5);
    tap_rel(l, ref2, 2e-11, "spectral extrapolated n = 256: lam(0.1, 0.5) to the 11 published digits");
  }
  /* Observed orders from three n (errors against a far finer spectral solve). */
  {
    double ref = ref_lam(0.5, 2.0);
    double e1 = fabs(lam_at(&ic_disc_paper, 63, 0.5, 2, NULL) - ref);
    double e2 = fabs(lam_at(&ic_disc_paper, 127, 0.5, 2, NULL) - ref);
    double e3 = fabs(lam_at(&ic_disc_paper, 255, 0.5, 2, NULL) - ref);
    double o1 = log(e1 / e2) / log(128.0 / 64.0), o2 = log(e2 / e3) / log(256.0 / 128.0);
    tap_ok(fabs(o1 - 2) < 0.15 && fabs(o2 - 2) < 0.15, "paper scheme: observed order %.3f, %.3f (expect 2)", o1, o2);
    e1 = fabs(lam_at(&ic_disc_spectral, 24, 0.5, 2, NULL) - ref);
    e2 = fabs(lam_at(&ic_disc_spectral, 48, 0.5, 2, NULL) - ref);
    e3 = fabs(lam_at(&ic_disc_spectral, 96, 0.5, 2, NULL) - ref);
    o1 = log(e1 / e2) / log(2.0), o2 = log(e2 / e3) / log(2.0);
    tap_ok(o1 > 3.7 && o2 > 3.7, "spectral scheme: observed order %.3f, %.3f (expect 4)", o1, o2);
  }
  /* Enriched scheme: observed order from three n against ref_fine.  The edge
   * functions take out the (1-s) log(1-s) terms that hold the plain
   * Chebyshev-U collocation at order 4; measured 9.2, 8.7 (moderate) and 8.0,
   * 7.8 (small alpha0, past its pre-asymptotic n = 15..19). */
  {
    const struct {
      double a, b;
      size_t n[3];
    } cases[] = {{0.5, 2.0, {11, 15, 23}}, {0.05, 5.0, {23, 31, 39}}};
    for (size_t c = 0; c < 2; c++) {
      double ref = ref_fine(cases[c].a, cases[c].b, NULL), e[3];
      for (int k = 0; k < 3; k++)
        e[k] = fabs(lam_at(&ic_disc_enriched, cases[c].n[k], cases[c].a, cases[c].b, NULL) - ref) / ref;
      double o1 = log(e[0] / e[1]) / log((double)cases[c].n[1] / (double)cases[c].n[0]);
      double o2 = log(e[1] / e[2]) / log((double)cases[c].n[2] / (double)cases[c].n[1]);
      tap_ok(o1 >= 6 && o2 >= 6 && e[2] < 1e-10,
             "enriched scheme (%g, %g): errors %.2e, %.2e, %.2e at n = %zu, %zu, %zu, observed order "
             "%.2f, %.2f (expect >= 6)",
             cases[c].a, cases[c].b, e[0], e[1], e[2], cases[c].n[0], cases[c].n[1], cases[c].n[2], o1, o2);
    }
  }
  /* Enriched and spectral agree: a coarse solve of one against a tol = 1e-10
   * solve of the other, within the coarse one's own estimate. */
  {
    const double pts[][2] = {{0.5, 2.0}, {0.05, 5.0}, {2.0, 0.5}};
    for (size_t i = 0; i < 3; i++) {
      double a = pts[i][0], b = pts[i][1];
      solved ec = solve_ab(a, b, "method = enriched\nn = 19\n");
      solved ef = solve_ab(a, b, "method = enriched\ntol = 1e-10\n");
      solved sc = solve_ab(a, b, "method = spectral\nn = 41\n");
      solved sf = solve_ab(a, b, "method = spectral\ntol = 1e-10\n");
      double d1 = fabs(ec.lam - sf.lam) / sf.lam, d2 = fabs(sc.lam - ef.lam) / ef.lam;
      tap_ok(ec.st == IC_OK && sf.st == IC_OK && d1 <= ec.est,
             "(%g, %g): enriched n = 19 and spectral to 1e-10 differ by %.2e <= enriched estimate %.2e", a, b,
             d1, ec.est);
      tap_ok(sc.st == IC_OK && ef.st == IC_OK && d2 <= sc.est,
             "(%g, %g): spectral n = 41 and enriched to 1e-10 differ by %.2e <= spectral estimate %.2e", a, b,
             d2, sc.est);
      double d3 = fabs(ef.lam - sf.lam) / sf.lam;
      tap_ok(d3 <= fmax(ef.est, sf.est) && ef.est <= 1e-10 && sf.est <= 1e-10,
             "(%g, %g): enriched (n = %g) and spectral (n = %g) to 1e-10 differ by %.2e <= %.2e", a, b, ef.n,
             sf.n, d3, fmax(ef.est, sf.est));
    }
  }
  /* Estimates are honest on a grid: the true error (against ref_fine) never
   * exceeds the estimate, and the estimate is at most 100x the true error, or
   * 100x a floor where the error is at rounding level.  The floor is 1e-13
   * for the spectral and paper schemes but 1e-12 for the enriched one: above
   * n ~ 30 its values scatter by ~1e-12 with the rounding of the assembly
   * (rcond 1e-11 .. 4e-13 at n = 31 .. 47; merely changing the summation
   * order of the kernel sweeps moved the error at (2, 5), n = 39, from
   * 3.3e-12 to 1.9e-13), so an error below 1e-12 there is luck, not
   * accuracy.  At tol = 1e-10 the 100x bound is then implied by the
   * tolerance; the bound that matters there is error <= estimate. */
  {
    const double alphas[] = {0.05, 0.25, 1.0, 2.0}, betas[] = {0.5, 2.0, 5.0};
    const struct {
      const char *method;
      double tol, floor_;
      const char *want; /* the scheme that solves it: auto picks by predicted cost at tol */
    } runs[] = {{"auto", 1e-8, 1e-12, "enriched"},      {"auto", 1e-10, 1e-12, "mapped"},
                {"enriched", 1e-8, 1e-12, "enriched"},  {"enriched", 1e-10, 1e-12, "enriched"},
                {"mapped", 1e-10, 1e-12, "mapped"},     {"spectral", 1e-8, 1e-13, "spectral"},
                {"spectral", 1e-10, 1e-13, "spectral"}, {"paper", 1e-5, 1e-13, "paper"}};
    enum { NRUNS = sizeof runs / sizeof *runs };
    double lo[NRUNS], hi[NRUNS];
    int bad[NRUNS] = {0};
    char lo_at[NRUNS][48], hi_at[NRUNS][48];
    for (size_t m = 0; m < NRUNS; m++) lo[m] = INFINITY, hi[m] = 0, lo_at[m][0] = hi_at[m][0] = '\0';
    for (size_t i = 0; i < 4; i++)
      for (size_t j = 0; j < 3; j++) {
        double ref = ref_fine(alphas[i], betas[j], NULL);
        for (size_t m = 0; m < NRUNS; m++) {
          char lines[128];
          snprintf(lines, sizeof lines, "method = %s\ntol = %g\n", runs[m].method, runs[m].tol);
          solved o = solve_ab(alphas[i], betas[j], lines);
          double err = fabs(o.lam - ref) / ref, ratio = o.est / err;
          const char *want = runs[m].want;
          int ok = o.st == IC_OK && err <= o.est && o.est <= 100 * fmax(err, runs[m].floor_) &&
                   !strcmp(o.method, want);
          if (!ok) {
            bad[m]++;
            tap_ok(0, "%s tol %g (%g, %g): status %d, scheme %s, n = %g: true error %.2e, estimate %.2e",
                   runs[m].method, runs[m].tol, alphas[i], betas[j], o.st, o.method, o.n, err, o.est);
          }
          if (o.st != IC_OK) continue;
          if (ratio < lo[m]) lo[m] = ratio, snprintf(lo_at[m], 48, "(%g, %g) n = %g", alphas[i], betas[j], o.n);
          if (ratio > hi[m]) hi[m] = ratio, snprintf(hi_at[m], 48, "(%g, %g) n = %g", alphas[i], betas[j], o.n);
        }
      }
    for (size_t m = 0; m < NRUNS; m++)
      tap_ok(!bad[m], "%s tol %g, 12 scenes: estimate / true error from %.3g at %s to %.3g at %s (>= 1; <= 100 "
             "above a floor of %g)", runs[m].method, runs[m].tol, lo[m], lo_at[m], hi[m], hi_at[m], runs[m].floor_);
  }
  /* The default (auto: the mapped scheme at this tolerance) at solver.tol = 1e-10 reproduces doc/theory.md §5. */
  {
    const double rows[][4] = {{0.5, 2.0, 1.77027555755, 0.61458540266}, {0.1, 0.5, 1.01873168696, 0.63841754834}};
    for (size_t i = 0; i < 2; i++) {
      solved o = solve_ab(rows[i][0], rows[i][1], "tol = 1e-10\n");
      double el = fabs(o.lam - rows[i][2]) / rows[i][2], ep = fabs(o.p0 - rows[i][3]) / rows[i][3];
      tap_ok(o.st == IC_OK && el <= 1e-10 && ep <= 1e-10 && !strcmp(o.method, "mapped"),
             "default tol = 1e-10 (%g, %g): scheme %s, n = %g, lam %.12f (rel err %.1e), p*(0) %.12f "
             "(rel err %.1e), both <= 1e-10",
             rows[i][0], rows[i][1], o.method, o.n, o.lam, el, o.p0, ep);
    }
    solved h = solve_ab(0.5, 0.0, "tol = 1e-10\n");
    tap_ok(h.st == IC_OK && h.lam == 1.0 && !strcmp(h.method, "closed-form"),
           "beta0 = 0 under auto: scheme %s, lam = %.17g", h.method, h.lam);
  }
  /* auto falls back to the mapped scheme beyond the enriched range; solver.n chooses by
   * range.  The reference at beta0 = 100 from n = 600/900: ref_fine's 300/450 is 2.8e-13
   * off there, more than the mapped scheme's error (the two agree to 1e-15). */
  {
    double la = lam_at(&ic_disc_spectral, 600, 1000.0, 100.0, NULL);
    double lb = lam_at(&ic_disc_spectral, 900, 1000.0, 100.0, NULL);
    double ref = lb + (lb - la) / (pow(1.5, 4) - 1);
    solved o = solve_ab(1000.0, 100.0, "");
    double err = fabs(o.lam - ref) / ref;
    tap_ok(o.st == IC_OK && !strcmp(o.method, "mapped") && err <= o.est && o.est <= 1e-8,
           "auto (1000, 100): beyond the enriched range (beta0 > 10), scheme %s at n = %g: true error "
           "%.2e <= estimate %.2e <= tol",
           o.method, o.n, err, o.est);
    solved e = solve_ab(1000.0, 100.0, "method = enriched\n");
    tap_ok(e.st == IC_ETOL, "method = enriched (1000, 100): status %d (IC_ETOL: no fallback when asked for)",
           e.st);
    const struct {
      size_t n;
      const char *want;
    } fixed[] = {{5, "mapped"}, {6, "enriched"}, {31, "enriched"}, {47, "enriched"}, {48, "mapped"},
                 {100, "mapped"}};
    double ref2 = ref_fine(0.5, 2.0, NULL);
    for (size_t k = 0; k < sizeof fixed / sizeof *fixed; k++) {
      char lines[64];
      snprintf(lines, sizeof lines, "n = %zu\n", fixed[k].n);
      solved f = solve_ab(0.5, 2.0, lines);
      double fe = fabs(f.lam - ref2) / ref2;
      /* n = 6 (the enriched n_min) has no coarser partner and so no estimate */
      int est_ok = fixed[k].n == 6 || fe <= f.est;
      tap_ok(f.st == IC_OK && f.n == (double)fixed[k].n && !strcmp(f.method, fixed[k].want) && est_ok,
             "auto with solver.n = %zu: scheme %s (want %s), true error %.2e, estimate %.2e", fixed[k].n,
             f.method, fixed[k].want, fe, f.est);
    }
    solved x = solve_ab(0.5, 2.0, "method = enriched\nn = 48\n");
    tap_ok(x.st == IC_EINVAL, "method = enriched, solver.n = 48: rejected (status %d)", x.st);
    /* the range rule: enriched for alpha0 >= 0.01 and beta0 <= 10 only */
    const struct {
      double a, b;
      const char *want;
    } range[] = {{0.01, 2.0, "enriched"}, {0.005, 2.0, "mapped"}, {0.5, 10.0, "enriched"},
                 {0.5, 20.0, "mapped"}};
    for (size_t k = 0; k < sizeof range / sizeof *range; k++) {
      double rf = ref_fine(range[k].a, range[k].b, NULL);
      solved g = solve_ab(range[k].a, range[k].b, "");
      double ge = fabs(g.lam - rf) / rf;
      tap_ok(g.st == IC_OK && !strcmp(g.method, range[k].want) && ge <= g.est && !g.warning[0],
             "auto (%g, %g): scheme %s (want %s), true error %.2e <= estimate %.2e, no warning",
             range[k].a, range[k].b, g.method, range[k].want, ge, g.est);
    }
    solved w = solve_ab(0.5, 20.0, "method = enriched\n");
    tap_ok(strstr(w.warning, "outside the enriched scheme's range") != NULL,
           "method = enriched at beta0 = 20: warned (%s)", w.warning);
  }
  return tap_done();
}
