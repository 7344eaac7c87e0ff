/* tests/test_punch.c — the punch table (src/punch/punch.h), the cylinder's: its right-hand side is
 * the one its shape gives (MATH §7), its lam(rho) and antiderivative are consistent, its
 * plane-boundary law is Hertz's (P = pi a^2 E* / (4R), p = (E* / (2R)) sqrt(a^2 - x^2)), and the
 * schemes refuse a punch they cannot solve for. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "impcontact.h"
#include "level/solver.h"
#include "tap.h"

int main(void) {
  const double mu = 8.0e10, nu = 0.3, R = 0.05, P = 3.0e5, Estar = 2.0 * mu / (1.0 - nu);
  ic_punch cyl = ic_punch_cylinder_of_radius(R);
  const ic_punch *nd = ic_punch_cylinder();

  tap_ok(ic_punch_symmetric(&cyl) && ic_punch_symmetric(nd), "the cylinder is symmetric");
  tap_rel(ic_punch_height(&cyl, 1e-3), 1e-6 / (2.0 * R), 1e-15, "g(x) = x^2/(2R)");
  tap_rel(ic_punch_slope(&cyl, 1e-3), 1e-3 / R, 1e-15, "g'(x) = x/R");

  /* The equation's right-hand side (mu a/((1-nu) P)) g'(a s), a = rho a_ref, is lam(rho) f(s). */
  double aref = ic_punch_width_from_load(&cyl, mu, nu, P), worst = 0.0;
  for (double rho = 0.5; rho <= 2.0; rho += 0.25)
    for (double s = -2.0; s <= 2.0; s += 0.125) {
      double a = rho * aref, want = mu * a / ((1.0 - nu) * P) * ic_punch_slope(&cyl, a * s);
      double got = ic_punch_lam(nd, rho) * ic_punch_rhs(nd, s);
      worst = fmax(worst, fabs(got - want) / fmax(fabs(want), 1e-300));
    }
  tap_ok(worst < 1e-14, "lam(rho) f(s) is the shape's right-hand side for |s| <= 2, rho in "
                        "[0.5, 2] (rel err %.1e)", worst);
  tap_rel(ic_punch_lam(nd, 1.0), 1.0, 0.0, "lam(1) = 1: the plane-boundary width of the load");

  double worst_d = 0.0, worst_F = 0.0, h = 1e-5;
  for (double x = -2.0; x <= 2.0; x += 0.25) {
    double fd = (ic_punch_lam(nd, x + h) - ic_punch_lam(nd, x - h)) / (2.0 * h);
    worst_d = fmax(worst_d, fabs(fd - ic_punch_dlam(nd, x)));
    double Fd = (ic_punch_rhs_primitive(nd, x + h) - ic_punch_rhs_primitive(nd, x - h)) / (2.0 * h);
    worst_F = fmax(worst_F, fabs(Fd - ic_punch_rhs(nd, x)));
  }
  tap_ok(worst_d < 1e-9, "dlam/drho is the derivative of lam (max diff %.1e)", worst_d);
  tap_ok(worst_F < 1e-9, "rhs_primitive is an antiderivative of rhs (max diff %.1e)", worst_F);

  /* Hertz (MATH §7) */
  double a = aref;
  tap_rel(P, M_PI * a * a * Estar / (4.0 * R), 1e-14, "width_from_load: P = pi a^2 E*/(4R)");
  tap_rel(ic_punch_load_from_width(&cyl, mu, nu, a), P, 1e-14, "load_from_width inverts it");
  tap_rel(ic_punch_peak_pressure(&cyl, P, a), Estar * a / (2.0 * R), 1e-14,
          "peak pressure (E*/(2R)) a");
  double worst_p = 0.0, integral = 0.0, pstar_int = 0.0;
  enum { NQ = 400 };
  for (int i = 0; i < NQ; i++) { /* midpoint rule in the angle: exact enough for sqrt */
    double th = M_PI * (i + 0.5) / NQ, x = a * cos(th), dx = a * sin(th) * M_PI / NQ;
    double p = ic_punch_plane_pressure(&cyl, P, a, x);
    worst_p = fmax(worst_p, fabs(p - Estar / (2.0 * R) * sqrt(a * a - x * x)) / (Estar * a / (2.0 * R)));
    integral += p * dx;
    pstar_int += ic_punch_plane_pstar(nd, cos(th)) * sin(th) * M_PI / NQ;
  }
  tap_ok(worst_p < 1e-13, "plane_pressure is (E*/(2R)) sqrt(a^2 - x^2) (rel err %.1e)", worst_p);
  tap_rel(integral, P, 1e-6, "the plane pressure carries the load");
  tap_rel(pstar_int, 1.0, 1e-6, "the plane p* integrates to 1 (24)");
  tap_ok(ic_punch_plane_pressure(&cyl, P, a, 1.01 * a) == 0.0 && ic_punch_plane_pstar(nd, -1.0) == 0.0,
         "no pressure outside the contact");
  double s_at = 1.0, pm = ic_punch_plane_pstar_max(nd, &s_at);
  tap_ok(pm == ic_punch_plane_pstar(nd, 0.0) && s_at == 0.0, "plane p* peaks at s = 0, %.15g", pm);
  tap_ok(isnan(ic_punch_width_from_load(nd, mu, nu, P)),
         "the nondimensional cylinder has no radius: its physical law answers NaN");

  /* A punch no scheme solves for yet: the schemes refuse it rather than answer wrongly. */
  ic_punch_type tilted = ic_punch_type_cylinder;
  tilted.symmetric = 0;
  ic_punch asym = {.type = &tilted, .param = {R}};
  ic_level L;
  int st = ic_level_init(&L, &ic_disc_spectral, 8, &asym);
  tap_ok(st == IC_EUNSUP, "an asymmetric punch is refused (status %d)", st);
  ic_level_free(&L);
  st = ic_level_init(&L, &ic_disc_spectral, 8, nd);
  tap_ok(st == IC_OK && L.d.punch.type == &ic_punch_type_cylinder,
         "a level keeps its own copy of the punch (status %d)", st);
  ic_level_free(&L);
  return tap_done();
}
