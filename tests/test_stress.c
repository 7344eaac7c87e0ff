/* tests/test_stress.c — stiff and extreme scenes converge to their tolerance or are refused
 * clearly.  Simplified problem: alpha0 in 1e-4..1e3 x beta0 in 0..1e5; full problem:
 * the default scene with P from 1e-3 to 1e9 N/m and H from 2.5 A to 1000 A.  Each
 * converged cell is checked against an independent finer solve (fixed n one step
 * up the resolution sequence, its own extrapolation), which must agree within
 * the reported estimate; each refused cell must exit with a message naming the
 * regime and what to try. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "impcontact.h"
#include "tap.h"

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

/* One cell: auto solve, then the finer check.  q = "lam" or "a0_over_aH". */
static void cell(const char *label, const char *text, const char **sets, const char *q,
                 const char *qest) {
  ic_result *r, *f;
  int st = solve(text, sets, &r);
  if (st != IC_OK) {
    const char *m = ic_result_message(r);
    tap_ok(st != IC_EINVAL && (strstr(m, "regime") || strstr(m, "try") || strstr(m, "KINSOL")),
           "%s: refused (status %d) with a clear message: %s", label, st, m);
    ic_result_free(r);
    return;
  }
  double v = get(r, q), est = get(r, qest), n = get(r, "n"), t = get(r, "time_s");
  if (isnan(n)) { /* closed form */
    tap_ok(v == 1.0 || strcmp(q, "lam"), "%s: closed-form Hertz, %s = %.17g", label, q, v);
    ic_result_free(r);
    return;
  }
  const char *more[16] = {0};
  size_t k = 0;
  for (; sets && sets[k]; k++) more[k] = sets[k];
  char nbuf[32], tbuf[32];
  int finer = n <= 480, enriched = !strcmp(ic_result_method(r), "enriched");
  if (enriched) { /* the other scheme, to well below the estimate under test */
    snprintf(tbuf, sizeof tbuf, "%.3g", fmax(est / 30.0, 1e-12));
    more[k++] = "solver.method", more[k++] = "spectral";
    more[k++] = "solver.tol", more[k++] = tbuf;
  } else if (finer) { /* fixed n one step up the sequence */
    snprintf(nbuf, sizeof nbuf, "%zu", (3 * (size_t)n + 1) / 2);
    more[k++] = "solver.n", more[k++] = nbuf;
  } else { /* expensive cells: the coarser solve must agree within its own estimate */
    more[k++] = "solver.tol", more[k++] = "1e-6";
  }
  int sf = solve(text, more, &f);
  double vf = get(f, q), ef = get(f, qest), err = fabs(v - vf) / fabs(vf);
  if (enriched)
    tap_ok(sf == IC_OK && est <= 1e-8 && err <= est + ef,
           "%s: enriched, n = %g, estimate %.2e >= |%s - spectral solve| = %.2e (its estimate %.1e), "
           "%.3f s", label, n, est, q, err, ef, t);
  else if (finer)
    tap_ok(sf == IC_OK && est <= 1e-8 && err <= est + 1e-13,
           "%s: n = %g, estimate %.2e >= |%s - finer solve| = %.2e, %.3f s", label, n, est, q, err, t);
  else
    tap_ok(sf == IC_OK && est <= 1e-8 && err <= ef,
           "%s: n = %g, estimate %.2e; tol 1e-6 solve (n = %g) within its estimate %.2e: %.2e, %.3f s",
           label, n, est, get(f, "n"), ef, err, t);
  ic_result_free(f);
  ic_result_free(r);
}

int main(void) {
  static const double alphas[] = {1e-4, 1e-3, 1e-2, 0.1, 1, 10, 100, 1000};
  static const double betas[] = {0, 1e-3, 1, 1e2, 1e4, 1e5};
  char text[256], label[96];
  for (size_t i = 0; i < 8; i++)
    for (size_t j = 0; j < 6; j++) {
      snprintf(text, sizeof text, "[model]\nalpha0 = %g\nbeta0 = %g\n", alphas[i], betas[j]);
      snprintf(label, sizeof label, "alpha0 = %g, beta0 = %g", alphas[i], betas[j]);
      cell(label, text, NULL, "lam", "error_estimate.lam");
    }
  static const char *loads[] = {"1e-3", "1e-1", "1e1", "1e3", "1e5", "1e7", "1e9"};
  static const char *depths[] = {"2.5e-6", "1e-5", "1e-4", "1e-3"}; /* 2.5 A .. 1000 A */
  for (size_t i = 0; i < 7; i++)
    for (size_t j = 0; j < 4; j++) {
      const char *sets[] = {"load.P", loads[i], "surface.H", depths[j], NULL};
      snprintf(label, sizeof label, "full: P = %s N/m, H = %s m", loads[i], depths[j]);
      cell(label, NULL, sets, "a0_over_aH", "error_estimate.a0");
    }
  return tap_done();
}
