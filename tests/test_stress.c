/* tests/test_stress.c — stiff and extreme scenes converge to their tolerance or are refused
 * clearly.  Simplified problem: alpha0 in 1e-4..1e3 x beta0 in 0..1e5; full problem:
 * the default scene with P from 1e-3 to 1e9 N/m and H from 2.5 A to 1000 A.
 *
 * Every cell of the two grids is expected to succeed, with the scheme the auto rule picks
 * (closed form at beta0 = 0, enriched for alpha0 >= 0.01 and beta0 <= 10, spectral
 * elsewhere), an estimate within the tolerance 1e-8, and a true error, against an
 * independent finer reference, within the estimate the library reports.  The references:
 *   - an enriched answer: the spectral scheme to well below the estimate under test;
 *   - a spectral answer: the spectral scheme at a fixed n a quarter or a half above the
 *     answer's n (off the resolution ladder, with its own extrapolation);
 *   - a full-problem answer at n > 480 (where a finer full solve would repeat the whole
 *     Newton iteration at a larger n): the simplified problem at load.a0 = the answer's a0
 *     at a finer fixed n, whose load must reproduce the given P within the answer's
 *     error_estimate.lam (P = P_H(a0)/lam, so a P off by more than that means a wrong lam,
 *     or an a0 that does not solve the load balance).
 * Scenes the library must refuse (the resolution the regime needs beyond solver.n_max)
 * are separate cells, each expecting IC_ETOL and a message naming the needed n, the regime
 * and what to try.
 *
 * Cells left out as redundant (each a regime another cell covers; the solves at n = 2048
 * cost some 4 s each and their references as much again): beta0 = 1e5 succeeds only at
 * alpha0 = 1e-4 (the library's regime "small alpha0", n = 2048, the top of the ladder);
 * alpha0 = 1e-3 .. 1e3 there all run the spectral scheme at the same n = 2048 with
 * estimates within a factor 3 of each other, in that regime or in "large beta0", which the
 * beta0 = 1e4 row runs at n = 710 and the refusal cell alpha0 = 1e3, beta0 = 1e5 names;
 * beta0 = 1e4 not at alpha0 = 10 and 100 (between 1 and 1e3, which agree in n and regime);
 * the full cell P = 1e9, H = 2.5e-6 only as a refusal (see main). */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "impcontact.h"
#include "tap.h"

#define TOL 1e-8

static int solve(const char *text, const char **sets, ic_result **r) {
  ic_scene *sc;
  ic_scene_new(&sc);
  int st = text ? ic_scene_read_string(sc, text, "<stress>") : ic_scene_load_default(sc);
  for (size_t i = 0; st == IC_OK && sets && sets[i]; i += 2) st = ic_scene_set(sc, sets[i], sets[i + 1]);
  if (st == IC_OK) st = ic_solve(sc, r);
  else *r = NULL;
  ic_scene_free(sc);
  return st;
}

static double get(const ic_result *r, const char *k) {
  double v = NAN;
  if (r) ic_result_get(r, k, &v);
  return v;
}

static const char *method(const ic_result *r) { return r ? ic_result_method(r) : "-"; }
static const char *message(const ic_result *r) { return r ? ic_result_message(r) : "(no result)"; }

/* The auto rule's choice for these parameters (impcontact(5), solver.method = auto): the
 * enriched scheme inside its range, the mapped one inside its own, else the spectral one.
 * alpha0 and beta0 are their extremes over the solve (the full problem's follow a0). */
static const char *auto_scheme(double alpha0, double beta0) {
  if (beta0 == 0 || alpha0 == 0) return "closed-form";
  if (alpha0 >= 0.01 && beta0 <= 10) return "enriched";
  return alpha0 >= 1e-4 && beta0 <= 1e5 ? "mapped" : "spectral";
}

/* Is `got` the scheme want or one auto falls back to after it? */
static int auto_or_fallback(const char *want, const char *got) {
  static const char *order[] = {"enriched", "mapped", "spectral", NULL};
  int seen = 0;
  for (int i = 0; order[i]; i++) {
    if (!strcmp(order[i], want)) seen = 1;
    if (seen && !strcmp(order[i], got)) return 1;
  }
  return !strcmp(want, got);
}

/* sets (without load.P where load.a0 replaces it) + more pairs, NULL-terminated, in out
 * (room for 16 entries). */
static void extend(const char **out, const char **sets, const char *k1, const char *v1, const char *k2,
                   const char *v2) {
  size_t k = 0;
  for (size_t i = 0; sets && sets[i]; i += 2)
    if (strcmp(k1, "load.a0") || strcmp(sets[i], "load.P")) out[k++] = sets[i], out[k++] = sets[i + 1];
  out[k++] = k1, out[k++] = v1;
  if (k2) out[k++] = k2, out[k++] = v2;
  out[k] = NULL;
}

/* The spectral reference at a fixed n above the answer's: half above on the cheap rungs,
 * a quarter above where n > 480 (the cost grows like n^3; still off the ladder). */
static size_t finer_n(double n) {
  size_t m = (size_t)n;
  return m <= 480 ? (3 * m + 1) / 2 : m + m / 4;
}

/* A full-problem answer at large n: the simplified problem at its a0, finer. */
static void full_by_load(const char *label, const char **sets, const ic_result *r) {
  double n = get(r, "n"), est = get(r, "error_estimate.lam"), P = get(r, "P");
  char a0buf[32], nbuf[32];
  snprintf(a0buf, sizeof a0buf, "%.17g", get(r, "a0"));
  snprintf(nbuf, sizeof nbuf, "%zu", finer_n(n));
  const char *more[16];
  extend(more, sets, "load.a0", a0buf, "solver.n", nbuf);
  ic_result *f;
  int sf = solve(NULL, more, &f);
  double Pf = get(f, "P"), ef = get(f, "error_estimate.lam"), err = fabs(Pf - P) / P;
  tap_ok(sf == IC_OK && est <= TOL && get(r, "error_estimate.a0") <= TOL && err <= est + ef,
         "%s: %s, n = %g, estimate %.2e (lam) >= |P - P(a0) of a simplified solve at n = %s| / P = "
         "%.2e (its estimate %.1e), %.3f s",
         label, ic_result_method(r), n, est, nbuf, err, ef, get(r, "time_s"));
  ic_result_free(f);
}

/* One cell expected to succeed: q = "lam" or "a0_over_aH", qest its reported estimate. */
static void cell(const char *label, const char *text, const char **sets, const char *q, const char *qest) {
  ic_result *r, *f;
  int st = solve(text, sets, &r);
  double v = get(r, q), est = get(r, qest), n = get(r, "n"), t = get(r, "time_s");
  /* the full problem judges its scheme by alpha0 and beta0 over a0/a_H in [1, 1.3] (plan.c),
   * and may fall back from it */
  double rho = text ? 1.0 : get(r, "a0_over_aH");
  double ahat = get(r, "alpha0") * rho, chat = get(r, "beta0") / rho;
  const char *want = text ? auto_scheme(get(r, "alpha0"), get(r, "beta0")) : auto_scheme(ahat / 1.3, chat * 1.3);
  if (st != IC_OK || (text ? strcmp(method(r), want) != 0 : !auto_or_fallback(want, method(r)))) {
    tap_ok(0, "%s: expected to succeed with the %s scheme: status %d (%s), scheme %s", label, want, st,
           message(r), method(r));
    ic_result_free(r);
    return;
  }
  if (!strcmp(want, "closed-form")) { /* Hertz: lam = 1 and a0 = a_H exactly */
    tap_ok(v == 1.0 && isnan(n), "%s: closed-form Hertz, %s = %.17g", label, q, v);
    ic_result_free(r);
    return;
  }
  int enriched = !strcmp(method(r), "enriched");
  if (!enriched && n > 480 && !text) {
    full_by_load(label, sets, r);
    ic_result_free(r);
    return;
  }
  const char *more[16];
  char buf[32];
  if (enriched) { /* the other scheme, to well below the estimate under test */
    snprintf(buf, sizeof buf, "%.3g", fmax(est / 30.0, 1e-12));
    extend(more, sets, "solver.method", "spectral", "solver.tol", buf);
  } else {
    snprintf(buf, sizeof buf, "%zu", finer_n(n));
    extend(more, sets, "solver.n", buf, NULL, NULL);
  }
  int sf = solve(text, more, &f);
  double vf = get(f, q), ef = get(f, qest), err = fabs(v - vf) / fabs(vf);
  tap_ok(sf == IC_OK && est <= TOL && err <= est + ef,
         "%s: %s, n = %g, estimate %.2e >= |%s - %s| = %.2e (its estimate %.1e), %.3f s", label, method(r), n,
         est, q, enriched ? "spectral solve" : "finer solve", err, ef, t);
  ic_result_free(f);
  ic_result_free(r);
}

/* A cell the library must refuse: IC_ETOL, and the message names the n it would need,
 * the regime and what to try. */
static void refused(const char *label, const char *text, const char **sets, const char *regime) {
  ic_result *r;
  int st = solve(text, sets, &r);
  const char *m = message(r);
  tap_ok(st == IC_ETOL && strstr(m, "needs n >= ") && strstr(m, regime) &&
             strstr(m, "try a larger solver.n_max"),
         "%s: refused (status %d, want %d) naming the n needed, '%s' and what to try: %s", label, st, IC_ETOL,
         regime, m);
  ic_result_free(r);
}

int main(void) {
  static const double alphas[] = {1e-4, 1e-3, 1e-2, 0.1, 1, 10, 100, 1000};
  static const double betas[] = {0, 1e-3, 1, 1e2, 1e4, 1e5};
  char text[256], label[96];
  for (size_t i = 0; i < 8; i++)
    for (size_t j = 0; j < 6; j++) {
      double a = alphas[i], b = betas[j];
      if (b == 1e5 && a != 1e-4) continue;
      if (b == 1e4 && (a == 10 || a == 100)) continue;
      snprintf(text, sizeof text, "[model]\nalpha0 = %g\nbeta0 = %g\n", a, b);
      snprintf(label, sizeof label, "alpha0 = %g, beta0 = %g", a, b);
      cell(label, text, NULL, "lam", "error_estimate.lam");
    }
  static const char *loads[] = {"1e-3", "1e-1", "1e1", "1e3", "1e5", "1e7", "1e9"};
  static const char *depths[] = {"2.5e-6", "1e-5", "1e-4", "1e-3"}; /* 2.5 A .. 1000 A */
  for (size_t i = 0; i < 7; i++)
    for (size_t j = 0; j < 4; j++) {
      /* P = 1e9, H = 2.5e-6 (alpha0 = 4e-5, beta0 = 7e4, n = 1598, half this test's time):
       * the small-alpha0 regime of the cell alpha0 = 1e-4, beta0 = 1e5, whose full problem at
       * n > 480 P = 1e7 at the same H runs; kept below as a refusal at n_max = 300 */
      if (i == 6 && j == 0) continue;
      const char *sets[] = {"load.P", loads[i], "surface.H", depths[j], NULL};
      snprintf(label, sizeof label, "full: P = %s N/m, H = %s m", loads[i], depths[j]);
      cell(label, NULL, sets, "a0_over_aH", "error_estimate.a0");
    }
  /* Refusals: cells beyond the mapped scheme's range (which solves the grid's corners at
   * n <= 80), where the spectral scheme needs more than solver.n_max = 300. */
  refused("alpha0 = 1e-5, beta0 = 1e5, n_max = 300", "[model]\nalpha0 = 1e-5\nbeta0 = 1e5\n[solver]\nn_max = 300\n",
          NULL, "regime: small alpha0");
  refused("alpha0 = 1e3, beta0 = 1e6, n_max = 300", "[model]\nalpha0 = 1e3\nbeta0 = 1e6\n[solver]\nn_max = 300\n",
          NULL, "regime: large beta0");
  const char *tight[] = {"load.P", "1e9", "surface.H", "2.5e-6", "solver.n_max", "300", NULL};
  refused("full: P = 1e9 N/m, H = 2.5e-6 m, n_max = 300", NULL, tight, "regime: small alpha0");
  return tap_done();
}
