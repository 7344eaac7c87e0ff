/* tests/test_roundtrip.c — the full and the simplified problem are inverse to each other.
 *
 * The full problem (load.P given) returns the half-width a0; the simplified problem of the
 * same scene at load.a0 = that a0 must give back the load: P = P_H(a0)/lam (doc/theory.md
 * §2), so its P differs from the given one only by the two solves' errors in lam, and both
 * report an estimate of those.  The model parameters (alpha0, beta0 or kappa) are functions
 * of a0 and the layer alone and must agree to rounding; a0/a_H of the full problem is
 * sqrt(P_H(a0)/P) with the simplified problem's Hertz load P_H(a0).  Both problems run the
 * same scheme at the same n there, so the load comes back to the load iteration's accuracy.
 *
 * Scenes: the two-parameter model from a sine micro-geometry, the same model from given
 * layer parameters t and k, and the Winkler layer (t = 0); loads from 1e3 to 1e7 N/m (the
 * enriched and the spectral scheme, and the Winkler one); the load iteration by KINSOL and
 * by the Brent bracket.  Public API only.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "impcontact.h"
#include "tap.h"

/* Rounding floor for lam: the schemes' values scatter by ~1e-12 at their n (test_schemes). */
#define FLOOR 1e-12

static const struct {
  const char *name, *text;
} scenes[] = {
    {"two-parameter, sine micro-geometry",
     "[material]\nE = 210e9\nnu = 0.3\n[punch]\nR = 0.01\n[surface]\nprofile = sine\namplitude = 1e-6\n"
     "period = 1e-5\nH = 1e-4\nshape = sine\ndecay = linear\n"},
    {"two-parameter, given t and k",
     "[material]\nE = 210e9\nnu = 0.3\n[punch]\nR = 0.01\n[layer]\nt = 1e6\nk = 3e15\n"},
    {"Winkler, t = 0", "[material]\nmu = 80e9\nnu = 0.3\n[punch]\nR = 0.01\n[layer]\nt = 0\nk = 1e15\n"},
};

static int solve(const char *text, const char *k1, const char *v1, const char *nonlinear, ic_result **r) {
  ic_scene *sc;
  *r = NULL;
  if (ic_scene_new(&sc)) return IC_ENOMEM;
  int st = ic_scene_read_string(sc, text, "<roundtrip>");
  if (st == IC_OK) st = ic_scene_set(sc, k1, v1);
  if (st == IC_OK && nonlinear) st = ic_scene_set(sc, "solver.nonlinear", nonlinear);
  if (st == IC_OK) st = ic_solve(sc, r);
  ic_scene_free(sc);
  return st;
}

static double get(const ic_result *r, const char *k) {
  double v = NAN;
  if (r) ic_result_get(r, k, &v);
  return v;
}

static double rel(double a, double b) { return fabs(a - b) / fabs(b); }

static void round_trip(size_t s, const char *load, const char *nonlinear) {
  char label[160], a0buf[32];
  snprintf(label, sizeof label, "%s, P = %s N/m, %s", scenes[s].name, load, nonlinear);
  ic_result *f, *g = NULL;
  int sf = solve(scenes[s].text, "load.P", load, nonlinear, &f);
  snprintf(a0buf, sizeof a0buf, "%.17g", get(f, "a0"));
  int sg = sf == IC_OK ? solve(scenes[s].text, "load.a0", a0buf, NULL, &g) : -1;
  if (sf != IC_OK || sg != IC_OK) {
    tap_ok(0, "%s: full status %d (%s), simplified status %d (%s)", label, sf, f ? ic_result_message(f) : "-", sg,
           g ? ic_result_message(g) : "-");
    ic_result_free(f), ic_result_free(g);
    return;
  }
  double P = get(f, "P"), Pback = get(g, "P"), PH = get(g, "P_H");
  double ef = get(f, "error_estimate.lam"), eg = get(g, "error_estimate.lam"), bound = ef + eg + FLOOR;
  double e = rel(Pback, P);
  tap_ok(e <= bound && ef <= 1e-8 && eg <= 1e-8,
         "%s: a0 = %.6e m, the simplified problem gives back P to %.2e <= the estimates %.1e + %.1e",
         label, get(f, "a0"), e, ef, eg);
  /* one meaning of P_H in both problems: the plane-boundary load of the half-width a0, so
   * that P_over_PH is P/P_H in each (the full problem's is lam P, the simplified one's the
   * load of the prescribed a0) */
  double PHf = get(f, "P_H"), rf = rel(get(f, "P_over_PH"), P / PHf), rg = rel(get(g, "P_over_PH"), Pback / PH);
  tap_ok(rel(PHf, PH) <= bound && rf <= 1e-14 && rg <= 1e-14,
         "%s: P_H = %.6e N/m in both problems (%.1e apart), P_over_PH = P/P_H in each (%.1e, %.1e)", label, PHf,
         rel(PHf, PH), rf, rg);
  double worst = 0;
  const char *params[] = {"alpha0", "beta0", "kappa"};
  int both = 0;
  for (size_t i = 0; i < 3; i++) {
    double u = NAN, v = NAN;
    int hu = ic_result_get(f, params[i], &u) == IC_OK, hv = ic_result_get(g, params[i], &v) == IC_OK;
    if (hu != hv) worst = INFINITY;
    if (hu && hv) both++, worst = fmax(worst, rel(u, v));
  }
  /* At the same parameters the two problems pick the same scheme and n, so P comes back to
   * the load iteration's own accuracy, far below the discretisation estimates above. */
  int same_n = get(f, "n") == get(g, "n");
  tap_ok(both > 0 && worst <= 1e-13 && !strcmp(ic_result_method(f), ic_result_method(g)) && same_n &&
             e <= 1e-12,
         "%s: same model parameters (%d, to %.1e), scheme (%s, %s) and n (%g, %g); P back to %.1e <= 1e-12",
         label, both, worst, ic_result_method(f), ic_result_method(g), get(f, "n"), get(g, "n"), e);
  double ea = rel(get(f, "a0_over_aH"), sqrt(PH / P)), el = rel(get(f, "lam"), get(g, "lam"));
  double ep = rel(get(f, "P_over_PH"), get(g, "P_over_PH"));
  tap_ok(ea <= 0.5 * bound + FLOOR && el <= bound && ep <= bound,
         "%s: a0/a_H = sqrt(P_H(a0)/P) to %.1e, lam to %.1e, P/P_H to %.1e", label, ea, el, ep);
  ic_result_free(f), ic_result_free(g);
}

int main(void) {
  static const char *loads[] = {"1e3", "1e5", "1e7"};
  static const char *nonlinears[] = {"kinsol", "bracket"};
  for (size_t s = 0; s < sizeof scenes / sizeof *scenes; s++)
    for (size_t i = 0; i < 3; i++)
      for (size_t k = 0; k < 2; k++) round_trip(s, loads[i], nonlinears[k]);
  return tap_done();
}
