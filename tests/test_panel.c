/* tests/test_panel.c — the panel scheme (src/scheme/panel.c, issue #28): punches declare their
 * non-smooth points (ic_punch_breakpoints), solver.method = auto takes the panel scheme for
 * them and not for the cylinder, and on the plane boundary at solver.tol = 1e-10 the flat punch
 * with rounded corners and the power laws of exponent 1, 1.5, 3, 5 meet their closed forms
 * (a0, the load, p* at 21 points) within 1e-10, with estimates not below the errors; on the
 * micro-undulated boundary the fretting pad meets a solve at n = 22 within its estimate; the
 * wedge's log-singular apex is reported as such, with its coefficient.
 * IC_TEST_VERBOSE=1 prints every error (doc/validation.md, "The panel scheme"). */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "impcontact.h"
#include "punch/punch.h"
#include "solve.h"
#include "tap.h"

static const double E = 210e9, NU = 0.3; /* the default scene's steel */
static int verbose;

static int solve_keys(const char *const *keys, ic_result **r) {
  const char *const *lists[] = {keys};
  return test_solve(1, lists, 1, r);
}

/* The worst relative error of p* at s = k/21, k = 0..20 (k = 0 skipped where the apex is
 * log-singular), against the plane-boundary closed form of pu at the half-width a. */
static double pressure_error(const ic_result *r, const ic_punch *pu, double a, int skip_apex) {
  ic_punch q = *pu;
  ic_punch_set_reference(&q, a);
  double worst = 0.0;
  for (int k = skip_apex ? 1 : 0; k <= 20; k++) {
    double s = k / 21.0, p = NAN, want = ic_punch_plane_pstar(&q, s);
    ic_result_pressure(r, s, &p);
    worst = fmax(worst, fabs(p / want - 1.0));
  }
  return worst;
}

/* One punch on the plane boundary: the full problem (load P: a0 against width_from_load) and
 * the simplified one (load.a0 = that width: lam = 1 is the closed-form load), both at 1e-10. */
static void plane_case(const char *name, const char *const *punch_keys, const ic_punch *pu, double P, int log_apex) {
  double mu = E / (2.0 * (1.0 + NU)), a = ic_punch_width_from_load(pu, mu, NU, P);
  char Ps[32], as[32];
  snprintf(Ps, sizeof Ps, "%.17g", P);
  snprintf(as, sizeof as, "%.17g", a);
  const char *common[] = {"surface.profile", "none", "solver.tol", "1e-10", NULL};
  const char *full[] = {"load.P", Ps, NULL}, *simp[] = {"load.a0", as, NULL};
  for (int problem = 0; problem < 2; problem++) {
    const char *const *lists[] = {punch_keys, common, problem ? simp : full};
    ic_result *r = NULL;
    int st = test_solve(1, lists, 3, &r);
    const char *method = r ? ic_result_method(r) : "none";
    tap_ok(st == IC_OK && !strcmp(method, "panel"), "%s, %s problem: solved by the panel scheme (%s, status %d)",
           name, problem ? "simplified" : "full", method, st);
    if (st) {
      ic_result_free(r);
      continue;
    }
    double e_p = pressure_error(r, pu, a, log_apex), n = test_get(r, "n");
    double est_lam = test_get(r, "error_estimate.lam"), est_a0 = test_get(r, "error_estimate.a0");
    double est = problem ? est_lam : fmax(est_lam, est_a0);
    double e = problem ? fabs(test_get(r, "lam") - 1.0) : fabs(test_get(r, "a0") / a - 1.0);
    if (verbose)
      printf("# %s %s: n = %.0f, %s error %.2e (estimate %.2e), p* at 21 points %.2e, %.2f ms\n", name,
             problem ? "simplified" : "full", n, problem ? "load" : "a0", e, est, e_p, 1e3 * test_get(r, "time_s"));
    tap_ok(e <= 1e-10, "%s: %s within 1e-10 of the closed form (%.2e)", name, problem ? "the load" : "a0", e);
    tap_ok(est >= e, "%s: its estimate %.2e is not below that error", name, est);
    tap_ok(e_p <= 1e-10, "%s: p* at 21 points within 1e-10 of the closed form (%.2e)", name, e_p);
    ic_result_free(r);
  }
}

static void breakpoints(void) {
  double s[4], o[4];
  ic_punch flat = ic_punch_flat(0.5e-4, 0.01);
  ic_punch_set_reference(&flat, 1e-4);
  size_t n = ic_punch_breakpoints(&flat, s, o, 4);
  tap_ok(n == 2 && s[0] == -0.5 && s[1] == 0.5 && o[0] == 1.0 && o[1] == 1.0,
         "the flat declares its corners +-b/a0 as kinks (order 1)");
  ic_punch moved = ic_punch_at(&flat, 1.25);
  n = ic_punch_breakpoints(&moved, s, o, 4);
  tap_ok(n == 2 && fabs(s[1] - 0.4) < 1e-15, "they move with rho = a0/a_ref (0.5/1.25)");
  ic_punch wedge = ic_punch_power(0.02, 1.5);
  n = ic_punch_breakpoints(&wedge, s, o, 4);
  tap_ok(n == 1 && s[0] == 0.0 && o[0] == 0.5, "the power law k = 1.5 declares its apex, order k - 1");
  ic_punch even = ic_punch_power(1.0, 4.0);
  tap_ok(ic_punch_breakpoints(&even, NULL, NULL, 0) == 0, "an even power law declares none");
  tap_ok(ic_punch_breakpoints(ic_punch_cylinder(), NULL, NULL, 0) == 0, "the cylinder declares none");
}

static void choice(void) {
  ic_result *r = NULL;
  const char *cyl[] = {NULL};
  int st = solve_keys(cyl, &r);
  tap_ok(st == IC_OK && strcmp(ic_result_method(r), "panel") != 0,
         "auto does not take the panel scheme for the cylinder (%s)", r ? ic_result_method(r) : "none");
  ic_result_free(r);
  const char *named[] = {"solver.method", "panel", NULL};
  st = solve_keys(named, &r);
  int warned = 0;
  for (size_t i = 0; r && i < ic_result_warning_count(r); i++)
    warned |= strstr(ic_result_warning(r, i), "declares no non-smooth points") != NULL;
  tap_ok(warned, "named for the cylinder, the panel scheme warns that it does not apply");
  ic_result_free(r);
}

/* The fretting pad (examples/fretting-pad.scene) at 1e-10 against n = 22 of the same scheme. */
static void fretting(void) {
  const char *keys[] = {"punch.profile", "flat", "punch.flat_halfwidth", "2e-4", "punch.R", "0.01",
                        "output.flat_layer", "no", "solver.tol", "1e-10", NULL};
  const char *ref_keys[] = {"punch.profile", "flat", "punch.flat_halfwidth", "2e-4", "punch.R", "0.01",
                            "output.flat_layer", "no", "solver.method", "panel", "solver.n", "22", NULL};
  ic_result *r = NULL, *ref = NULL;
  int st = solve_keys(keys, &r), st_ref = solve_keys(ref_keys, &ref);
  tap_ok(st == IC_OK && st_ref == IC_OK && !strcmp(ic_result_method(r), "panel"),
         "the fretting pad meets solver.tol = 1e-10 by the panel scheme (status %d)", st);
  double e = fabs(test_get(r, "a0") / test_get(ref, "a0") - 1.0), est = test_get(r, "error_estimate.a0");
  double ep = fabs(test_get(r, "p_max") / test_get(ref, "p_max") - 1.0), estp = test_get(r, "error_estimate.p_max");
  if (verbose)
    printf("# fretting pad: n = %.0f, a0 %.2e (estimate %.2e), p_max %.2e (estimate %.2e)\n", test_get(r, "n"), e,
           est, ep, estp);
  tap_ok(e <= fmax(est, 1e-12) && ep <= fmax(estp, 1e-12),
         "its a0 and p_max within their estimates of n = 22 (%.1e <= %.1e, %.1e <= %.1e)", e, est, ep, estp);
  ic_result_free(r);
  ic_result_free(ref);
}

/* The wedge's apex: p_max is reported infinite, with p* ~ C* ln(1/|s|), C* = lam/pi; the
 * solution's own slope in ln s near the apex (s = 1e-8 .. 1e-10, where the next term, of order
 * s ln s, is below 1e-7 of it) must agree, on the micro-undulated boundary as on the plane.  On
 * the Winkler layer the apex is bounded: no log coefficient. */
static void log_apex(void) {
  const char *layers[][3] = {{"surface.profile", "sine", "the layer"}, {"surface.profile", "none", "the plane boundary"}};
  for (int i = 0; i < 2; i++) {
    const char *keys[] = {"punch.profile", "power", "punch.exponent", "1", "punch.coefficient", "0.02", "load.P", "5e5",
                          layers[i][0], layers[i][1], "solver.tol", "1e-10", "output.flat_layer", "no", NULL};
    ic_result *r = NULL;
    int st = solve_keys(keys, &r);
    double p1 = NAN, p2 = NAN, pmax = NAN;
    if (!st) ic_result_pressure(r, 1e-8, &p1), ic_result_pressure(r, 1e-10, &p2);
    double c = test_get(r, "pstar_log_coefficient"), slope = (p2 - p1) / log(100.0);
    (void)ic_result_get(r, "p_max", &pmax);
    tap_ok(st == IC_OK && isinf(pmax), "wedge on %s: p_max reported infinite (%g)", layers[i][2], pmax);
    tap_ok(fabs(c / (test_get(r, "lam") / M_PI) - 1.0) < 1e-15 && fabs(slope / c - 1.0) < 1e-6,
           "wedge on %s: p* ~ C* ln(1/|s|), C* = lam/pi = %.10g, the solution's slope %.10g", layers[i][2], c, slope);
    double C = test_get(r, "p_log_coefficient"), want = E / (1.0 - NU * NU) * 0.02 / M_PI;
    tap_ok(fabs(C / want - 1.0) < 1e-14, "wedge on %s: C = E* cot(alpha)/pi = %.10g Pa (%.10g)", layers[i][2], C, want);
    ic_result_free(r);
  }
  const char *winkler[] = {"punch.profile", "power", "punch.exponent", "1", "punch.coefficient", "0.02", "load.P", "5e5",
                           "layer.t", "0", "layer.k", "3e15", "solver.tol", "1e-3",
                           "output.flat_layer", "no", NULL};
  ic_result *r = NULL;
  int st = solve_keys(winkler, &r);
  double c = 0.0;
  tap_ok(st == IC_OK && ic_result_get(r, "p_log_coefficient", &c) == IC_ENOTFOUND && isfinite(test_get(r, "p_max")),
         "wedge on the Winkler layer: bounded at the apex, no log coefficient (status %d)", st);
  ic_result_free(r);
}

int main(void) {
  verbose = getenv("IC_TEST_VERBOSE") != NULL;
  breakpoints();
  choice();
  /* flats of b/R = 1e-3, 0.1 and 10, the contact 2 %, 100 % and 1900 % wider than the flat */
  const struct {
    const char *b, *R;
    double q;
  } flats[] = {{"1e-5", "0.01", 0.98}, {"1e-3", "0.01", 0.5}, {"0.1", "0.01", 0.05}};
  for (size_t i = 0; i < sizeof flats / sizeof *flats; i++) {
    const char *keys[] = {"punch.profile", "flat", "punch.flat_halfwidth", flats[i].b, "punch.R", flats[i].R, NULL};
    double b = atof(flats[i].b), R = atof(flats[i].R), mu = E / (2.0 * (1.0 + NU));
    ic_punch pu = ic_punch_flat(b, R);
    char name[64];
    snprintf(name, sizeof name, "flat b/R = %g, b/a = %g", b / R, flats[i].q);
    plane_case(name, keys, &pu, ic_punch_load_from_width(&pu, mu, NU, b / flats[i].q), 0);
  }
  const char *exps[] = {"1", "1.5", "3", "5"}, *coefs[] = {"0.02", "1", "1e3", "1e9"};
  for (size_t i = 0; i < 4; i++) {
    const char *keys[] = {"punch.profile", "power", "punch.exponent", exps[i], "punch.coefficient", coefs[i], NULL};
    ic_punch pu = ic_punch_power(atof(coefs[i]), atof(exps[i]));
    char name[64];
    snprintf(name, sizeof name, "power law k = %s", exps[i]);
    plane_case(name, keys, &pu, 1e5, atof(exps[i]) == 1.0);
  }
  fretting();
  log_apex();
  return tap_done();
}
