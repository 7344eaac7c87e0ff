/* tests/test_asymmetric.c — the asymmetric contact (src/problem/asymmetric.c): a tilted punch, or a
 * moment (load.M, load.eccentricity) with the tilt unknown.
 *
 *  - The layer's kernel is a convolution, so a tilted (or eccentrically loaded) cylinder on the
 *    micro-undulated boundary is the centred solution shifted by c = R tilt: both ends, the
 *    width, p_max and the pressure, for the two-parameter and the Winkler model, to the
 *    estimates (the centred solve by the symmetric schemes: an independent method).
 *  - Plane boundary: the tilted cylinder is Hertz shifted by R tilt, M = P c (closed form).
 *  - load.M and punch.tilt agree: the M of a tilted solve, given back, gives the same tilt,
 *    ends and pressure (a tilted flat punch with rounded corners on the layer: not a shift).
 *  - The tilted flat punch on the plane boundary against Muskhelishvili's formulas for
 *    incomplete contact on (A, B), evaluated by GSL quadrature: the two end conditions, the
 *    load and the pressure.  Likewise the tilted power punch x^4 (smooth, so to 1e-8): the
 *    plane-boundary cylinder's start is already its answer (no iterations), this one's is not.
 *  - The plane-boundary reference (the same solver with the layer off): Hertz shifted for the
 *    tilted, eccentric or moment-loaded cylinder; the plane solve's own values for a flat.
 *  - A punch table not symmetric about x = 0 (a tilted cylinder sampled) is the tilted
 *    cylinder; a contact beyond the table's range is refused.
 *  - The estimate is honest (not below the true error) on the ladder, and the observed order.
 *  - Refusals name their keys. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "impcontact.h"
#include "result/result.h" /* ic_asym_mapped_block */
#include "solve.h"
#include "tap.h"

static const double E = 210e9, NU = 0.3, R = 0.01;

/* max over s in (-1, 1) of |p*_a(s) - p*_b(s)| / max p*_b */
static double pressure_diff(const ic_result *a, const ic_result *b) {
  double worst = 0.0, pm = test_get(b, "pstar_max");
  for (double s = -0.995; s < 1.0; s += 0.01) {
    double pa, pb;
    ic_result_pressure(a, s, &pa);
    ic_result_pressure(b, s, &pb);
    worst = fmax(worst, fabs(pa - pb) / pm);
  }
  return worst;
}

/* The shift: a tilted (or eccentric) cylinder against the centred one. */
static void shift_case(const char *what, const char **base, const char *key, const char *value, double c_want,
                       const char *tol, double p_tol) {
  const char *sets[24];
  size_t k = 0;
  for (; base[k]; k++) sets[k] = base[k];
  sets[k] = NULL;
  ic_result *rc, *rt;
  int sc = test_solve_default(sets, &rc);
  sets[k] = key, sets[k + 1] = value, sets[k + 2] = "solver.tol", sets[k + 3] = tol, sets[k + 4] = NULL;
  int st = test_solve_default(sets, &rt);
  tap_ok(sc == IC_OK && st == IC_OK, "%s: centred and %s = %s solve (%s; %s)", what, key, value,
         ic_result_message(rc), ic_result_message(rt));
  if (sc || st) {
    ic_result_free(rc), ic_result_free(rt);
    return;
  }
  double a = test_get(rc, "a0"), at = test_get(rt, "a0"), ct = test_get(rt, "centre");
  double ea = test_get(rt, "error_estimate.a0") + test_get(rc, "error_estimate.a0");
  double ec = test_get(rt, "error_estimate.centre");
  double ep = test_get(rt, "error_estimate.p_max") + test_get(rc, "error_estimate.p_max");
  double da = fabs(at - a) / a, dc = fabs(ct - c_want) / a;
  double dl = fabs(test_get(rt, "contact_left") - (c_want - a)) / a, dr = fabs(test_get(rt, "contact_right") - (c_want + a)) / a;
  double dp = fabs(test_get(rt, "p_max") - test_get(rc, "p_max")) / test_get(rc, "p_max");
  double dP = fabs(test_get(rt, "M") - test_get(rt, "P") * c_want) / (test_get(rt, "P") * a);
  tap_ok(da <= ea && dl <= ea + ec && dr <= ea + ec, "%s: ends and width shifted by c: |da|/a = %.2g, left %.2g, right %.2g (estimate %.2g)", what,
         da, dl, dr, ea + ec);
  tap_ok(dc <= fmax(ec, 1e-14), "%s: centre = %.10g m against %.10g m: %.2g of a0 (estimate %.2g)", what, ct, c_want, dc, ec);
  tap_ok(dp <= ep, "%s: p_max the centred one's: %.2g (estimate %.2g)", what, dp, ep);
  tap_ok(dP <= 1e-12 + ea, "%s: M = P c: %.2g of P a0", what, dP);
  tap_ok(ic_result_warning_count(rt) == ic_result_warning_count(rc),
         "%s: the checks (tensile pressure, gap on both sides) find what they find centred: %zu warnings", what,
         ic_result_warning_count(rt));
  double pd = pressure_diff(rt, rc);
  tap_ok(pd <= p_tol, "%s: p*(s) the centred one's (same s): max %.2g of p*_max (n = %zu vs the centred %s)", what,
         pd, (size_t)test_get(rt, "n"), ic_result_method(rc));
  ic_result_free(rc), ic_result_free(rt);
}

/* Muskhelishvili, plane boundary, incomplete contact on (A, B) = (c - a, c + a): with
 * t = c + a cos(ph), x = c + a cos(th),
 *   int_0^pi (g'(t) - tilt) dph = 0,  P = (Es/2) int_0^pi t (g'(t) - tilt) dph,
 *   p(x) = (Es/(2 pi)) sin(th) PV int_0^pi g'(t)/(cos ph - cos th) dph. */
typedef struct {
  double b, Rc, c, a, tilt, th;
  int which;
  double kpow, Cpow; /* kpow > 0: the power punch g = Cpow |x|^kpow instead of the flat */
} mk_ctx;

static double flat_slope(double x, double b, double Rc) {
  return fabs(x) <= b ? 0.0 : (x > 0 ? x - b : x + b) / Rc;
}

static double mk_slope(const mk_ctx *m, double x) {
  if (m->kpow > 0) return m->kpow * m->Cpow * pow(fabs(x), m->kpow - 1) * (x < 0 ? -1.0 : 1.0);
  return flat_slope(x, m->b, m->Rc);
}

static double mk_f(double ph, void *data) {
  const mk_ctx *m = data;
  double t = m->c + m->a * cos(ph), g = mk_slope(m, t) - m->tilt;
  if (m->which == 0) return g;
  if (m->which == 1) return t * g;
  /* PV part: g'(t)/(cos ph - cos th) = f(ph)/(ph - th) with f smooth */
  double d = cos(ph) - cos(m->th);
  double q = fabs(ph - m->th) < 1e-7 ? -1.0 / sin(m->th) : (ph - m->th) / d;
  return (g + m->tilt) * q;
}

static double pressure_vs_mk(const ic_result *r, mk_ctx *m, gsl_integration_workspace *ws, double P) {
  double Es = E / (1 - NU * NU), worst = 0.0, pmax = test_get(r, "p_max");
  gsl_function F = {mk_f, m};
  m->which = 2;
  for (double s = -0.9; s <= 0.91; s += 0.1) {
    m->th = acos(s);
    double pv, err, ps;
    gsl_integration_qawc(&F, 0, M_PI, m->th, 1e-12, 1e-10, 1000, ws, &pv, &err);
    double p_mk = Es / (2 * M_PI) * sin(m->th) * pv;
    ic_result_pressure(r, s, &ps);
    worst = fmax(worst, fabs(ps * P / m->a - p_mk) / pmax);
  }
  return worst;
}

static void muskhelishvili_case(void) {
  double b = 2e-4, Rc = 0.01, tilt = 0.002, P = 1e5;
  const char *sets[] = {"surface.profile", "none", "punch.profile", "flat", "punch.flat_halfwidth", "2e-4",
                        "punch.R", "0.01", "punch.tilt", "0.002", "solver.n", "210", NULL};
  ic_result *r;
  int st = test_solve_default(sets, &r);
  tap_ok(st == IC_OK, "tilted flat punch, plane boundary: solves (%s)", ic_result_message(r));
  if (st) {
    ic_result_free(r);
    return;
  }
  double Es = E / (1 - NU * NU);
  mk_ctx m = {b, Rc, test_get(r, "centre"), test_get(r, "a0"), tilt, 0, 0, 0, 0};
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(1000);
  gsl_function F = {mk_f, &m};
  double v0, v1, err, scale;
  m.which = 0;
  gsl_integration_qag(&F, 0, M_PI, 1e-14, 1e-12, 1000, GSL_INTEG_GAUSS61, ws, &v0, &err);
  scale = m.a / Rc;
  m.which = 1;
  gsl_integration_qag(&F, 0, M_PI, 1e-14, 1e-12, 1000, GSL_INTEG_GAUSS61, ws, &v1, &err);
  double Pm = 0.5 * Es * v1;
  double ea = test_get(r, "error_estimate.a0"), ec = test_get(r, "error_estimate.centre");
  tap_ok(fabs(v0) / scale <= ea + ec, "tilted flat: Muskhelishvili's end condition int (g' - tilt) = 0: %.2g of a0/R (estimate %.2g)",
         fabs(v0) / scale, ea + ec);
  tap_ok(fabs(Pm - P) / P <= 2 * (ea + ec), "tilted flat: load from Muskhelishvili's condition %.10g N/m against P: %.2g (estimate %.2g)",
         Pm, fabs(Pm - P) / P, 2 * (ea + ec));
  /* the pressure at interior points, at n = 62 and the solve's n = 210: it converges to
   * Muskhelishvili's (algebraically: the curvature jumps at x = +-b, log terms) */
  double worst = pressure_vs_mk(r, &m, ws, P);
  ic_result *r62;
  const char *s62[] = {"surface.profile", "none", "punch.profile", "flat", "punch.flat_halfwidth", "2e-4",
                       "punch.R", "0.01", "punch.tilt", "0.002", "solver.n", "62", NULL};
  double w62 = INFINITY;
  if (test_solve_default(s62, &r62) == IC_OK) {
    mk_ctx m62 = {b, Rc, test_get(r62, "centre"), test_get(r62, "a0"), tilt, 0, 2, 0, 0};
    w62 = pressure_vs_mk(r62, &m62, ws, P);
  }
  ic_result_free(r62);
  tap_ok(worst <= 1e-3 && worst * pow(210.0 / 62.0, 1.5) <= w62,
         "tilted flat: pressure against Muskhelishvili's at s = -0.9..0.9: max %.2g of p_max at n = 62, %.2g at "
         "n = 210 (order %.2f)",
         w62, worst, log(w62 / worst) / log(210.0 / 62.0));
  /* asymmetric indeed: the contact leans to the side of the tilt */
  tap_ok(test_get(r, "centre") > 0 && test_get(r, "contact_right") > b && test_get(r, "contact_left") > -b,
         "tilted flat: contact %.4g .. %.4g m leans towards +x (flat |x| <= %g)", test_get(r, "contact_left"),
         test_get(r, "contact_right"), b);
  gsl_integration_workspace_free(ws);
  ic_result_free(r);
}

/* A tilted power punch g = C x^4 on the plane boundary (smooth: the Chebyshev solution is
 * exact in a few modes) against Muskhelishvili's formulas to 1e-8: the contact is not a shift
 * of the centred one, and the start (centred on the lowest point, the centred width) is not the
 * answer, so KINSOL iterates. */
static void power_case(void) {
  double C = 2.5e9, tilt = 0.002, P = 1e5, Es = E / (1 - NU * NU);
  const char *sets[] = {"surface.profile", "none", "punch.profile", "power", "punch.exponent", "4",
                        "punch.coefficient", "2.5e9", "punch.tilt", "0.002", "solver.tol", "1e-10", NULL};
  ic_result *r;
  int st = test_solve_default(sets, &r);
  tap_ok(st == IC_OK, "tilted power punch x^4, plane boundary: solves (%s)", ic_result_message(r));
  if (st) {
    ic_result_free(r);
    return;
  }
  double c = test_get(r, "centre"), a = test_get(r, "a0"), nni = test_get(r, "kinsol.nonlinear_iterations");
  mk_ctx m = {0, 0, c, a, tilt, 0, 0, 4, C};
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(1000);
  gsl_function F = {mk_f, &m};
  double v0, v1, err;
  m.which = 0;
  gsl_integration_qag(&F, 0, M_PI, 1e-16, 1e-13, 1000, GSL_INTEG_GAUSS61, ws, &v0, &err);
  m.which = 1;
  gsl_integration_qag(&F, 0, M_PI, 1e-20, 1e-13, 1000, GSL_INTEG_GAUSS61, ws, &v1, &err);
  double scale = 4 * C * a * a * a, Pm = 0.5 * Es * v1;
  tap_ok(nni >= 2, "tilted power x^4: KINSOL iterates from its start (%.0f Newton iterations)", nni);
  tap_ok(fabs(v0) / scale < 1e-8, "tilted power x^4: end condition int (g' - tilt) = 0: %.2g of g'(a)", fabs(v0) / scale);
  tap_ok(fabs(Pm - P) / P < 1e-8, "tilted power x^4: load from Muskhelishvili's condition %.12g N/m against P: %.2g", Pm,
         fabs(Pm - P) / P);
  double worst = pressure_vs_mk(r, &m, ws, P);
  tap_ok(worst < 1e-8, "tilted power x^4: pressure against Muskhelishvili's at s = -0.9..0.9: max %.2g of p_max", worst);
  /* not a shift: the centre is not the lowest point (tilt/(4C))^(1/3) */
  double low = cbrt(tilt / (4 * C));
  tap_ok(c > 0 && fabs(c - low) > 1e-3 * a, "tilted power x^4: centre %.6g m, off the lowest point %.6g m, a0 %.6g m", c,
         low, a);
  gsl_integration_workspace_free(ws);
  ic_result_free(r);
}

/* The tilted power punch x^4 on the layer (smooth: the mapped angle; not a shift of a
 * symmetric contact, so the odd modes carry the asymmetry): mirrored by the tilt's sign
 * (the same a0 and p_max, the centre and the pressure mirrored: the odd modes' images and
 * kernel columns change sign with s, the even ones do not), met to tol 1e-10. */
static void power_layer_case(void) {
  const char *sp[] = {"punch.profile", "power", "punch.exponent", "4", "punch.coefficient", "2.5e9",
                      "punch.tilt", "0.002", "solver.tol", "1e-10", NULL};
  const char *sm[] = {"punch.profile", "power", "punch.exponent", "4", "punch.coefficient", "2.5e9",
                      "punch.tilt", "-0.002", "solver.tol", "1e-10", NULL};
  ic_result *rp, *rm;
  int a = test_solve_default(sp, &rp), b = test_solve_default(sm, &rm);
  tap_ok(a == IC_OK && b == IC_OK && !strcmp(ic_result_method(rp), "asymmetric"),
         "tilted power x^4 on the layer, tilt +-0.002: solves to tol 1e-10 (%s; %s)", ic_result_message(rp),
         ic_result_message(rm));
  if (!a && !b) {
    double a0 = test_get(rp, "a0"), e = test_get(rp, "error_estimate.a0") + test_get(rm, "error_estimate.a0");
    double ec = test_get(rp, "error_estimate.centre") + test_get(rm, "error_estimate.centre");
    double da = fabs(test_get(rm, "a0") - a0) / a0, dc = fabs(test_get(rm, "centre") + test_get(rp, "centre")) / a0;
    double dp = fabs(test_get(rm, "p_max") - test_get(rp, "p_max")) / test_get(rp, "p_max");
    double worst = 0.0;
    for (double s = -0.995; s < 1.0; s += 0.01) {
      double p1, p2;
      ic_result_pressure(rp, s, &p1);
      ic_result_pressure(rm, -s, &p2);
      worst = fmax(worst, fabs(p1 - p2) / test_get(rp, "pstar_max"));
    }
    tap_ok(da <= e && dc <= e + ec && dp <= test_get(rp, "error_estimate.p_max") + test_get(rm, "error_estimate.p_max") &&
               worst < 1e-9 && test_get(rp, "centre") > 0.1 * a0,
           "tilted power x^4 on the layer: mirrored by the tilt's sign: a0 %.2g, centre %.2g of a0 (centre %.4g m), "
           "p_max %.2g, p*(s) against p*(-s) %.2g",
           da, dc, test_get(rp, "centre"), dp, worst);
  }
  ic_result_free(rp), ic_result_free(rm);
}

/* The plane-boundary reference of an asymmetric solve on the layer (contact_left_plane,
 * contact_right_plane, a_plane, p_plane_max: the same solver with the layer off): for the
 * tilted or eccentric cylinder Hertz shifted (closed form); for the moment-loaded flat punch the
 * scene solved on the plane boundary itself. */
static void plane_reference_case(void) {
  double P = 1e5, Es = E / (1 - NU * NU), aH = sqrt(4 * P * R / (M_PI * Es));
  struct {
    const char *key, *value;
    double c;
  } cyl[] = {{"punch.tilt", "0.002", R * 0.002}, {"load.eccentricity", "-3e-5", -3e-5}, {"load.M", "2", 2.0 / P}};
  for (size_t i = 0; i < 3; i++) {
    const char *sets[] = {cyl[i].key, cyl[i].value, "solver.tol", "1e-6", NULL};
    ic_result *r;
    int st = test_solve_default(sets, &r);
    double dl = fabs(test_get(r, "contact_left_plane") - (cyl[i].c - aH)) / aH;
    double dr = fabs(test_get(r, "contact_right_plane") - (cyl[i].c + aH)) / aH;
    tap_ok(st == IC_OK && dl < 1e-12 && dr < 1e-12,
           "plane reference, cylinder with %s = %s on the layer: ends c -+ a_H (Hertz shifted): %.2g, %.2g of a_H", cyl[i].key,
           cyl[i].value, dl, dr);
    ic_result_free(r);
  }
  const char *lay[] = {"punch.profile", "flat", "punch.flat_halfwidth", "5e-5", "load.M", "5", "solver.tol", "1e-4", NULL};
  const char *pl[] = {"punch.profile", "flat", "punch.flat_halfwidth", "5e-5", "load.M", "5", "solver.tol", "1e-4",
                      "surface.profile", "none", NULL};
  ic_result *rl, *rp;
  int a = test_solve_default(lay, &rl), b = test_solve_default(pl, &rp);
  tap_ok(a == IC_OK && b == IC_OK, "plane reference, moment-loaded flat: solves on the layer and on the plane (%s; %s)",
         ic_result_message(rl), ic_result_message(rp));
  if (!a && !b) {
    double a0 = test_get(rp, "a0");
    double dl = fabs(test_get(rl, "contact_left_plane") - test_get(rp, "contact_left")) / a0;
    double dr = fabs(test_get(rl, "contact_right_plane") - test_get(rp, "contact_right")) / a0;
    double da = fabs(test_get(rl, "a_plane") - a0) / a0, dp = fabs(test_get(rl, "p_plane_max") - test_get(rp, "p_max")) / test_get(rp, "p_max");
    tap_ok(dl < 1e-14 && dr < 1e-14 && da < 1e-14 && dp < 1e-14,
           "plane reference, moment-loaded flat: ends, a_plane and p_plane_max the plane solve's (%.2g %.2g %.2g %.2g)", dl, dr,
           da, dp);
    tap_ok(fabs(test_get(rp, "contact_left_plane") - test_get(rp, "contact_left")) < 1e-20 && test_get(rp, "a_plane") == a0,
           "plane reference on the plane boundary: the solve itself");
    tap_ok(fabs(test_get(rl, "a_plane") - test_get(rl, "a_H")) > 1e-3 * a0,
           "plane reference, moment-loaded flat: a_plane %.6g m is the tilted contact's, not the centred a_H %.6g m",
           test_get(rl, "a_plane"), test_get(rl, "a_H"));
  }
  ic_result_free(rl), ic_result_free(rp);
}

/* A punch table not symmetric about x = 0 (sampled from the cylinder tilted by 0.004:
 * g = x^2/(2R) - 0.004 x, x in [x0, x1]) goes to the asymmetric contact and equals the
 * analytic tilted cylinder (the Catmull-Rom slopes of a quadratic on a uniform grid are exact,
 * so to the estimates); a contact leaving the table's range is refused naming punch.table. */
static int write_table(char *path, double x0, double x1, double h, double tilt) {
  int fd = mkstemp(path);
  if (fd < 0) return 0;
  FILE *f = fdopen(fd, "w");
  if (!f) return 0;
  fprintf(f, "# a cylinder R = %g m tilted by %g rad\n", R, tilt);
  size_t n = (size_t)llround((x1 - x0) / h);
  for (size_t i = 0; i <= n; i++) {
    double x = x0 + (x1 - x0) * (double)i / (double)n;
    fprintf(f, "%.17g %.17g\n", x, x * x / (2 * R) - tilt * x);
  }
  return fclose(f) == 0;
}

static void table_case(void) {
  char path[] = "/tmp/test_asymmetric_tableXXXXXX", narrow[] = "/tmp/test_asymmetric_tableXXXXXX";
  int ok = write_table(path, -4e-4, 4.4e-4, 2e-6, 0.004) && write_table(narrow, -3e-4, 1.1e-4, 2e-6, 0.004);
  tap_ok(ok, "asymmetric punch tables written (%s, %s)", path, narrow);
  if (!ok) return;
  const char *st_[] = {"punch.profile", "table", "punch.table", path, "solver.tol", "1e-8", NULL};
  const char *sc_[] = {"punch.tilt", "0.004", "solver.tol", "1e-8", NULL};
  ic_result *rt, *rc;
  int a = test_solve_default(st_, &rt), b = test_solve_default(sc_, &rc);
  tap_ok(a == IC_OK && b == IC_OK, "asymmetric table and the tilted cylinder: solve (%s; %s)", ic_result_message(rt),
         ic_result_message(rc));
  if (!a && !b) {
    double a0 = test_get(rc, "a0");
    double e = test_get(rt, "error_estimate.a0") + test_get(rc, "error_estimate.a0") + test_get(rt, "error_estimate.centre") +
               test_get(rc, "error_estimate.centre");
    double dl = fabs(test_get(rt, "contact_left") - test_get(rc, "contact_left")) / a0;
    double dr = fabs(test_get(rt, "contact_right") - test_get(rc, "contact_right")) / a0;
    double dp = fabs(test_get(rt, "p_max") - test_get(rc, "p_max")) / test_get(rc, "p_max");
    tap_ok(!strcmp(ic_result_method(rt), "asymmetric") && test_get(rt, "tilt") == 0,
           "asymmetric table: solved by the %s contact, untilted (tilt %g)", ic_result_method(rt), test_get(rt, "tilt"));
    tap_ok(dl <= e && dr <= e && e < 1e-7, "asymmetric table: ends the tilted cylinder's: %.2g, %.2g of a0 (estimate %.2g)",
           dl, dr, e);
    tap_ok(dp <= test_get(rt, "error_estimate.p_max") + test_get(rc, "error_estimate.p_max"),
           "asymmetric table: p_max the tilted cylinder's: %.2g", dp);
    double pd = pressure_diff(rt, rc);
    tap_ok(pd <= 1e-6, "asymmetric table: p*(s) the tilted cylinder's: %.2g of p*_max", pd);
    double Pp = 1e5, Es = E / (1 - NU * NU), aH = sqrt(4 * Pp * R / (M_PI * Es)), c = R * 0.004;
    double el = fabs(test_get(rt, "contact_left_plane") - (c - aH)) / aH, er = fabs(test_get(rt, "contact_right_plane") - (c + aH)) / aH;
    double ea = fabs(test_get(rt, "a_plane") - aH) / aH, ep = fabs(test_get(rt, "p_plane_max") - 2 * Pp / (M_PI * aH)) / (2 * Pp / (M_PI * aH));
    tap_ok(el < 1e-10 && er < 1e-10 && ea < 1e-10 && ep < 1e-10,
           "asymmetric table: its plane reference is Hertz shifted by R tilt (%.2g %.2g %.2g %.2g)", el, er, ea, ep);
  }
  ic_result_free(rt), ic_result_free(rc);
  const char *sn[] = {"punch.profile", "table", "punch.table", narrow, NULL};
  int st = test_solve_default(sn, &rt);
  const char *m = ic_result_message(rt);
  tap_ok(st == IC_EINVAL && strstr(m, "punch.table") && strstr(m, "range"),
         "asymmetric table: a contact leaving the table's range is refused: %s", m);
  ic_result_free(rt);
  remove(path), remove(narrow);
}

/* load.M given back from a tilted solve. */
static void moment_tilt_case(const char *what, const char *k1, const char *v1, const char *k2, const char *v2) {
  const char *sets[] = {"punch.profile", "flat", "punch.flat_halfwidth", "5e-5", "punch.R", "0.01",
                        "punch.tilt", "0.003", "solver.tol", "1e-4", k1, v1, k2, v2, NULL};
  ic_result *rt, *rm;
  int st = test_solve_default(sets, &rt);
  tap_ok(st == IC_OK, "%s: tilted flat punch solves (%s)", what, ic_result_message(rt));
  if (st) {
    ic_result_free(rt);
    return;
  }
  char Mtext[64];
  snprintf(Mtext, sizeof Mtext, "%.17g", test_get(rt, "M"));
  const char *sets2[] = {"punch.profile", "flat", "punch.flat_halfwidth", "5e-5", "punch.R", "0.01",
                         "load.M", Mtext, "solver.tol", "1e-4", k1, v1, k2, v2, NULL};
  st = test_solve_default(sets2, &rm);
  tap_ok(st == IC_OK, "%s: the same flat punch with load.M = %s: solves (%s)", what, Mtext, ic_result_message(rm));
  if (!st) {
    double e = test_get(rt, "error_estimate.a0") + test_get(rm, "error_estimate.a0") + test_get(rt, "error_estimate.centre") +
               test_get(rm, "error_estimate.centre");
    double dtilt = fabs(test_get(rm, "tilt") - 0.003) / 0.003;
    double et = test_get(rm, "error_estimate.tilt");
    double a = test_get(rt, "a0");
    double dl = fabs(test_get(rm, "contact_left") - test_get(rt, "contact_left")) / a;
    double dr = fabs(test_get(rm, "contact_right") - test_get(rt, "contact_right")) / a;
    tap_ok(dtilt <= fmax(et, 1e-12) + e, "%s: load.M gives the tilt back: %.12g rad, %.2g relative (estimate %.2g)", what, test_get(rm, "tilt"), dtilt,
           et + e);
    tap_ok(dl <= e && dr <= e, "%s: load.M gives the ends back: %.2g, %.2g of a0 (estimate %.2g)", what, dl, dr, e);
    double pd = pressure_diff(rm, rt);
    tap_ok(pd <= 1e-6, "%s: load.M gives the pressure back: %.2g of p*_max", what, pd);
    tap_ok(fabs(test_get(rt, "centre")) > 1e-2 * a, "%s: not a shift of the centred flat: centre %.4g m, a0 %.4g m", what, test_get(rt, "centre"), a);
  }
  ic_result_free(rt), ic_result_free(rm);
}

/* The mapped angle's Cauchy image (src/problem/asymmetric.c: cos((j+1) t) + the correction C_j by the
 * trapezoidal rule) against a brute-force principal value: with e = cos g(tau), g(tau) = tau -
 * (a/2) sin 2tau, s_i = cos g(t_i),
 *   (1/pi) PV int_{-1}^{1} p_j(e)/(s_i - e) de = (1/pi) PV int_0^pi h(tau)/(tau - t_i) dtau,
 *   h(tau) = sin((j+1) tau) sin g(tau) g'(tau) (tau - t_i)/(s_i - cos g(tau)),
 * by GSL's adaptive Cauchy-weighted rule (QAWC); and int p_j de, int e p_j de by QAG.  Every
 * mode (even and odd: the contact is not symmetric) at every collocation point
 * (ic_asym_mapped_block, result.h). */

typedef struct {
  double a, ti, hi; /* hi: h(t_i) */
  size_t j;
  int which; /* 0: the PV integrand h, 1: p_j de, 2: e p_j de */
} cb_ctx;

static double map_g(double a, double t) { return t - 0.5 * a * sin(2 * t); }

static double cb_f(double tau, void *data) {
  const cb_ctx *c = data;
  double g = map_g(c->a, tau), dg = 1 - c->a * cos(2 * tau);
  if (c->which == 1) return sin((double)(c->j + 1) * tau) * sin(g) * dg;
  if (c->which == 2) return sin((double)(c->j + 1) * tau) * sin(g) * dg * cos(g);
  /* (tau - t_i)/(s_i - cos g(tau)) without cancellation: s_i - cos g = 2 sin((g + g_i)/2)
   * sin((g - g_i)/2), g - g_i = (tau - t_i) r, r = 1 - a cos(tau + t_i) sin(tau - t_i)/(tau - t_i);
   * the half-sum near pi from the angles to pi (g(pi - x) = pi - g(x)) */
  double x = tau - c->ti, sx = fabs(x) < 1e-300 ? 1.0 : sin(x) / x;
  double r = 1 - c->a * cos(tau + c->ti) * sx, y = 0.5 * x * r, sy = fabs(y) < 1e-300 ? 1.0 : sin(y) / y;
  double half = tau > 0.5 * M_PI && c->ti > 0.5 * M_PI
                    ? sin(0.5 * (map_g(c->a, M_PI - tau) + map_g(c->a, M_PI - c->ti)))
                    : sin(0.5 * (g + map_g(c->a, c->ti)));
  double sg = tau > 0.5 * M_PI ? sin(map_g(c->a, M_PI - tau)) : sin(g);
  return sin((double)(c->j + 1) * tau) * sg * dg / (half * r * sy);
}

static double cb_regular(double tau, void *data) {
  const cb_ctx *c = data;
  return (cb_f(tau, data) - c->hi) / (tau - c->ti);
}

/* GSL's answer is usable: converged, or stopped by rounding with an error estimate below the
 * check's tolerance */
static int quad_ok(int status, double err) { return status == 0 || (status == GSL_EROUND && err < 1e-11); }

static void mapped_block_case(void) {
  const double a = 0.995;
  size_t Ns[] = {8, 27, 41};
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(2000);
  for (size_t k = 0; k < 3; k++) {
    size_t N = Ns[k], Rr = N + 1;
    double *T = malloc(Rr * N * sizeof(double)), *m0 = malloc(N * sizeof(double)), *m1 = malloc(N * sizeof(double));
    double *s = malloc(Rr * sizeof(double));
    int st = ic_asym_mapped_block(N, T, m0, m1, s);
    double worst = 0.0, wm = 0.0;
    int ok = st == 0;
    for (size_t j = 0; j < N; j++) {
      cb_ctx c = {a, 0, 0, j, 1};
      gsl_function F = {cb_f, &c};
      double v, err;
      ok &= quad_ok(gsl_integration_qag(&F, 0, M_PI, 1e-14, 1e-12, 2000, GSL_INTEG_GAUSS61, ws, &v, &err), err);
      wm = fmax(wm, fabs(v - m0[j]));
      c.which = 2;
      ok &= quad_ok(gsl_integration_qag(&F, 0, M_PI, 1e-14, 1e-12, 2000, GSL_INTEG_GAUSS61, ws, &v, &err), err);
      wm = fmax(wm, fabs(v - m1[j]));
      for (size_t i = 0; i < Rr; i++) {
        c.which = 0, c.ti = M_PI * (2.0 * (double)i + 1.0) / (2.0 * (double)Rr);
        /* the singularity subtracted: PV int h/(tau - t_i) = int (h - h(t_i))/(tau - t_i) +
         * h(t_i) log((pi - t_i)/t_i), the smooth integral by QAG on either side of t_i */
        double v1, v2, e1, e2;
        c.hi = cb_f(c.ti, &c);
        gsl_function Fr = {cb_regular, &c};
        ok &= quad_ok(gsl_integration_qag(&Fr, 0, c.ti, 1e-14, 1e-12, 2000, GSL_INTEG_GAUSS61, ws, &v1, &e1), e1);
        ok &= quad_ok(gsl_integration_qag(&Fr, c.ti, M_PI, 1e-14, 1e-12, 2000, GSL_INTEG_GAUSS61, ws, &v2, &e2), e2);
        v = c.hi * log((M_PI - c.ti) / c.ti), err = 0;
        worst = fmax(worst, fabs((v + v1 + v2) / M_PI - T[i + j * Rr]));
      }
    }
    tap_ok(ok && worst < 1e-11 && wm < 1e-13,
           "mapped angle, N = %zu: the Cauchy image of every mode at every collocation point against a brute-force "
           "principal value: max %.2g; int p_j de, int e p_j de: max %.2g",
           N, worst, wm);
    free(T), free(m0), free(m1), free(s);
  }
  gsl_integration_workspace_free(ws);
}

/* The ladder's estimate against the true error (reference: the centred solution, shifted). */
static void honesty_case(void) {
  ic_result *rc;
  const char *ref[] = {"solver.tol", "1e-11", NULL};
  int st = test_solve_default(ref, &rc);
  tap_ok(st == IC_OK, "reference: the centred cylinder at tol 1e-11 (%s)", ic_result_message(rc));
  if (st) {
    ic_result_free(rc);
    return;
  }
  /* from n = 8, where the mapped angle's levels are far from rounding, to 140, where they are
   * at it (the estimate's floor) */
  size_t ns[] = {8, 12, 18, 27, 41, 62, 93, 140};
  enum { NS = sizeof ns / sizeof *ns };
  double err[NS], a = test_get(rc, "a0");
  int honest = 1;
  char line[768] = "";
  for (size_t i = 0; i < NS; i++) {
    char n[16];
    snprintf(n, sizeof n, "%zu", ns[i]);
    const char *sets[] = {"punch.tilt", "0.001", "solver.n", n, NULL};
    ic_result *r;
    err[i] = NAN;
    if (test_solve_default(sets, &r) == IC_OK) {
      err[i] = fabs(test_get(r, "a0") - a) / a;
      double est = test_get(r, "error_estimate.a0");
      if (!(est >= err[i])) honest = 0;
      size_t l = strlen(line);
      snprintf(line + l, sizeof line - l, " n=%zu err %.2g est %.2g;", ns[i], err[i], est);
    } else
      honest = 0;
    ic_result_free(r);
  }
  tap_ok(honest, "tilted cylinder on the layer: estimate >= true error of a0 at every n:%s", line);
  /* the plain angle converged like n^-4 here (the (1-s) log(1-s) edge terms: n = 41..140); in
   * the mapped angle, whose nodes crowd the edges, the error falls faster than any power
   * until rounding: over n = 8..18 (a0's error 5e-5 .. 2e-11) at least order 12 */
  double order = log(err[0] / err[2]) / log(18.0 / 8.0);
  tap_ok(order > 12.0, "observed order of a0 over n = 8..18: %.2f (the mapped angle: faster than any power; the plain one's was 4)",
         order);
  ic_result_free(rc);
}

int main(void) {
  gsl_set_error_handler_off();
  mapped_block_case();
  /* the shift, two-parameter model (the default scene: steel on sine undulations) */
  {
    const char *base[] = {"solver.tol", "1e-11", NULL};
    shift_case("two-parameter, tilt 0.002", base, "punch.tilt", "0.002", R * 0.002, "1e-7", 1e-6);
    shift_case("two-parameter, tilt -0.004", base, "punch.tilt", "-0.004", R * -0.004, "1e-7", 1e-6);
    shift_case("two-parameter, eccentricity 2e-5 m", base, "load.eccentricity", "2e-5", 2e-5, "1e-7", 1e-6);
  }
  /* Winkler (t = 0, k given) */
  {
    const char *base[] = {"layer.t", "0", "layer.k", "1e15", "solver.tol", "1e-10", NULL};
    shift_case("Winkler, tilt 0.002", base, "punch.tilt", "0.002", R * 0.002, "1e-7", 1e-6);
    shift_case("Winkler, eccentricity -3e-5 m", base, "load.eccentricity", "-3e-5", -3e-5, "1e-7", 1e-6);
  }
  /* plane boundary: Hertz shifted, closed form */
  {
    const char *sets[] = {"surface.profile", "none", "punch.tilt", "0.003", NULL};
    ic_result *r;
    int st = test_solve_default(sets, &r);
    double P = 1e5, Es = E / (1 - NU * NU), aH = sqrt(4 * P * R / (M_PI * Es)), c = R * 0.003;
    tap_ok(st == IC_OK, "plane boundary, tilt 0.003: solves (%s)", ic_result_message(r));
    tap_ok(fabs(test_get(r, "a0") - aH) / aH < 1e-8 && fabs(test_get(r, "centre") - c) / aH < 1e-8 &&
               fabs(test_get(r, "M") - P * c) / (P * aH) < 1e-8,
           "plane boundary: a0 = a_H (%.2g), centre = R tilt (%.2g), M = P c (%.2g)", fabs(test_get(r, "a0") - aH) / aH,
           fabs(test_get(r, "centre") - c) / aH, fabs(test_get(r, "M") - P * c) / (P * aH));
    double worst = 0;
    for (double s = -0.99; s < 1; s += 0.03) {
      double ps;
      ic_result_pressure(r, s, &ps);
      worst = fmax(worst, fabs(ps - 2 / M_PI * sqrt(1 - s * s)) / (2 / M_PI));
    }
    tap_ok(worst < 1e-8, "plane boundary: p* is Hertz's (2/pi) sqrt(1-s^2) about the centre: %.2g", worst);
    ic_result_free(r);
    const char *sets2[] = {"surface.profile", "none", "load.M", "3", NULL};
    st = test_solve_default(sets2, &r);
    tap_ok(st == IC_OK && fabs(test_get(r, "tilt") - 3.0 / (P * R)) < 1e-10 && fabs(test_get(r, "centre") - 3.0 / P) < 1e-8 * aH,
           "plane boundary, load.M = 3 N: tilt = M/(P R) = %.12g rad, centre M/P", test_get(r, "tilt"));
    ic_result_free(r);
  }
  /* the simplified problem (load.a0): the tilted cylinder's load and pressure are the centred
   * one's, its contact shifted by R tilt */
  {
    const char *sc_[] = {"load.a0", "9e-5", "solver.tol", "1e-11", NULL};
    const char *st_[] = {"load.a0", "9e-5", "punch.tilt", "0.002", "solver.tol", "1e-8", NULL};
    ic_result *rc, *rt;
    int a = test_solve_default(sc_, &rc), b = test_solve_default(st_, &rt);
    tap_ok(a == IC_OK && b == IC_OK, "simplified problem, tilt 0.002: solves (%s; %s)", ic_result_message(rc),
           ic_result_message(rt));
    if (!a && !b) {
      double dP = fabs(test_get(rt, "P") - test_get(rc, "P")) / test_get(rc, "P");
      double e = test_get(rt, "error_estimate.lam") + test_get(rc, "error_estimate.lam");
      tap_ok(dP <= e, "simplified: P the centred one's: %.2g (estimate %.2g)", dP, e);
      tap_ok(fabs(test_get(rt, "centre") - R * 0.002) <= 1e-12 * 9e-5 && fabs(test_get(rt, "contact_left") - (R * 0.002 - 9e-5)) < 1e-18,
             "simplified: centre %.12g m = R tilt, ends c -+ a0", test_get(rt, "centre"));
      double pd = pressure_diff(rt, rc);
      tap_ok(pd <= 1e-6, "simplified: p*(s) the centred one's: %.2g of p*_max", pd);
    }
    ic_result_free(rc), ic_result_free(rt);
  }
  muskhelishvili_case();
  power_case();
  power_layer_case();
  plane_reference_case();
  table_case();
  moment_tilt_case("two-parameter", NULL, NULL, NULL, NULL);
  moment_tilt_case("Winkler", "layer.t", "0", "layer.k", "1e15");
  honesty_case();
  /* refusals, naming the keys */
  {
    struct {
      const char *k1, *v1, *k2, *v2, *w1, *w2;
      int status;
    } bad[] = {
        {"load.M", "1", "load.eccentricity", "1e-5", "load.M", "load.eccentricity", IC_EINVAL},
        {"load.M", "1", "punch.tilt", "0.001", "load.M", "punch.tilt", IC_EINVAL},
        {"load.eccentricity", "1e-5", "punch.tilt", "0", "load.eccentricity", "punch.tilt", IC_EINVAL},
        {"load.M", "1", "load.a0", "1e-4", "load.M", "load.P", IC_EINVAL},
        {"punch.tilt", "0.001", "solver.nonlinear", "bracket", "solver.nonlinear", "kinsol", IC_EINVAL},
        {"punch.tilt", "0.001", "layer.t", "1e-2", "n_max", "beta0", IC_ETOL},
    };
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
      const char *sets[] = {bad[i].k1, bad[i].v1, bad[i].k2, bad[i].v2, !strcmp(bad[i].k2, "layer.t") ? "layer.k" : NULL, "1e15", NULL};
      ic_result *r;
      int st = test_solve_default(sets, &r);
      const char *m = r ? ic_result_message(r) : "";
      tap_ok(st == bad[i].status && strstr(m, bad[i].w1) && strstr(m, bad[i].w2), "refused (%s, %s), naming %s and %s: %s",
             bad[i].k1, bad[i].k2, bad[i].w1, bad[i].w2, m);
      ic_result_free(r);
    }
  }
  return tap_done();
}
