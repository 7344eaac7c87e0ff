/* src/punch/punch.c — the punch shapes: cylinder, power law (wedge), flat with rounded corners, table.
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
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_min.h>

#include "micro/microgeometry.h"
#include "punch/punch.h"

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
    .scale_free = 1,
};

static const ic_punch cylinder_nondimensional = {.type = &ic_punch_type_cylinder, .param = {NAN}, .rho = 1.0};

const ic_punch *ic_punch_cylinder(void) { return &cylinder_nondimensional; }

ic_punch ic_punch_cylinder_of_radius(double R) {
  return (ic_punch){.type = &ic_punch_type_cylinder, .param = {R}, .rho = 1.0};
}

double ic_punch_height(const ic_punch *pu, double x) { return pu->type->height(pu, x); }
double ic_punch_slope(const ic_punch *pu, double x) { return pu->type->slope(pu, x); }
int ic_punch_symmetric(const ic_punch *pu) { return pu->type->symmetric; }
double ic_punch_rhs(const ic_punch *pu, double s) {
  return pu->drho && pu->type->scale_free ? 0.0 : pu->type->rhs(pu, s);
}
double ic_punch_rhs_primitive(const ic_punch *pu, double s) {
  return pu->drho && pu->type->scale_free ? 0.0 : pu->type->rhs_primitive(pu, s);
}
double ic_punch_lam(const ic_punch *pu, double rho) { return pu->type->lam(pu, rho); }
double ic_punch_dlam(const ic_punch *pu, double rho) { return pu->type->dlam(pu, rho); }

double ic_punch_width_from_load(const ic_punch *pu, double mu, double nu, double P) {
  return pu->type->width_from_load(pu, mu, nu, P);
}

double ic_punch_load_from_width(const ic_punch *pu, double mu, double nu, double a) {
  return pu->type->load_from_width(pu, mu, nu, a);
}

/* The centred plane-boundary laws: NAN where a type has none (a NULL entry). */
double ic_punch_peak_pressure(const ic_punch *pu, double P, double a) {
  return pu->type->peak_pressure ? pu->type->peak_pressure(pu, P, a) : NAN;
}

double ic_punch_plane_pressure(const ic_punch *pu, double P, double a, double x) {
  return pu->type->plane_pressure ? pu->type->plane_pressure(pu, P, a, x) : NAN;
}

double ic_punch_plane_pstar(const ic_punch *pu, double s) {
  return pu->type->plane_pstar ? pu->type->plane_pstar(pu, s) : NAN;
}

double ic_punch_plane_pstar_max(const ic_punch *pu, double *s_at) {
  if (pu->type->plane_pstar_max) return pu->type->plane_pstar_max(pu, s_at);
  if (s_at) *s_at = NAN;
  return NAN;
}

int ic_punch_scale_free(const ic_punch *pu) { return pu->type->scale_free; }
int ic_punch_smooth(const ic_punch *pu) { return !pu->type->smooth || pu->type->smooth(pu); }
int ic_punch_pressure_bounded(const ic_punch *pu) { return !pu->type->bounded || pu->type->bounded(pu); }
size_t ic_punch_breakpoints(const ic_punch *pu, double *s, double *order, size_t max) {
  return pu->type->breakpoints ? pu->type->breakpoints(pu, s, order, max) : 0;
}

ic_punch ic_punch_at(const ic_punch *pu, double rho) {
  ic_punch q = *pu;
  q.rho = rho;
  q.drho = 0;
  if (q.type->at) q.type->at(&q);
  return q;
}

ic_punch ic_punch_at_drho(const ic_punch *pu, double rho) {
  ic_punch q = ic_punch_at(pu, rho);
  q.drho = 1;
  return q;
}

void ic_punch_set_reference(ic_punch *pu, double a_ref) {
  if (pu->type == &ic_punch_type_cylinder) return; /* scale-free, and lam = rho^2 needs no width */
  pu->a_ref = a_ref;
  *pu = ic_punch_at(pu, 1.0);
}

static double sgn(double x) { return (double)((x > 0) - (x < 0)); }

/* ---- the plane-boundary pressure of any symmetric punch, by quadrature.
 *
 * The bounded solution of (1/pi) PV int p*(e)/(s-e) de = f(s) (lam = 1) is
 *   p*(s) = (1/pi) sqrt(1-s^2) PV int f(t)/(sqrt(1-t^2) (t-s)) dt
 * (Muskhelishvili; the consistency condition holds for odd f).  With f odd and t = sin th,
 *   PV int = 2 PV int_0^{pi/2} sin th f(sin th) / (sin^2 th - s^2) d th,
 * a Cauchy principal value at th_s = asin s that GSL's QAWC takes in the form
 * g(th)/(th - th_s), g smooth where f is. */
typedef struct {
  const ic_punch *pu;
  double s, th_s;
} pv_data;

static double pv_g(double th, void *v) {
  const pv_data *d = v;
  /* (th - th_s)/(sin th - s) without the cancellation: sin th - sin th_s =
   * 2 cos((th + th_s)/2) sin((th - th_s)/2) */
  double st = sin(th), half = 0.5 * (th - d->th_s);
  double ratio = (half == 0.0 ? 1.0 : half / sin(half)) / cos(0.5 * (th + d->th_s));
  return 2.0 * st * ic_punch_rhs(d->pu, st) * ratio / (st + d->s);
}

static double pv_g0(double th, void *v) {
  const pv_data *d = v;
  double st = sin(th);
  return st > 0 ? 2.0 * ic_punch_rhs(d->pu, st) / st : 0.0;
}

static double pv_regular(double th, void *v) {
  const pv_data *d = v;
  return pv_g(th, v) / (th - d->th_s);
}

/* QAGS where f may be singular (th = 0: a power law's apex), QAWC around th_s. */
static double plane_pstar_quadrature(const ic_punch *pu, double s) {
  s = fabs(s);
  if (!(s < 1)) return 0.0;
  enum { LIMIT = 1000 };
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(LIMIT);
  if (!w) return NAN;
  pv_data d = {pu, s, asin(s)};
  double I = NAN, I0 = 0.0, err;
  int st;
  if (s > 0) {
    gsl_function F0 = {pv_regular, &d}, F = {pv_g, &d};
    double mid = 0.5 * d.th_s;
    st = gsl_integration_qags(&F0, 0.0, mid, 0.0, 1e-12, LIMIT, w, &I0, &err);
    if (!st || st == GSL_EROUND) st = gsl_integration_qawc(&F, mid, M_PI / 2, d.th_s, 0.0, 1e-12, LIMIT, w, &I, &err);
    I += I0;
  } else {
    gsl_function F = {pv_g0, &d};
    st = gsl_integration_qags(&F, 0.0, M_PI / 2, 0.0, 1e-12, LIMIT, w, &I, &err);
  }
  gsl_integration_workspace_free(w);
  if (st && st != GSL_EROUND) return NAN;
  return sqrt(1.0 - s * s) * I / M_PI;
}

/* max of an even p* over [0, 1]: samples, then Brent around the best. */
static double pstar_max_search(const ic_punch *pu, double *s_at) {
  enum { SAMPLES = 400 };
  double best = -INFINITY, sb = 0.0;
  size_t ib = 0;
  for (size_t i = 0; i < SAMPLES; i++) {
    double s = (double)i / SAMPLES, p = ic_punch_plane_pstar(pu, s);
    if (p > best) best = p, sb = s, ib = i;
  }
  if (ib > 0) {
    double lo = sb - 1.0 / SAMPLES, hi = sb + 1.0 / SAMPLES;
    for (int it = 0; it < 80 && hi - lo > 1e-13; it++) { /* golden section */
      double m1 = hi - 0.6180339887498949 * (hi - lo), m2 = lo + 0.6180339887498949 * (hi - lo);
      if (ic_punch_plane_pstar(pu, m1) > ic_punch_plane_pstar(pu, m2)) hi = m2;
      else lo = m1;
    }
    double p = ic_punch_plane_pstar(pu, 0.5 * (lo + hi));
    if (p > best) best = p, sb = 0.5 * (lo + hi);
  }
  if (s_at) *s_at = sb;
  return best;
}

/* ---- power law g = A |x|^k (Steuermann; MATH §7): P = E* A k c_k a^k,
 * c_k = sqrt(pi) Gamma((k+1)/2) / (2 Gamma(k/2 + 1)), E* = 2 mu/(1-nu).  Then
 * (mu a/((1-nu) P)) g'(a s) = rho^k |s|^(k-1) sgn(s) / (2 c_k): f = |s|^(k-1) sgn(s)/(2 c_k),
 * lam = rho^k, scale-free.  k = 2, A = 1/(2R) is the cylinder (c_2 = pi/4). */
enum { POW_A = 0, POW_K, POW_CK };

static double pow_height(const ic_punch *pu, double x) {
  return pu->param[POW_A] * pow(fabs(x), pu->param[POW_K]);
}
static double pow_slope(const ic_punch *pu, double x) {
  double k = pu->param[POW_K];
  return pu->param[POW_A] * k * pow(fabs(x), k - 1.0) * sgn(x);
}
static double pow_rhs(const ic_punch *pu, double s) {
  return pow(fabs(s), pu->param[POW_K] - 1.0) * sgn(s) / (2.0 * pu->param[POW_CK]);
}
static double pow_rhs_primitive(const ic_punch *pu, double s) {
  double k = pu->param[POW_K];
  return pow(fabs(s), k) / (2.0 * k * pu->param[POW_CK]);
}
static double pow_lam(const ic_punch *pu, double rho) { return pow(rho, pu->param[POW_K]); }
static double pow_dlam(const ic_punch *pu, double rho) {
  double k = pu->param[POW_K];
  return k * pow(rho, k - 1.0);
}
static double pow_stiffness(const ic_punch *pu, double mu, double nu) { /* P / a^k */
  return 2.0 * mu / (1.0 - nu) * pu->param[POW_A] * pu->param[POW_K] * pu->param[POW_CK];
}
static double pow_width_from_load(const ic_punch *pu, double mu, double nu, double P) {
  return pow(P / pow_stiffness(pu, mu, nu), 1.0 / pu->param[POW_K]);
}
static double pow_load_from_width(const ic_punch *pu, double mu, double nu, double a) {
  return pow_stiffness(pu, mu, nu) * pow(a, pu->param[POW_K]);
}
/* The wedge (k = 1): p* = (1/pi) arccosh(1/|s|), log-singular at the apex; the
 * cylinder's k = 2 is Hertz; others by quadrature. */
static double pow_plane_pstar(const ic_punch *pu, double s) {
  double k = pu->param[POW_K], u = fabs(s);
  if (!(u < 1)) return 0.0;
  if (k == 1.0) return u > 0 ? acosh(1.0 / u) / M_PI : INFINITY;
  if (k == 2.0) return (2.0 / M_PI) * sqrt(1.0 - u * u);
  return plane_pstar_quadrature(pu, u);
}
static double pow_plane_pstar_max(const ic_punch *pu, double *s_at) {
  if (pu->param[POW_K] <= 1.0) {
    if (s_at) *s_at = 0.0;
    return INFINITY; /* the wedge's apex (log), or |x|^(k-1) below 1 */
  }
  return pstar_max_search(pu, s_at);
}
static double pow_peak_pressure(const ic_punch *pu, double P, double a) {
  return P / a * pow_plane_pstar_max(pu, NULL);
}
static double pow_plane_pressure(const ic_punch *pu, double P, double a, double x) {
  return P / a * pow_plane_pstar(pu, x / a);
}

/* |s|^(k-1) sgn(s) is analytic for odd k - 1 only */
static int pow_smooth(const ic_punch *pu) {
  double k = pu->param[POW_K];
  return k == 2.0 * floor(k / 2.0);
}
static int pow_bounded(const ic_punch *pu) { return pu->param[POW_K] > 1.0; }
/* the apex s = 0 unless f is analytic there */
static size_t pow_breakpoints(const ic_punch *pu, double *s, double *order, size_t max) {
  if (pow_smooth(pu)) return 0;
  if (max > 0) s[0] = 0.0, order[0] = pu->param[POW_K] - 1.0;
  return 1;
}
static int never(const ic_punch *pu) {
  (void)pu;
  return 0;
}

const ic_punch_type ic_punch_type_power = {
    .smooth = pow_smooth,
    .bounded = pow_bounded,
    .breakpoints = pow_breakpoints,
    .name = "power",
    .param_names = {"coefficient", "exponent"},
    .symmetric = 1,
    .scale_free = 1,
    .height = pow_height,
    .slope = pow_slope,
    .rhs = pow_rhs,
    .rhs_primitive = pow_rhs_primitive,
    .lam = pow_lam,
    .dlam = pow_dlam,
    .width_from_load = pow_width_from_load,
    .load_from_width = pow_load_from_width,
    .peak_pressure = pow_peak_pressure,
    .plane_pressure = pow_plane_pressure,
    .plane_pstar = pow_plane_pstar,
    .plane_pstar_max = pow_plane_pstar_max,
};

ic_punch ic_punch_power(double coefficient, double exponent) {
  double k = exponent;
  double ck = sqrt(M_PI) * exp(lgamma(0.5 * (k + 1.0)) - lgamma(0.5 * k + 1.0)) / 2.0;
  if (k == 2.0) ck = M_PI / 4.0; /* bit for bit the cylinder's 2/pi */
  if (k == 1.0) ck = 1.0;
  ic_punch pu = {.type = &ic_punch_type_power, .param = {coefficient, k, ck}, .rho = 1.0};
  return pu;
}

/* ---- flat of half-width b with rounded corners of radius R (Ciavarella, Hills & Monno
 * 1998; MATH §7).  With q = b/a = sin(phi0) and h(q) = pi - 2 phi0 - sin(2 phi0),
 * P_plane(a) = (E* a^2/(4R)) h(q) = mu a^2 h/(2R(1-nu)), and
 *   f(s; a) = mu a g'(a s)/((1-nu) P_plane(a)) = 2 (|s| - q)_+ sgn(s) / h(q),
 * which depends on a through q: in the full problem q = q_ref/rho, q_ref = b/a_ref, and
 * lam(rho) = rho^2 h(q)/h(q_ref).  h'(q) = -4 sqrt(1 - q^2).  b = 0 is the cylinder. */
enum { FLAT_R = 0, FLAT_B };
enum { FC_Q = 0, FC_H, FC_DH, FC_DQ }; /* cache: q, h(q), h'(q), dq/drho at rho */

static double flat_h(double q) { return M_PI - 2.0 * asin(q) - 2.0 * q * sqrt(1.0 - q * q); }

static void flat_at(ic_punch *pu) {
  double q = pu->param[FLAT_B] / (pu->a_ref * pu->rho);
  pu->cache[FC_Q] = q;
  pu->cache[FC_H] = q < 1 ? flat_h(q) : NAN;
  pu->cache[FC_DH] = -4.0 * sqrt(1.0 - q * q);
  pu->cache[FC_DQ] = -q / pu->rho;
}

static double flat_height(const ic_punch *pu, double x) {
  double u = fmax(fabs(x) - pu->param[FLAT_B], 0.0);
  return u * u / (2.0 * pu->param[FLAT_R]);
}
static double flat_slope(const ic_punch *pu, double x) {
  return fmax(fabs(x) - pu->param[FLAT_B], 0.0) * sgn(x) / pu->param[FLAT_R];
}
static double flat_rhs(const ic_punch *pu, double s) {
  const double *c = pu->cache;
  double v = fmax(fabs(s) - c[FC_Q], 0.0), u = v * sgn(s), h = c[FC_H];
  if (!pu->drho) return 2.0 * u / h;
  double dfdq = -2.0 * (v > 0) * sgn(s) / h - 2.0 * u * c[FC_DH] / (h * h);
  return c[FC_DQ] * dfdq;
}
static double flat_rhs_primitive(const ic_punch *pu, double s) {
  const double *c = pu->cache;
  double v = fmax(fabs(s) - c[FC_Q], 0.0), h = c[FC_H];
  if (!pu->drho) return v * v / h;
  return c[FC_DQ] * (-2.0 * v / h - v * v * c[FC_DH] / (h * h));
}
/* the corners |s| = q = b/a0, where the curvature jumps (b = 0: the cylinder, none) */
static size_t flat_breakpoints(const ic_punch *pu, double *s, double *order, size_t max) {
  double q = pu->cache[FC_Q];
  if (!(q > 0 && q < 1)) return 0;
  for (size_t k = 0; k < 2 && k < max; k++) s[k] = k ? q : -q, order[k] = 1.0;
  return 2;
}
static double flat_lam(const ic_punch *pu, double rho) {
  double qr = pu->param[FLAT_B] / pu->a_ref, q = qr / rho;
  return rho * rho * flat_h(q) / flat_h(qr);
}
static double flat_dlam(const ic_punch *pu, double rho) {
  double qr = pu->param[FLAT_B] / pu->a_ref, q = qr / rho;
  return rho * (2.0 * flat_h(q) + 4.0 * q * sqrt(1.0 - q * q)) / flat_h(qr);
}
static double flat_load_from_width(const ic_punch *pu, double mu, double nu, double a) {
  double b = pu->param[FLAT_B];
  if (!(a > b)) return NAN;
  return mu * a * a * flat_h(b / a) / (2.0 * pu->param[FLAT_R] * (1.0 - nu));
}
/* P_plane(a) grows from 0 at a = b: bisection to the last bit. */
static double flat_width_from_load(const ic_punch *pu, double mu, double nu, double P) {
  double b = pu->param[FLAT_B], lo = b, hi = b + sqrt(2.0 * P * pu->param[FLAT_R] * (1.0 - nu) / (M_PI * mu));
  while (flat_load_from_width(pu, mu, nu, hi) < P) hi = b + 2.0 * (hi - b);
  for (int it = 0; it < 200; it++) {
    double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (flat_load_from_width(pu, mu, nu, mid) < P) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}
/* Closed form of the plane-boundary pressure (the integral above done by hand), with
 * c = sqrt(1-s^2), w0 = cos(phi0) = sqrt(1-q^2):
 *   p* = (2/(pi h)) [(pi - 2 phi0) c + s ln|(c q/w0 + s)/(c q/w0 - s)| - q ln|(c + w0)/(c - w0)|],
 * whose two logarithms cancel at |s| = q to (2/(pi h)) [(pi - 2 phi0) w0 + 2 q ln q]. */
static double flat_pstar_q(double q, double s) {
  s = fabs(s);
  if (!(s < 1)) return 0.0;
  double c = sqrt(1.0 - s * s), w0 = sqrt(1.0 - q * q), h = flat_h(q), phi0 = asin(q);
  if (q == 0.0) return (2.0 / M_PI) * c;
  if (s == q) return 2.0 / (M_PI * h) * ((M_PI - 2.0 * phi0) * w0 + 2.0 * q * log(q));
  double t = c * q / w0;
  return 2.0 / (M_PI * h) *
         ((M_PI - 2.0 * phi0) * c + s * log(fabs((t + s) / (t - s))) - q * log(fabs((c + w0) / (c - w0))));
}
static double flat_plane_pstar(const ic_punch *pu, double s) {
  return flat_pstar_q(pu->param[FLAT_B] / pu->a_ref, s);
}
static double flat_plane_pstar_max(const ic_punch *pu, double *s_at) { return pstar_max_search(pu, s_at); }
static double flat_peak_pressure(const ic_punch *pu, double P, double a) {
  ic_punch q = *pu;
  ic_punch_set_reference(&q, a);
  return P / a * flat_plane_pstar_max(&q, NULL);
}
static double flat_plane_pressure(const ic_punch *pu, double P, double a, double x) {
  return P / a * flat_pstar_q(pu->param[FLAT_B] / a, x / a);
}

const ic_punch_type ic_punch_type_flat = {
    .smooth = never, /* the kink of f at |s| = b/a0 */
    .breakpoints = flat_breakpoints,
    .name = "flat",
    .param_names = {"R", "flat_halfwidth"},
    .symmetric = 1,
    .scale_free = 0,
    .height = flat_height,
    .slope = flat_slope,
    .rhs = flat_rhs,
    .rhs_primitive = flat_rhs_primitive,
    .lam = flat_lam,
    .dlam = flat_dlam,
    .width_from_load = flat_width_from_load,
    .load_from_width = flat_load_from_width,
    .peak_pressure = flat_peak_pressure,
    .plane_pressure = flat_plane_pressure,
    .plane_pstar = flat_plane_pstar,
    .plane_pstar_max = flat_plane_pstar_max,
    .at = flat_at,
};

ic_punch ic_punch_flat(double b, double R) {
  return (ic_punch){.type = &ic_punch_type_flat, .param = {R, b}, .a_ref = NAN, .rho = 1.0};
}

int ic_punch_rho_ok(const ic_punch *pu, double rho) {
  if (pu->type == &ic_punch_type_table || pu->type == &ic_punch_type_table_asym)
    return rho > 0 && rho * pu->a_ref <= ic_punch_range(pu);
  if (pu->type != &ic_punch_type_flat) return rho > 0;
  return rho > 0 && pu->param[FLAT_B] < rho * pu->a_ref;
}

/* ---- a tabulated punch (MATH §7 with P_plane by quadrature).  g is the cubic Hermite
 * interpolant of the samples with Catmull-Rom slopes (C1; g' odd for symmetric samples),
 * extended linearly beyond the table (only the gap check looks there).  With
 * Q(a) = int_{-1}^{1} a g'(a t) t / sqrt(1-t^2) dt = 2 int_0^{pi/2} a g'(a sin th) sin th d th,
 * the plane boundary gives P_plane(a) = mu Q(a)/(1-nu) (int p* = int f s/sqrt(1-s^2) for
 * the bounded solution), so
 *   f(s; a) = a g'(a s)/Q(a),  F(s; a) = g(a s)/Q(a),  lam(rho) = Q(rho a_ref)/Q(a_ref).
 * The derivatives in rho are central differences (relative step 1e-6): they feed Newton's
 * Jacobian only. */

enum { TAB_QREF = 0 };
enum { TC_Q = 0, TC_QP, TC_QM }; /* cache: Q(a), Q(a (1 + h)), Q(a (1 - h)), a = rho a_ref */
static const double TAB_H = 1e-6;

static double tab_slope_at(const mg_table *t, size_t i) {
  size_t n = t->n;
  if (i == 0) return (t->y[1] - t->y[0]) / (t->x[1] - t->x[0]);
  if (i == n - 1) return (t->y[n - 1] - t->y[n - 2]) / (t->x[n - 1] - t->x[n - 2]);
  return (t->y[i + 1] - t->y[i - 1]) / (t->x[i + 1] - t->x[i - 1]);
}

/* g (deriv = 0) or g' (deriv = 1) of the interpolant at x. */
static double tab_eval(const mg_table *t, double x, int deriv) {
  size_t n = t->n;
  if (x <= t->x[0]) return deriv ? tab_slope_at(t, 0) : t->y[0] + (x - t->x[0]) * tab_slope_at(t, 0);
  if (x >= t->x[n - 1])
    return deriv ? tab_slope_at(t, n - 1) : t->y[n - 1] + (x - t->x[n - 1]) * tab_slope_at(t, n - 1);
  size_t lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    size_t mid = (lo + hi) / 2;
    if (t->x[mid] <= x) lo = mid;
    else hi = mid;
  }
  double h = t->x[hi] - t->x[lo], u = (x - t->x[lo]) / h, y0 = t->y[lo], y1 = t->y[hi];
  double m0 = tab_slope_at(t, lo) * h, m1 = tab_slope_at(t, hi) * h;
  if (deriv)
    return ((6 * u * u - 6 * u) * y0 + (3 * u * u - 4 * u + 1) * m0 + (6 * u - 6 * u * u) * y1 +
            (3 * u * u - 2 * u) * m1) / h;
  double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * y0 + (u3 - 2 * u2 + u) * m0 + (3 * u2 - 2 * u3) * y1 + (u3 - u2) * m1;
}

typedef struct {
  const mg_table *t;
  double a;
  int full;
} tab_q_data;

static double tab_q_integrand(double th, void *v) {
  const tab_q_data *d = v;
  double st = sin(th);
  return (d->full ? 1.0 : 2.0) * d->a * tab_eval(d->t, d->a * st, 1) * st;
}

/* Q(a), with the samples inside (0, a) as break points (g'' jumps there).  An asymmetric
 * table's (full): int_{-pi/2}^{pi/2} a g'(a sin th) sin th d th, the samples inside (-a, a)
 * the break points: the load of the contact (-a, a) on the plane boundary, which measures its
 * width (a_H, lam) though the contact itself is shifted. */
static double tab_Q_any(const mg_table *t, double a, int full) {
  enum { LIMIT = 1000 };
  size_t np = 2;
  for (size_t i = 0; i < t->n; i++) np += (full ? t->x[i] > -a : t->x[i] > 0) && t->x[i] < a;
  double *pts = malloc(np * sizeof *pts);
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(LIMIT);
  double Q = NAN, err;
  if (pts && w) {
    size_t k = 0;
    pts[k++] = full ? -M_PI / 2 : 0.0;
    for (size_t i = 0; i < t->n; i++)
      if ((full ? t->x[i] > -a : t->x[i] > 0) && t->x[i] < a) pts[k++] = asin(t->x[i] / a);
    pts[k++] = M_PI / 2;
    tab_q_data d = {t, a, full};
    gsl_function F = {tab_q_integrand, &d};
    int st = gsl_integration_qagp(&F, pts, k, 0.0, 1e-13, LIMIT, w, &Q, &err);
    if (st && st != GSL_EROUND) Q = NAN;
  }
  free(pts);
  if (w) gsl_integration_workspace_free(w);
  return Q;
}

extern const ic_punch_type ic_punch_type_table_asym;
static int tab_full(const ic_punch *pu) { return pu->type == &ic_punch_type_table_asym; }
static double tab_Q(const ic_punch *pu, double a) { return tab_Q_any(pu->data, a, tab_full(pu)); }

static void tab_at(ic_punch *pu) {
  double a = pu->a_ref * pu->rho;
  pu->cache[TC_Q] = tab_Q(pu, a);
  pu->cache[TC_QP] = tab_Q(pu, a * (1.0 + TAB_H));
  pu->cache[TC_QM] = tab_Q(pu, a * (1.0 - TAB_H));
  if (pu->rho == 1.0) pu->param[TAB_QREF] = pu->cache[TC_Q]; /* lam's denominator */
}

static double tab_height(const ic_punch *pu, double x) { return tab_eval(pu->data, x, 0); }
static double tab_slope(const ic_punch *pu, double x) { return tab_eval(pu->data, x, 1); }

static double tab_f(const ic_punch *pu, double a, double Q, double s, int primitive) {
  return primitive ? tab_eval(pu->data, a * s, 0) / Q : a * tab_eval(pu->data, a * s, 1) / Q;
}
static double tab_rhs_any(const ic_punch *pu, double s, int primitive) {
  double a = pu->a_ref * pu->rho;
  if (!pu->drho) return tab_f(pu, a, pu->cache[TC_Q], s, primitive);
  double up = tab_f(pu, a * (1.0 + TAB_H), pu->cache[TC_QP], s, primitive);
  double dn = tab_f(pu, a * (1.0 - TAB_H), pu->cache[TC_QM], s, primitive);
  return (up - dn) / (2.0 * TAB_H * pu->rho);
}
static double tab_rhs(const ic_punch *pu, double s) { return tab_rhs_any(pu, s, 0); }
static double tab_rhs_primitive(const ic_punch *pu, double s) { return tab_rhs_any(pu, s, 1); }
static double tab_lam(const ic_punch *pu, double rho) {
  return tab_Q(pu, rho * pu->a_ref) / pu->param[TAB_QREF];
}
static double tab_dlam(const ic_punch *pu, double rho) {
  double d = rho * TAB_H;
  return (tab_lam(pu, rho + d) - tab_lam(pu, rho - d)) / (2.0 * d);
}

double ic_punch_range(const ic_punch *pu) {
  if (pu->type != &ic_punch_type_table && !tab_full(pu)) return INFINITY;
  const mg_table *t = pu->data;
  return tab_full(pu) ? fmin(t->x[t->n - 1], -t->x[0]) : t->x[t->n - 1];
}

int ic_punch_table_span(const ic_punch *pu, double *x_first, double *x_last) {
  if (pu->type != &ic_punch_type_table && !tab_full(pu)) return 0;
  const mg_table *t = pu->data;
  *x_first = t->x[0], *x_last = t->x[t->n - 1];
  return 1;
}

static double tab_load_from_width(const ic_punch *pu, double mu, double nu, double a) {
  if (!(a > 0 && a <= ic_punch_range(pu))) return NAN;
  return mu * tab_Q(pu, a) / (1.0 - nu);
}
/* P_plane grows with a for a convex punch: bisection on (0, X]; NAN beyond the table. */
static double tab_width_from_load(const ic_punch *pu, double mu, double nu, double P) {
  double lo = 0.0, hi = ic_punch_range(pu);
  if (!(tab_load_from_width(pu, mu, nu, hi) >= P)) return NAN;
  for (int it = 0; it < 200; it++) {
    double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (tab_load_from_width(pu, mu, nu, mid) < P) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}
/* the samples inside the contact, where the interpolant's g'' jumps */
static size_t tab_breakpoints(const ic_punch *pu, double *s, double *order, size_t max) {
  const mg_table *t = pu->data;
  double a = pu->a_ref * pu->rho;
  size_t n = 0, total = 0;
  for (size_t i = 0; i < t->n; i++) {
    double c = t->x[i] / a;
    if (!(c > -1 && c < 1)) continue;
    if (n < max) order[n] = 1.0, s[n++] = c;
    total++;
  }
  return total;
}
static double tab_plane_pstar(const ic_punch *pu, double s) { return plane_pstar_quadrature(pu, s); }
static double tab_plane_pstar_max(const ic_punch *pu, double *s_at) { return pstar_max_search(pu, s_at); }
static double tab_peak_pressure(const ic_punch *pu, double P, double a) {
  ic_punch q = *pu;
  ic_punch_set_reference(&q, a);
  return P / a * tab_plane_pstar_max(&q, NULL);
}
static double tab_plane_pressure(const ic_punch *pu, double P, double a, double x) {
  ic_punch q = *pu;
  ic_punch_set_reference(&q, a);
  return P / a * tab_plane_pstar(&q, x / a);
}

const ic_punch_type ic_punch_type_table = {
    .name = "table",
    .param_names = {"Q_ref"},
    .symmetric = 1,
    .scale_free = 0,
    .smooth = never, /* the interpolant's g'' jumps at the samples */
    .breakpoints = tab_breakpoints,
    .height = tab_height,
    .slope = tab_slope,
    .rhs = tab_rhs,
    .rhs_primitive = tab_rhs_primitive,
    .lam = tab_lam,
    .dlam = tab_dlam,
    .width_from_load = tab_width_from_load,
    .load_from_width = tab_load_from_width,
    .peak_pressure = tab_peak_pressure,
    .plane_pressure = tab_plane_pressure,
    .plane_pstar = tab_plane_pstar,
    .plane_pstar_max = tab_plane_pstar_max,
    .at = tab_at,
};

/* The asymmetric table: the same interpolant, solved only by the asymmetric contact (both
 * ends unknown); its centred plane-boundary laws (the symmetric quadratures) do not apply,
 * the plane reference is solved (problem/asymmetric.c). */
const ic_punch_type ic_punch_type_table_asym = {
    .name = "table",
    .param_names = {"Q_ref"},
    .symmetric = 0,
    .scale_free = 0,
    .smooth = never,
    .height = tab_height,
    .slope = tab_slope,
    .rhs = tab_rhs,
    .rhs_primitive = tab_rhs_primitive,
    .lam = tab_lam,
    .dlam = tab_dlam,
    .width_from_load = tab_width_from_load,
    .load_from_width = tab_load_from_width,
    /* no centred plane-boundary laws (NULL: NAN) */
    .at = tab_at,
};

int ic_punch_table(const void *samples, ic_punch *out) {
  const mg_table *t = samples;
  size_t n = t->n;
  double span = t->x[n - 1] - t->x[0], gmax = 0.0;
  int sym = 1;
  for (size_t i = 0; i < n; i++) gmax = fmax(gmax, fabs(t->y[i] - t->y[n / 2]));
  for (size_t i = 0; i < n; i++)
    if (fabs(t->x[i] + t->x[n - 1 - i]) > 1e-9 * span || fabs(t->y[i] - t->y[n - 1 - i]) > 1e-9 * gmax) sym = 0;
  *out = (ic_punch){.type = sym ? &ic_punch_type_table : &ic_punch_type_table_asym, .a_ref = NAN, .rho = 1.0, .data = t};
  return sym ? 1 : 2;
}

double ic_punch_apex_exponent(const ic_punch *pu) {
  return pu->type == &ic_punch_type_power ? pu->param[1] : 1.0;
}

/* The cylinder's plane boundary is Hertz's closed form, reported without a solve (and its
 * tilted contact is Hertz shifted by R tilt); every other punch's is solved. */
int ic_punch_plane_closed_form(const ic_punch *pu) { return pu->type == &ic_punch_type_cylinder; }

double ic_punch_centred_lam(const ic_punch *pu, double rho) {
  if (pu->type == &ic_punch_type_cylinder) return rho * rho;
  return ic_punch_rho_ok(pu, rho) ? ic_punch_lam(pu, rho) : NAN;
}

int ic_punch_shallow(const ic_punch *pu, double R, double centre, double a0, char *why, size_t len) {
  /* The half-space and the parabolic punch are expansions in a0/R: at a0 = R/10 the punch's
   * profile departs from its parabola by 0.25 % and the surface slope is 0.1; beyond, the
   * model's answer no longer describes a cylinder. */
  if (pu->type == &ic_punch_type_cylinder) {
    if (!(a0 > R / 10.0)) return 1;
    snprintf(why, len,
             "the contact half-width a0 = %.3g m is not small against the cylinder radius "
             "R = %g m (a0 > R/10): the premises of a half-space and of a shallow "
             "parabolic punch (a0 << R) are violated",
             a0, R);
    return 0;
  }
  /* Any other punch by the same measure, the slope of its profile at the contact's ends
   * (the cylinder's is a0/R): a flat's R is its corners' radius, and (a0 - b)/R counts */
  if (!isfinite(a0)) return 1;
  double sl = fmax(fabs(ic_punch_slope(pu, centre - a0)), fabs(ic_punch_slope(pu, centre + a0)));
  if (!(isfinite(sl) && sl > 0.1)) return 1;
  snprintf(why, len,
           "the punch's slope at the contact's ends, %.3g, is not small (above 0.1): the "
           "premises of a half-space and of a shallow punch are violated",
           sl);
  return 0;
}

const char *ic_punch_plane_label(const ic_punch *pu) {
  return !pu->type || pu->type == &ic_punch_type_cylinder ? "Hertz" : "plane";
}

int ic_punch_rhs_linear(const ic_punch *pu) {
  return pu->type == &ic_punch_type_cylinder || (pu->type == &ic_punch_type_power && pu->param[1] == 2.0);
}

double ic_punch_apex_log_coefficient(const ic_punch *pu, double mu_c, double nu) {
  if (pu->type != &ic_punch_type_power || pu->param[1] != 1.0) return NAN;
  return 2.0 * mu_c / (1.0 - nu) * pu->param[0] / M_PI;
}
