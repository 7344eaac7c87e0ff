/* src/punch.c — the punch shapes; only the cylinder so far.
 *
 * The cylinder of radius R, g(x) = x^2/(2R) (shallow: a0 << R), centred.  Its right-hand
 * side (mu a/((1-nu) P)) g'(a s) = mu a^2 s/((1-nu) P R) is, with the Hertz half-width of
 * the load, a_H^2 = 2 P R (1-nu)/(pi mu) (doc/theory.md §2; MATH §2, §7),
 *
 *   (2/pi) (a/a_H)^2 s = lam f(s),   f(s) = (2/pi) s,   lam = rho^2,  rho = a0/a_H,
 *
 * which is the paper's (24) (sign-checked in MATH §2).  The plane boundary gives Hertz:
 * p* = (2/pi) sqrt(1-s^2), peak 2P/(pi a_H), lam = 1.
 *
 * Every expression is written as the stages that carry their own copies write it (plan.c,
 * the former solve.c, report.c, sweep.c; the schemes' lam columns did too), so that replacing a copy by
 * a call leaves the answers the same to the last bit: keep them so.
 */
#include "config.h"

#include <math.h>

#include "punch.h"

enum { CYL_R = 0 };

static double cyl_height(const ic_punch *pu, double x) { return x * x / (2.0 * pu->param[CYL_R]); }
static double cyl_slope(const ic_punch *pu, double x) { return x / pu->param[CYL_R]; }

static double cyl_rhs(const ic_punch *pu, double s) {
  (void)pu;
  return 2.0 / M_PI * s;
}

/* (1/pi) s^2: the Winkler scheme's integrated equation (W) */
static double cyl_rhs_primitive(const ic_punch *pu, double s) {
  (void)pu;
  return s * s / M_PI;
}

static double cyl_lam(const ic_punch *pu, double rho) {
  (void)pu;
  return rho * rho;
}

static double cyl_dlam(const ic_punch *pu, double rho) {
  (void)pu;
  return 2.0 * rho;
}

/* Hertz: a_H^2 = 2 P R (1-nu)/(pi mu), i.e. P = pi a^2 E* / (4R), E* = 2 mu/(1-nu). */
static double cyl_width_from_load(const ic_punch *pu, double mu, double nu, double P) {
  return sqrt(2.0 * P * pu->param[CYL_R] * (1.0 - nu) / (M_PI * mu));
}

static double cyl_load_from_width(const ic_punch *pu, double mu, double nu, double a) {
  return M_PI * mu * a * a / (2.0 * pu->param[CYL_R] * (1.0 - nu));
}

static double cyl_peak_pressure(const ic_punch *pu, double P, double a) {
  (void)pu;
  return 2.0 * P / (M_PI * a);
}

/* p(x) = p_max sqrt(1 - (x/a)^2) on the contact, 0 outside. */
static double cyl_plane_pressure(const ic_punch *pu, double P, double a, double x) {
  double u = x / a;
  return fabs(u) < 1 ? cyl_peak_pressure(pu, P, a) * sqrt(1.0 - u * u) : 0.0;
}

static double cyl_plane_pstar(const ic_punch *pu, double s) {
  (void)pu;
  return fabs(s) < 1 ? (2.0 / M_PI) * sqrt(1.0 - s * s) : 0.0;
}

static double cyl_plane_pstar_max(const ic_punch *pu, double *s_at) {
  (void)pu;
  if (s_at) *s_at = 0.0;
  return 2.0 / M_PI;
}

const ic_punch_type ic_punch_type_cylinder = {
    .name = "cylinder",
    .param_names = {"R"},
    .symmetric = 1,
    .height = cyl_height,
    .slope = cyl_slope,
    .rhs = cyl_rhs,
    .rhs_primitive = cyl_rhs_primitive,
    .lam = cyl_lam,
    .dlam = cyl_dlam,
    .width_from_load = cyl_width_from_load,
    .load_from_width = cyl_load_from_width,
    .peak_pressure = cyl_peak_pressure,
    .plane_pressure = cyl_plane_pressure,
    .plane_pstar = cyl_plane_pstar,
    .plane_pstar_max = cyl_plane_pstar_max,
};

static const ic_punch cylinder_nondimensional = {&ic_punch_type_cylinder, {NAN}};

const ic_punch *ic_punch_cylinder(void) { return &cylinder_nondimensional; }

ic_punch ic_punch_cylinder_of_radius(double R) {
  return (ic_punch){&ic_punch_type_cylinder, {R}};
}

double ic_punch_height(const ic_punch *pu, double x) { return pu->type->height(pu, x); }
double ic_punch_slope(const ic_punch *pu, double x) { return pu->type->slope(pu, x); }
int ic_punch_symmetric(const ic_punch *pu) { return pu->type->symmetric; }
double ic_punch_rhs(const ic_punch *pu, double s) { return pu->type->rhs(pu, s); }
double ic_punch_rhs_primitive(const ic_punch *pu, double s) {
  return pu->type->rhs_primitive(pu, s);
}
double ic_punch_lam(const ic_punch *pu, double rho) { return pu->type->lam(pu, rho); }
double ic_punch_dlam(const ic_punch *pu, double rho) { return pu->type->dlam(pu, rho); }

double ic_punch_width_from_load(const ic_punch *pu, double mu, double nu, double P) {
  return pu->type->width_from_load(pu, mu, nu, P);
}

double ic_punch_load_from_width(const ic_punch *pu, double mu, double nu, double a) {
  return pu->type->load_from_width(pu, mu, nu, a);
}

double ic_punch_peak_pressure(const ic_punch *pu, double P, double a) {
  return pu->type->peak_pressure(pu, P, a);
}

double ic_punch_plane_pressure(const ic_punch *pu, double P, double a, double x) {
  return pu->type->plane_pressure(pu, P, a, x);
}

double ic_punch_plane_pstar(const ic_punch *pu, double s) { return pu->type->plane_pstar(pu, s); }

double ic_punch_plane_pstar_max(const ic_punch *pu, double *s_at) {
  return pu->type->plane_pstar_max(pu, s_at);
}
