/* tests/test_complete.c — complete contact of a flat with sharp corners (punch.R = 0;
 * src/level/complete.c): the plane-boundary closed form p = P/(pi sqrt(b^2 - x^2)) to 1e-12; on a
 * layer the ladder converges at the order it is documented to (edge coefficient n^-2, centre
 * pressure about n^-4), two n agree, the estimate is at least the true error (against an
 * extrapolated fine reference); beta0 -> 0 is continuous; the rounded flat tends to it as
 * R -> 0; Winkler, load.a0 and too sharp rounded corners are refused with their reasons. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "impcontact.h"
#include "level/complete.h"
#include "problem/kind.h"
#include "solve.h"
#include "tap.h"

static const char *FLAT[] = {"punch.profile", "flat", "punch.flat_halfwidth", "2e-4", "material.E", "210e9",
                             "material.nu", "0.3", "load.P", "1e5", NULL};
static const char *SURF[] = {"surface.profile", "sine", "surface.amplitude", "1e-6", "surface.period", "1e-5",
                             "surface.H", "1e-4", NULL};

static int run(const char **a, const char **b, const char **c, ic_result **r) {
  const char *const *lists[] = {a, b, c};
  return test_solve(0, lists, 3, r);
}

static double edge_at(double alpha0, double beta0, size_t m, double *centre) {
  double *c = malloc(m * sizeof *c);
  int st = ic_complete_coefficients(alpha0, beta0, m, c);
  double e = st ? NAN : ic_complete_edge(c, m);
  if (centre) *centre = st ? NAN : ic_complete_pstar(c, m, 0.0);
  free(c);
  return e;
}

int main(void) {
  gsl_set_error_handler_off();
  const double P = 1e5, b = 2e-4;
  /* the plane boundary: closed form */
  ic_result *r;
  const char *sharp[] = {"punch.R", "0", NULL};
  int st = run(FLAT, sharp, NULL, &r);
  tap_ok(st == IC_OK, "plane boundary, R = 0: solved (%s)", st ? ic_result_message(r) : "ok");
  tap_rel(test_get(r, "edge_coefficient"), P / M_PI, 1e-12, "plane: edge coefficient C = P/pi");
  tap_rel(test_get(r, "p_centre"), P / (M_PI * b), 1e-12, "plane: p(0) = P/(pi b)");
  tap_rel(test_get(r, "a0"), b, 1e-15, "plane: a0 = b");
  double worst = 0.0;
  for (double s = -0.95; s < 0.96; s += 0.05) {
    double ps;
    ic_result_pressure(r, s, &ps);
    worst = fmax(worst, fabs(ps * M_PI * sqrt(1 - s * s) - 1.0));
  }
  tap_ok(worst < 1e-12, "plane: p* = 1/(pi sqrt(1 - s^2)) (max rel err %.1e)", worst);
  ic_result_free(r);
  /* the expansion itself at beta0 = 0, whatever n: c_0 = 1/pi, the rest 0 */
  double ce;
  tap_rel(edge_at(0.5, 0.0, 24, &ce), 1.0 / M_PI, 1e-12, "beta0 = 0: sum c = 1/pi");
  /* continuity as beta0 -> 0: the edge coefficient departs from 1/pi linearly in beta0 */
  double d1 = edge_at(0.5, 1e-3, 48, NULL) - 1 / M_PI, d2 = edge_at(0.5, 1e-4, 48, NULL) - 1 / M_PI;
  tap_ok(fabs(d1) > 0 && fabs(d2 / d1 - 0.1) < 2e-3, "beta0 -> 0: continuous, linear (d(1e-4)/d(1e-3) = %.6f)",
         d2 / d1);
  /* convergence at (alpha0, beta0) = (0.5, 2): observed orders over doublings of n */
  double e[5], c[5];
  size_t ms[5] = {32, 64, 128, 256, 384};
  for (int i = 0; i < 5; i++) e[i] = edge_at(0.5, 2.0, ms[i], &c[i]);
  double qe1 = log2(fabs(e[1] - e[0]) / fabs(e[2] - e[1])), qe2 = log2(fabs(e[2] - e[1]) / fabs(e[3] - e[2]));
  double qc1 = log2(fabs(c[1] - c[0]) / fabs(c[2] - c[1])), qc2 = log2(fabs(c[2] - c[1]) / fabs(c[3] - c[2]));
  tap_ok(qe1 > 1.9 && qe2 > 1.9, "edge coefficient converges at order 2 (observed %.2f, %.2f)", qe1, qe2);
  tap_ok(qc1 > 3.5 && qc2 > 3.5, "centre pressure converges at order about 4 (observed %.2f, %.2f)", qc1, qc2);
  /* Richardson at order 2 from 256, 384: the reference for the estimate */
  double eref = e[4] + (e[4] - e[3]) / (pow(384.0 / 256.0, 2) - 1.0), cref = c[4];
  tap_ok(fabs(e[3] - e[4]) / e[4] < 5e-6 && fabs(c[3] - c[4]) / c[4] < 5e-11,
         "two n agree: 256 and 384 (edge %.1e, centre %.1e)", fabs(e[3] - e[4]) / e[4], fabs(c[3] - c[4]) / c[4]);
  tap_rel(eref, 0.41812115, 2e-7, "edge coefficient (0.5, 2): C/P = 0.41812115");
  for (double tol = 1e-3; tol >= 1e-5; tol /= 10) {
    ic_complete cc;
    char msg[256];
    st = ic_complete_solve(0.5, 2.0, 0, 384, tol, &cc, msg, sizeof msg);
    double te = fabs(cc.edge - eref) / eref, tc = fabs(cc.centre - cref) / cref;
    tap_ok(st == IC_OK && cc.est_edge >= te && cc.est_centre >= tc && cc.est_edge <= tol,
           "tol %g: n = %zu, estimate %.2g >= error %.2g (edge), %.2g >= %.2g (centre)", tol, cc.m, cc.est_edge,
           te, cc.est_centre, tc);
    ic_complete_free(&cc);
  }
  /* the micro-undulated boundary: the rounded flat tends to the sharp one as R -> 0 */
  const char *loose[] = {"solver.tol", "1e-3", NULL};
  st = run(FLAT, SURF, (const char *[]){"punch.R", "0", "solver.tol", "1e-4", NULL}, &r);
  double pc = test_get(r, "p_centre");
  tap_ok(st == IC_OK && test_get(r, "error_estimate.edge_coefficient") <= 1e-4,
         "layer, R = 0: solved, n = %g, estimate %.2g", test_get(r, "n"), test_get(r, "error_estimate.edge_coefficient"));
  ic_result_free(r);
  double dev[2];
  const char *Rs[2] = {"1e-3", "1e-4"};
  for (int i = 0; i < 2; i++) {
    ic_result *q;
    const char *set[] = {"punch.R", Rs[i], "solver.tol", "1e-3", NULL};
    run(FLAT, SURF, set, &q);
    double ps;
    ic_result_pressure(q, 0.0, &ps);
    dev[i] = fabs(ps * test_get(q, "P") / test_get(q, "a0") - pc) / pc;
    ic_result_free(q);
  }
  (void)loose;
  tap_ok(dev[1] < dev[0] && dev[1] < 0.015, "R -> 0: the rounded flat's p(0) tends to the sharp one (%.3f, %.3f off)",
         dev[0], dev[1]);
  /* refusals */
  {
    ic_scene *sc;
    ic_scene_new(&sc);
    for (size_t i = 0; FLAT[i]; i += 2) ic_scene_set(sc, FLAT[i], FLAT[i + 1]);
    ic_scene_set(sc, "punch.R", "0");
    char msg[512] = "";
    FILE *devnull = fopen("/dev/null", "w");
    st = ic_convergence_write(sc, devnull, IC_FORMAT_TEXT, msg, sizeof msg);
    tap_ok(st == IC_EUNSUP && strstr(msg, "complete contact"), "the convergence study refuses complete contact: %s", msg);
    ic_scene_set(sc, "solver.n", "500");
    st = ic_solve(sc, &r);
    tap_ok(st == IC_EINVAL && strstr(ic_result_message(r), "384"), "solver.n = 500 refused: %s", ic_result_message(r));
    ic_result_free(r);
    ic_scene_set(sc, "solver.n", "40");
    st = ic_solve(sc, &r);
    tap_ok(st == IC_OK && test_get(r, "n") == 40, "solver.n = 40 solves at n = 40");
    ic_result_free(r);
    fclose(devnull);
    ic_scene_free(sc);
  }
  st = run(FLAT, (const char *[]){"punch.R", "0", "layer.t", "0", "layer.k", "1e15", NULL}, NULL, &r);
  tap_ok(st == IC_EINVAL && strstr(ic_result_message(r), "Winkler"), "Winkler refused: %s", ic_result_message(r));
  ic_result_free(r);
  st = run((const char *[]){"punch.profile", "flat", "punch.flat_halfwidth", "2e-4", "material.E", "210e9",
                            "material.nu", "0.3", "load.a0", "2e-4", "punch.R", "0", NULL},
           NULL, NULL, &r);
  tap_ok(st == IC_EINVAL && strstr(ic_result_message(r), "complete contact"), "load.a0 refused: %s",
         ic_result_message(r));
  ic_result_free(r);
  st = run(FLAT, (const char *[]){"punch.R", "1e-6", NULL}, NULL, &r);
  tap_ok(st == IC_EINVAL && strstr(ic_result_message(r), "punch.R = 0"), "R = 1e-6 refused, R = 0 suggested: %s",
         ic_result_message(r));
  ic_result_free(r);
  st = run((const char *[]){"punch.R", "0", "material.E", "210e9", "material.nu", "0.3", "load.P", "1e5", NULL}, NULL,
           NULL, &r);
  tap_ok(st == IC_EINVAL && strstr(ic_result_message(r), "> 0"), "a cylinder of R = 0 refused: %s",
         ic_result_message(r));
  ic_result_free(r);
  return tap_done();
}
