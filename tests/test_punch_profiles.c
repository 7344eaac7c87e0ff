/* tests/test_punch_profiles.c — the general symmetric punches (src/punch/punch.c; MATH §7): power
 * law (wedge), flat with rounded corners.  Their tables are consistent (lam f is the shape's
 * right-hand side, derivatives, antiderivatives, the plane law and its pressure); physical
 * scenes on a plane boundary reproduce the closed forms through the discretisation (to 1e-8
 * where the scheme converges fast enough, else to an honest estimate); the power law of
 * exponent 2 and a table of the cylinder are the cylinder on the micro-undulated boundary;
 * P -> a0 -> P round trips; what is not supported is refused, naming the key. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "impcontact.h"
#include "punch/punch.h"
#include "solve.h"
#include "tap.h"

static const double MU = 210e9 / 2.6, NU = 0.3; /* E = 210 GPa */

/* lam(rho) f(s; rho) against (mu a/((1-nu) P)) g'(a s), a = rho a_ref, and the derivatives. */
static void table_checks(const char *what, ic_punch pu, double P) {
  double aref = ic_punch_width_from_load(&pu, MU, NU, P);
  ic_punch_set_reference(&pu, aref);
  double worst = 0.0, worst_d = 0.0, worst_F = 0.0, worst_dl = 0.0, h = 1e-6;
  for (double rho = 0.8; rho <= 1.61; rho += 0.2) {
    ic_punch at = ic_punch_at(&pu, rho), dr = ic_punch_at_drho(&pu, rho);
    ic_punch up = ic_punch_at(&pu, rho + h), dn = ic_punch_at(&pu, rho - h);
    double fdl = (ic_punch_lam(&pu, rho + h) - ic_punch_lam(&pu, rho - h)) / (2 * h);
    worst_dl = fmax(worst_dl, fabs(fdl - ic_punch_dlam(&pu, rho)) / ic_punch_dlam(&pu, rho));
    for (double s = -1.9375; s <= 2.0; s += 0.125) {
      double a = rho * aref, want = MU * a / ((1.0 - NU) * P) * ic_punch_slope(&pu, a * s);
      double got = ic_punch_lam(&pu, rho) * ic_punch_rhs(&at, s);
      worst = fmax(worst, fabs(got - want) / fmax(fabs(want), 1e-3));
      double fd = (ic_punch_rhs(&up, s) - ic_punch_rhs(&dn, s)) / (2 * h);
      worst_d = fmax(worst_d, fabs(fd - ic_punch_rhs(&dr, s)));
      double Fd = (ic_punch_rhs_primitive(&up, s) - ic_punch_rhs_primitive(&dn, s)) / (2 * h);
      worst_d = fmax(worst_d, fabs(Fd - ic_punch_rhs_primitive(&dr, s)));
      double Fs = (ic_punch_rhs_primitive(&at, s + h) - ic_punch_rhs_primitive(&at, s - h)) / (2 * h);
      worst_F = fmax(worst_F, fabs(Fs - ic_punch_rhs(&at, s)));
    }
  }
  tap_ok(worst < 1e-13, "%s: lam(rho) f(s; rho) is the shape's right-hand side (rel err %.1e)", what, worst);
  tap_ok(worst_dl < 1e-7, "%s: dlam/drho (rel diff %.1e)", what, worst_dl);
  tap_ok(worst_d < 1e-6, "%s: df/drho and dF/drho (max diff %.1e)", what, worst_d);
  tap_ok(worst_F < 1e-6, "%s: F is an antiderivative of f (max diff %.1e)", what, worst_F);
  tap_rel(ic_punch_lam(&pu, 1.0), 1.0, 1e-15, "lam(1) = 1");
  tap_rel(ic_punch_load_from_width(&pu, MU, NU, aref), P, 1e-13, "load_from_width inverts width_from_load");
  /* int p* ds = 1 and the plane pressure is the right one: midpoint rule in the angle */
  enum { NQ = 2000 };
  double integral = 0.0;
  for (int i = 0; i < NQ; i++) {
    double th = M_PI * (i + 0.5) / NQ;
    integral += ic_punch_plane_pstar(&pu, cos(th)) * sin(th) * M_PI / NQ;
  }
  /* the wedge's log singularity at s = 0 costs the midpoint rule digits */
  tap_rel(integral, 1.0, ic_punch_smooth(&pu) ? 1e-6 : ic_punch_pressure_bounded(&pu) ? 1e-5 : 1e-3,
          "the plane pressure p* integrates to 1");
}

/* A physical scene on a plane boundary, full problem: a0 from the discretisation against the
 * closed-form width, to tol, and the estimate at least the true error. */
static void plane_scene(const char *what, const char **punch, double a_closed, double tol,
                        const char *solver_tol) {
  const char *sets[24] = {"surface.profile", "none", "load.P", "1e5", "solver.tol", solver_tol};
  size_t k = 6;
  for (size_t i = 0; punch[i]; i++) sets[k++] = punch[i];
  sets[k] = NULL;
  ic_result *r;
  int st = test_solve_default(sets, &r);
  tap_ok(st == IC_OK, "%s: solves (%d: %s)", what, st, r ? ic_result_message(r) : "");
  double a0 = test_get(r, "a0"), err = fabs(a0 - a_closed) / a_closed, est = test_get(r, "error_estimate.a0");
  tap_ok(err <= tol, "%s: a0 = %.15g against the closed form %.15g (rel err %.2e <= %.0e)", what, a0,
         a_closed, err, tol);
  tap_ok(est >= err, "%s: the estimate %.2e is at least the true error %.2e (n = %g, %s)", what, est, err,
         test_get(r, "n"), ic_result_method(r));
  tap_rel(test_get(r, "a_plane"), a_closed, 1e-14, "a_plane is the closed form");
  ic_result_free(r);
}

int main(void) {
  const double Estar = 2.0 * MU / (1.0 - NU), P = 1e5;
  gsl_set_error_handler_off(); /* as the library's plan does: errors come back as codes */
  table_checks("power k = 1 (wedge)", ic_punch_power(0.01, 1.0), P);
  table_checks("power k = 1.5", ic_punch_power(1.0, 1.5), P);
  table_checks("power k = 3", ic_punch_power(0.5, 3.0), P);
  table_checks("power k = 4", ic_punch_power(0.5, 4.0), P);
  table_checks("flat b = 1e-4, R = 0.01", ic_punch_flat(1e-4, 0.01), P);

  /* MATH §7 closed forms */
  double kk[] = {1.0, 1.5, 2.0, 3.0, 4.0};
  for (size_t i = 0; i < 5; i++) {
    double k = kk[i], A = 0.3;
    ic_punch pu = ic_punch_power(A, k);
    double ck = sqrt(M_PI) * tgamma((k + 1) / 2) / (2 * tgamma(k / 2 + 1)), a = 2e-4;
    char what[80];
    snprintf(what, sizeof what, "power k = %g: P = E* A k c_k a^k", k);
    tap_rel(ic_punch_load_from_width(&pu, MU, NU, a), Estar * A * k * ck * pow(a, k), 1e-13, what);
    if (k > 1) {
      ic_punch_set_reference(&pu, a);
      double Pa = ic_punch_load_from_width(&pu, MU, NU, a);
      snprintf(what, sizeof what, "power k = %g: p(0) = E* A k^2 c_k a^(k-1) / (pi (k-1))", k);
      tap_rel(ic_punch_plane_pressure(&pu, Pa, a, 0.0), Estar * A * k * k * ck * pow(a, k - 1) / (M_PI * (k - 1)),
              1e-9, what);
    }
  }
  {
    ic_punch w = ic_punch_power(0.02, 1.0);
    tap_rel(ic_punch_load_from_width(&w, MU, NU, 1e-4), Estar * 1e-4 * 0.02, 1e-14, "wedge: P = E* a cot(alpha)");
    tap_rel(ic_punch_plane_pressure(&w, Estar * 1e-4 * 0.02, 1e-4, 0.3e-4), Estar * 0.02 / M_PI * acosh(1 / 0.3),
            1e-13, "wedge: p = (E* cot(alpha)/pi) arccosh(a/|x|)");
    ic_punch f = ic_punch_flat(5e-5, 0.01);
    double a = 1e-4, phi0 = asin(0.5);
    tap_rel(ic_punch_load_from_width(&f, MU, NU, a), Estar * a * a / (4 * 0.01) * (M_PI - 2 * phi0 - sin(2 * phi0)),
            1e-14, "flat: P = (E* a^2/(4R)) (pi - 2 phi0 - sin 2phi0)");
    ic_punch f0 = ic_punch_flat(0.0, 0.01), cyl = ic_punch_cylinder_of_radius(0.01);
    tap_rel(ic_punch_width_from_load(&f0, MU, NU, P), ic_punch_width_from_load(&cyl, MU, NU, P), 1e-14,
            "flat with b = 0 is Hertz");
  }

  /* Physical scenes, plane boundary: the discretisation against the closed forms. */
  double A = 0.5;
  for (size_t i = 2; i < 5; i++) {
    double k = kk[i], ck = sqrt(M_PI) * tgamma((k + 1) / 2) / (2 * tgamma(k / 2 + 1));
    char ks[16], what[64];
    snprintf(ks, sizeof ks, "%g", k);
    snprintf(what, sizeof what, "plane boundary, power k = %g", k);
    const char *punch[] = {"punch.profile", "power", "punch.exponent", ks, "punch.coefficient", "0.5", NULL};
    /* k = 3: a0 converges fast (1e-13 at n = 128), p_max like n^-2.5: solver.tol on p_max */
    plane_scene(what, punch, pow(P / (Estar * A * k * ck), 1 / k), 1e-8, k == 3 ? "1e-6" : "1e-10");
  }
  {
    /* not smooth: the schemes converge algebraically (wedge a0 like n^-2, flat like n^-2) and
     * 1e-8 is beyond their n_max; the estimate stays honest */
    const char *wedge[] = {"punch.profile", "power", "punch.exponent", "1", "punch.coefficient", "0.01", NULL};
    plane_scene("plane boundary, wedge", wedge, P / (Estar * 0.01), 1e-5, "1e-5");
    const char *flat[] = {"punch.profile", "flat", "punch.flat_halfwidth", "1e-4", "punch.R", "0.01", NULL};
    ic_punch f = ic_punch_flat(1e-4, 0.01);
    plane_scene("plane boundary, flat", flat, ic_punch_width_from_load(&f, MU, NU, P), 1e-5, "1e-4");
  }
  {
    /* simplified problem: P of a prescribed width */
    const char *sets[] = {"surface.profile", "none", "load.a0", "0.01", "punch.profile", "power",
                          "punch.exponent", "3", "punch.coefficient", "0.5", "solver.tol", "1e-6", NULL};
    ic_result *r;
    int st = test_solve_default(sets, &r);
    double ck = sqrt(M_PI) * tgamma(2.0) / (2 * tgamma(2.5));
    tap_ok(st == IC_OK, "simplified problem, power k = 3, plane boundary: solves (%d)", st);
    tap_rel(test_get(r, "P"), Estar * 0.5 * 3 * ck * 1e-6, 1e-8, "simplified, power k = 3: P = E* A k c_k a0^k");
    ic_result_free(r);
  }

  /* exponent 2 with A = 1/(2R) is the cylinder, on the micro-undulated boundary */
  {
    const char *cyl[] = {"solver.tol", "1e-10", NULL};
    const char *pw[] = {"solver.tol", "1e-10", "punch.profile", "power", "punch.exponent", "2",
                        "punch.coefficient", "50", NULL};
    ic_result *rc, *rp;
    int sc = test_solve_default(cyl, &rc), sp = test_solve_default(pw, &rp);
    tap_ok(sc == IC_OK && sp == IC_OK, "default scene: cylinder and power k = 2 solve (%d, %d)", sc, sp);
    tap_rel(test_get(rp, "a0"), test_get(rc, "a0"), 1e-12, "power k = 2, A = 1/(2R): a0 is the cylinder's");
    tap_rel(test_get(rp, "p_max"), test_get(rc, "p_max"), 1e-12, "power k = 2, A = 1/(2R): p_max is the cylinder's");
    tap_rel(test_get(rp, "a_plane"), test_get(rc, "a_H"), 1e-14, "power k = 2: a_plane is a_H");
    ic_result_free(rc), ic_result_free(rp);
  }

  /* honest estimates of the spectral scheme on the micro-undulated boundary, against itself at
   * n = 1065 (its own a0 error: 2e-7 for the wedge, 1e-8 for the flat punch, against n = 4096;
   * solver.method = auto takes the panel scheme for these punches, which tests/test_panel.c
   * checks, and whose answers are closer than that reference) */
  {
    const char *wedge[] = {"punch.profile", "power", "punch.exponent", "1", "punch.coefficient", "0.02",
                           "load.P", "5e5", NULL};
    const char *flat[] = {"punch.profile", "flat", "punch.flat_halfwidth", "1e-4", NULL};
    const char **cases[] = {wedge, flat};
    const char *names[] = {"wedge", "flat"};
    for (size_t c = 0; c < 2; c++) {
      const char *sets[20], *ref[20];
      size_t k = 0;
      for (; cases[c][k]; k++) sets[k] = ref[k] = cases[c][k];
      sets[k] = "solver.tol", sets[k + 1] = "1e-4", sets[k + 2] = "solver.method", sets[k + 3] = "spectral";
      sets[k + 4] = NULL;
      ref[k] = "solver.method", ref[k + 1] = "spectral", ref[k + 2] = "solver.n", ref[k + 3] = "1065";
      ref[k + 4] = NULL;
      ic_result *r, *rr;
      int st = test_solve_default(sets, &r), sr = test_solve_default(ref, &rr);
      tap_ok(st == IC_OK && sr == IC_OK, "%s, micro-undulated boundary: solves (%d, %d)", names[c], st, sr);
      const char *q[] = {"a0", "lam"};
      for (size_t i = 0; i < 2; i++) {
        double err = fabs(test_get(r, q[i]) - test_get(rr, q[i])) / test_get(rr, q[i]);
        char en[40];
        snprintf(en, sizeof en, "error_estimate.%s", q[i]);
        tap_ok(test_get(r, en) >= err, "%s: the estimate of %s (%.2e at n = %g) is at least its error %.2e", names[c], q[i],
               test_get(r, en), test_get(r, "n"), err);
      }
      ic_result_free(r), ic_result_free(rr);
    }
  }

  /* the full problem's round trip on the micro-undulated boundary: P -> a0 -> P */
  {
    const char *full[] = {"punch.profile", "flat", "punch.flat_halfwidth", "5e-5", "solver.tol", "1e-4",
                          NULL};
    const char *brk[] = {"punch.profile", "flat", "punch.flat_halfwidth", "5e-5", "solver.tol", "1e-4",
                         "solver.nonlinear", "bracket", NULL};
    ic_result *r, *rb;
    int st = test_solve_default(full, &r), sb = test_solve_default(brk, &rb);
    tap_ok(st == IC_OK && sb == IC_OK, "flat, micro-undulated boundary, full problem: kinsol and bracket (%d, %d)",
           st, sb);
    tap_rel(test_get(rb, "a0"), test_get(r, "a0"), 1e-12, "flat: the bracket's a0 is Newton's");
    double a0 = test_get(r, "a0"), est = test_get(r, "error_estimate.a0");
    char a0s[40];
    snprintf(a0s, sizeof a0s, "%.17g", a0);
    const char *simp[] = {"punch.profile", "flat", "punch.flat_halfwidth", "5e-5", "solver.tol", "1e-4",
                          "load.a0", a0s, NULL};
    ic_result *r2;
    int s2 = test_solve_default(simp, &r2);
    double Pback = test_get(r2, "P"), err = fabs(Pback - 1e5) / 1e5;
    tap_ok(s2 == IC_OK && err <= 3.0 * (est + test_get(r2, "error_estimate.lam")),
           "flat: P -> a0 -> P returns P = %.12g (rel err %.2e, within the estimates %.1e + %.1e)", Pback, err, est,
           test_get(r2, "error_estimate.lam"));
    ic_result_free(r), ic_result_free(rb), ic_result_free(r2);
  }

  /* a table of the cylinder's g (Hermite interpolation is exact for a quadratic inside the
   * table) is the cylinder, on the micro-undulated boundary; a contact beyond it is refused */
  {
    char path[] = "/tmp/test_punch_profiles_XXXXXX";
    int fd = mkstemp(path);
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (f) {
      fprintf(f, "x g\n");
      for (int i = 0; i <= 400; i++) {
        double x = -5e-4 + 1e-3 * i / 400.0;
        fprintf(f, "%.17g %.17g\n", x, x * x / 0.02);
      }
      fclose(f);
    }
    const char *cyl[] = {"solver.tol", "1e-8", NULL};
    const char *tab[] = {"solver.tol", "1e-8", "punch.profile", "table", "punch.table", path, NULL};
    const char *far[] = {"punch.profile", "table", "punch.table", path, "load.P", "1e8", NULL};
    ic_result *rc, *rt, *rf;
    int sc = test_solve_default(cyl, &rc), st = test_solve_default(tab, &rt), sf = test_solve_default(far, &rf);
    tap_ok(sc == IC_OK && st == IC_OK, "table of the cylinder: solves (%d, %d: %s)", sc, st, ic_result_message(rt));
    /* a table is not known to be analytic: auto solves it by the spectral scheme, the
     * cylinder by the enriched one, so they agree within their estimates */
    double ea = test_get(rt, "error_estimate.a0") + test_get(rc, "error_estimate.a0");
    double ep = test_get(rt, "error_estimate.p_max") + test_get(rc, "error_estimate.p_max");
    tap_rel(test_get(rt, "a0"), test_get(rc, "a0"), ea, "table of the cylinder: a0 is the cylinder's within the estimates");
    tap_ok(!strcmp(ic_result_method(rt), "spectral"), "table punch: auto passes over the pair-estimate schemes (%s)",
           ic_result_method(rt));
    tap_rel(test_get(rt, "P"), test_get(rc, "P"), 1e-14, "table of the cylinder: P");
    tap_rel(test_get(rt, "a_plane"), test_get(rc, "a_H"), 1e-11, "table of the cylinder: a_plane is a_H");
    tap_rel(test_get(rt, "p_max"), test_get(rc, "p_max"), ep, "table of the cylinder: p_max is the cylinder's within the estimates");
    const char *m = rf ? ic_result_message(rf) : "";
    tap_ok(sf == IC_EINVAL && strstr(m, "punch table's range"), "a contact beyond the table is refused: %s", m);
    ic_result_free(rc), ic_result_free(rt), ic_result_free(rf);
    remove(path);
  }

  /* refusals, with the key named */
  {
    struct {
      const char *key, *value, *extra_key, *extra_value, *word;
    } bad[] = {
        {"punch.tilt", "0.001", "load.M", "1", "punch.tilt"},
        /* (an exponent below 1 is solved now: tests/test_punch_orders.c) */
        {"punch.profile", "flat", "punch.flat_halfwidth", "1e-3", "load.a0"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
      const char *sets[12] = {bad[i].key, bad[i].value};
      size_t k = 2;
      if (bad[i].extra_key) sets[k++] = bad[i].extra_key, sets[k++] = bad[i].extra_value;
      if (i == 1) sets[k++] = "load.a0", sets[k++] = "1e-4";
      sets[k] = NULL;
      ic_result *r;
      int st = test_solve_default(sets, &r);
      const char *m = r ? ic_result_message(r) : "";
      tap_ok(st == IC_EINVAL && strstr(m, bad[i].word), "refused, naming %s: %s", bad[i].word, m);
      ic_result_free(r);
    }
  }
  return tap_done();
}
