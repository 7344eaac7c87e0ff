/* tests/test_punch_orders.c — the observed order in n of each punch profile's half-width a0
 * (and, where it converges, p_max) on a plane boundary, against the closed forms of
 * src/punch/punch.c, by the spectral scheme at n = 64 and 128: a drop of an order below the one
 * doc/theory.md's table reports fails here.  And 0 < exponent < 1 (slope infinite at the
 * apex): a0 meets its closed form within the error estimate at three tolerances. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "impcontact.h"
#include "solve.h"
#include "tap.h"

static const char *BASE[] = {"material.E", "210e9", "material.nu", "0.3", "load.P", "1e5", NULL};

static ic_result *run(const char *const *sets, const char *n, const char *tol) {
  ic_scene *sc;
  ic_result *r = NULL;
  ic_scene_new(&sc);
  int st = IC_OK;
  for (size_t i = 0; st == IC_OK && BASE[i]; i += 2) st = ic_scene_set(sc, BASE[i], BASE[i + 1]);
  for (size_t i = 0; st == IC_OK && sets[i]; i += 2) st = ic_scene_set(sc, sets[i], sets[i + 1]);
  if (n && st == IC_OK) st = ic_scene_set(sc, "solver.method", "spectral");
  if (n && st == IC_OK) st = ic_scene_set(sc, "solver.n", n);
  if (tol && st == IC_OK) st = ic_scene_set(sc, "solver.tol", tol);
  if (st == IC_OK) ic_solve(sc, &r);
  ic_scene_free(sc);
  return r;
}

/* relative errors of a0 and p_max at n against a_plane, p_plane_max */
static void errors(const char *const *sets, const char *n, double *ea, double *ep) {
  ic_result *r = run(sets, n, NULL);
  *ea = fabs(test_get(r, "a0") / test_get(r, "a_plane") - 1.0);
  *ep = fabs(test_get(r, "p_max") / test_get(r, "p_plane_max") - 1.0);
  ic_result_free(r);
}

int main(void) {
  static const struct {
    const char *name;
    const char *sets[8];
    double qa, qp; /* orders the table reports, less a margin; 0: not checked */
  } cases[] = {
      {"wedge (k = 1)", {"punch.profile", "power", "punch.exponent", "1", "punch.coefficient", "0.02"}, 1.9, 0},
      {"k = 1.5", {"punch.profile", "power", "punch.exponent", "1.5", "punch.coefficient", "0.36"}, 2.4, 0.45},
      {"k = 3", {"punch.profile", "power", "punch.exponent", "3", "punch.coefficient", "2.4e5"}, 3.9, 2.0},
      {"flat b/R = 0.02", {"punch.profile", "flat", "punch.flat_halfwidth", "2e-4", "punch.R", "0.01"}, 1.8, 1.8},
      {"flat b/R = 0.2", {"punch.profile", "flat", "punch.flat_halfwidth", "2e-4", "punch.R", "0.001"}, 1.8, 1.8},
  };
  for (size_t c = 0; c < sizeof cases / sizeof *cases; c++) {
    double a1, p1, a2, p2;
    errors(cases[c].sets, "64", &a1, &p1);
    errors(cases[c].sets, "128", &a2, &p2);
    double qa = log2(a1 / a2), qp = log2(p1 / p2);
    tap_ok(qa >= cases[c].qa, "%s: a0 converges at order %.2f >= %.1f (errors %.2e, %.2e at n = 64, 128)",
           cases[c].name, qa, cases[c].qa, a1, a2);
    if (cases[c].qp > 0)
      tap_ok(qp >= cases[c].qp, "%s: p_max converges at order %.2f >= %.2f (errors %.2e, %.2e)", cases[c].name, qp,
             cases[c].qp, p1, p2);
  }
  /* the even exponents are analytic: at rounding already */
  {
    const char *k4[] = {"punch.profile", "power", "punch.exponent", "4", "punch.coefficient", "2e9", NULL};
    double a, p;
    errors(k4, "32", &a, &p);
    tap_ok(a < 1e-13 && p < 1e-13, "k = 4: a0 and p_max at rounding by n = 32 (%.1e, %.1e)", a, p);
  }
  /* the flat punch's errors change sign between levels: its estimate at the ladder's ceiling
   * (a triple that agrees by accident) still covers the error (ladder.c, rough_estimate) */
  {
    const char *flat[] = {"punch.profile", "flat", "punch.flat_halfwidth", "2e-4", "punch.R", "0.01", NULL};
    ic_result *r = run(flat, NULL, "1e-5");
    double err = fabs(test_get(r, "a0") / test_get(r, "a_plane") - 1.0), est = test_get(r, "error_estimate.a0");
    tap_ok(r && est >= err, "flat b/R = 0.02, tol 1e-5: a0 error %.2e <= estimate %.2e (n = %g)", err, est,
           test_get(r, "n"));
    ic_result_free(r);
  }
  /* 0 < k < 1: an infinite but integrable slope at the apex */
  const char *half[] = {"punch.profile", "power", "punch.exponent", "0.5", "punch.coefficient", "0.005", NULL};
  const char *tols[] = {"1e-3", "1e-4", NULL};
  for (size_t i = 0; tols[i]; i++) {
    ic_result *r = run(half, NULL, tols[i]);
    double err = fabs(test_get(r, "a0") / test_get(r, "a_plane") - 1.0), est = test_get(r, "error_estimate.a0");
    int warned = 0;
    for (size_t w = 0; r && w < ic_result_warning_count(r); w++)
      if (strstr(ic_result_warning(r, w), "singular at its apex like |x|^(-0.5)")) warned = 1;
    tap_ok(r && est >= err && est <= atof(tols[i]) && warned,
           "k = 0.5, tol %s: a0 within its estimate (error %.2e <= estimate %.2e), the apex warned of", tols[i], err,
           est);
    ic_result_free(r);
  }
  return tap_done();
}
