/* src/punch/punch.h — the punch: its shape, the right-hand side it gives the contact equation, and
 * its closed-form plane-boundary law (GSL style: one table of functions per shape).
 *
 * A rigid punch of height g(x) above its lowest point, pressed without friction on (c-a, c+a),
 * gives (doc/theory.md; MATH §7), with s = (x - c)/a and p*(s) = a p(c + a s)/P,
 *
 *   LHS[p*](s) = (mu a / ((1-nu) P)) g'(c + a s),    int p* = 1 (24),   p*(+-1) = 0 (25),
 *
 * LHS the Cauchy term plus the layer's term.  For a scale-free punch (a power of |x|) the
 * right-hand side factors into a number and a fixed function,
 *
 *   LHS[p*](s) = lam f(s),
 *
 * normalised so that the plane boundary (beta0 = 0) gives lam = 1.  The schemes discretise that
 * form: f is all they know of the punch.  In the simplified problem (a0 given) lam is an
 * unknown; in the full problem (load P given) lam = lam(rho), rho = a0/a_ref, where a_ref is
 * the plane-boundary width of the same load (width_from_load), so rho = 1 on a plane boundary.
 *
 * In general (MATH §7) the split is, with P_plane(a) the plane-boundary load of half-width a,
 *
 *   f(s; a) = mu a g'(a s) / ((1-nu) P_plane(a)),   lam = P_plane(a0) / P,
 *
 * so lam = 1 on a plane boundary, and in the full problem lam(rho) = P_plane(rho a_ref)/P.
 * A power-law punch (cylinder, wedge, g = A |x|^k) is scale-free: f does not depend on a and
 * lam = rho^k.  A flat punch with rounded corners is not: f depends on b/a0.  For such a punch
 * the full problem's lam column follows rho; the level rebuilds it from ic_punch_at(rho) and
 * its derivative from ic_punch_at_drho(rho) (solver.c: ic_level_follow_rho), through the
 * scheme's own constant_part, so no scheme needs to know.
 *
 * Tilted punches and moments (the contact asymmetric: the centre c is an unknown fixed by the
 * second end condition) are solved by src/problem/asymmetric.c from the shape's slope alone; the
 * schemes (ic_disc_init) refuse a punch whose table is not symmetric.
 */
#ifndef IC_PUNCH_H
#define IC_PUNCH_H

#include <stddef.h>

enum { IC_PUNCH_MAX_PARAMS = 4 };

typedef struct ic_punch ic_punch;

typedef struct {
  const char *name;
  const char *param_names[IC_PUNCH_MAX_PARAMS]; /* of ic_punch.param, in m or 1 */
  int symmetric;   /* g even about its lowest point: the contact is centred and p* even */
  int scale_free;  /* f independent of a0 (lam carries all of rho); else see ic_punch_at */
  /* f analytic on [-1, 1] (the cylinder; a power law of even integer exponent): the
   * schemes' error expansions hold.  Else the ladder estimates from the observed order. */
  int (*smooth)(const ic_punch *pu);
  /* Optional (NULL: none): the points of (-1, 1) where f is not analytic, in s at the punch's
   * rho (they move with a0 in the full problem): up to max of them into s (ascending), with
   * their orders into order (f - its smooth part ~ |s - c|^order there), the count returned.
   * The flat's corners +-b/a0 (order 1: a kink), a power law's apex 0 (order k - 1, k not an
   * even integer), a table's knots (1).  scheme/panel.c builds its basis on them. */
  size_t (*breakpoints)(const ic_punch *pu, double *s, double *order, size_t max);
  /* the pressure is bounded (not the wedge's apex): p_max is a converging quantity */
  int (*bounded)(const ic_punch *pu);
  /* Shape, physical: height g(x) above the lowest point (m) and its slope g'(x). */
  double (*height)(const ic_punch *pu, double x);
  double (*slope)(const ic_punch *pu, double x);
  /* f(s) of LHS[p*](s) = lam f(s), for every real s (the gap check needs it outside
   * the contact), and an antiderivative of it (for schemes that collocate the
   * equation integrated once in s: the constant of integration is their unknown). */
  double (*rhs)(const ic_punch *pu, double s);
  double (*rhs_primitive)(const ic_punch *pu, double s);
  /* The full problem: lam as a function of rho = a0/a_ref, and dlam/drho. */
  double (*lam)(const ic_punch *pu, double rho);
  double (*dlam)(const ic_punch *pu, double rho);
  /* The plane-boundary law in plane strain (shear modulus mu, Poisson ratio nu):
   * the half-width a_ref of a load P (per unit length), the load of a half-width a,
   * the peak pressure for load P on half-width a, the pressure p(x) itself, and
   * in nondimensional form p*(s) and its maximum (where: *s_at).  The last four may be NULL
   * (no centred law, as for an asymmetric table): the ic_punch_ wrappers then answer NAN. */
  double (*width_from_load)(const ic_punch *pu, double mu, double nu, double P);
  double (*load_from_width)(const ic_punch *pu, double mu, double nu, double a);
  double (*peak_pressure)(const ic_punch *pu, double P, double a);
  double (*plane_pressure)(const ic_punch *pu, double P, double a, double x);
  double (*plane_pstar)(const ic_punch *pu, double s);
  double (*plane_pstar_max)(const ic_punch *pu, double *s_at);
  /* Not scale-free only: the constants of f at pu->rho (cached in the copy: the schemes
   * call rhs once per node), set by ic_punch_at. */
  void (*at)(ic_punch *pu);
} ic_punch_type;

/* A punch: its table and its parameters (named by type->param_names).  Small and
 * self-contained, so holders copy it (a level keeps its own copy). */
struct ic_punch {
  const ic_punch_type *type;
  double param[IC_PUNCH_MAX_PARAMS];
  /* Not scale-free punches: rho is measured in a_ref (m, the plane width of the load, or
   * load.a0 in the simplified problem, where rho = 1); rhs and rhs_primitive are f and F at
   * rho, or with drho = 1 their derivatives in rho.  cache: the type's constants at rho. */
  double a_ref, rho;
  int drho;
  double cache[4];
  const void *data; /* table: its samples (an mg_table the plan's cache owns) */
};

extern const ic_punch_type ic_punch_type_cylinder; /* g = x^2/(2R): Hertz */
extern const ic_punch_type ic_punch_type_power;    /* g = A |x|^k, k > 0 (1: the wedge) */
extern const ic_punch_type ic_punch_type_flat;     /* flat of half-width b, corners of radius R */
extern const ic_punch_type ic_punch_type_table;    /* g tabulated (x, g), symmetric about x = 0 */

/* The cylinder as the schemes and the nondimensional stages see it: its radius is
 * not needed there and is NAN, so a physical law asked of it answers NAN. */
const ic_punch *ic_punch_cylinder(void);
/* A cylinder of radius R (m), for the physical laws too. */
ic_punch ic_punch_cylinder_of_radius(double R);

/* g = coefficient |x|^exponent (exponent > 0; 1 is the wedge g = |x| cot(alpha); below 1 the
 * slope and the pressure are infinite at the apex, the pressure like |x|^(k-1)). */
ic_punch ic_punch_power(double coefficient, double exponent);
/* g = 0 on |x| <= b, (|x| - b)^2/(2R) beyond (Ciavarella, Hills & Monno 1998). */
ic_punch ic_punch_flat(double b, double R);
/* g from samples x (increasing): a cubic Hermite interpolant (Catmull-Rom slopes, so g' is
 * continuous, and odd for symmetric samples).  x, g must outlive the punch.  Returns 1 for
 * samples symmetric about x = 0 (g(-x) = g(x), ic_punch_type_table), 2 for others
 * (ic_punch_type_table_asym: symmetric = 0, for the asymmetric contact only; its centred
 * plane-boundary laws are NAN, its width measured by the centred plane load of (-a, a)). */
int ic_punch_table(const void *mg_table_samples, ic_punch *out);
extern const ic_punch_type ic_punch_type_table_asym;
/* The largest centred half-width the table covers (m); INFINITY for the other profiles. */
double ic_punch_range(const ic_punch *pu);
/* A table's first and last abscissa (1), or 0 for the other profiles. */
int ic_punch_table_span(const ic_punch *pu, double *x_first, double *x_last);

/* The width rho is measured in (m): the plan sets it once a_H (its plane width) is known.
 * NAN for a width the punch cannot be in incomplete contact at (flat: a_ref <= b). */
void ic_punch_set_reference(ic_punch *pu, double a_ref);
/* A copy evaluated at rho (f(s; rho a_ref)), or giving df/drho and dF/drho there. */
ic_punch ic_punch_at(const ic_punch *pu, double rho);
ic_punch ic_punch_at_drho(const ic_punch *pu, double rho);
int ic_punch_scale_free(const ic_punch *pu);
/* May the full problem's rho go there (flat: the contact stays wider than the flat)? */
int ic_punch_rho_ok(const ic_punch *pu, double rho);
/* The plane-boundary contact is a closed form reported without a solve (the cylinder: Hertz,
 * and Hertz shifted by R tilt when tilted); else it is solved like the layered one. */
int ic_punch_plane_closed_form(const ic_punch *pu);
/* lam = P_plane(rho a_ref)/P of the centred plane contact; NAN where the punch cannot be in
 * incomplete contact at rho (a flat narrower than its flat, a table beyond its range). */
double ic_punch_centred_lam(const ic_punch *pu, double rho);
/* The premise of a shallow punch on a half-space (a0 << R for the cylinder, a small slope at
 * the contact's ends (centre -+ a0) for the others): 1 if met, else 0 with the finding in why. */
int ic_punch_shallow(const ic_punch *pu, double R, double centre, double a0, char *why, size_t len);
/* f(s) = (2/pi) s, the cylinder's (or the power law's of exponent 2, the same equation). */
int ic_punch_rhs_linear(const ic_punch *pu);
/* The name of the plane-boundary reference in the reports: "Hertz" (the cylinder) or "plane". */
const char *ic_punch_plane_label(const ic_punch *pu);
int ic_punch_smooth(const ic_punch *pu);
int ic_punch_pressure_bounded(const ic_punch *pu);
/* An unbounded pressure's apex law |x|^(k-1): k, the power punch's exponent (1, the wedge's
 * log-singular apex, for the others). */
double ic_punch_apex_exponent(const ic_punch *pu);
/* The wedge's log-singular apex, p ~ C ln(1/|x|): C = E*_c cot(alpha)/pi (Pa) for the
 * half-plane compliance (1 - nu)/mu_c, on the plane boundary and on any two-parameter layer
 * alike (the Cauchy term alone is singular there); NAN for another punch. */
double ic_punch_apex_log_coefficient(const ic_punch *pu, double mu_c, double nu);
/* The type's breakpoints (0 and nothing written without any); s and order may be NULL when max
 * is 0. */
size_t ic_punch_breakpoints(const ic_punch *pu, double *s, double *order, size_t max);

double ic_punch_height(const ic_punch *pu, double x);
double ic_punch_slope(const ic_punch *pu, double x);
int ic_punch_symmetric(const ic_punch *pu);
double ic_punch_rhs(const ic_punch *pu, double s);
double ic_punch_rhs_primitive(const ic_punch *pu, double s);
double ic_punch_lam(const ic_punch *pu, double rho);
double ic_punch_dlam(const ic_punch *pu, double rho);
double ic_punch_width_from_load(const ic_punch *pu, double mu, double nu, double P);
double ic_punch_load_from_width(const ic_punch *pu, double mu, double nu, double a);
double ic_punch_peak_pressure(const ic_punch *pu, double P, double a);
double ic_punch_plane_pressure(const ic_punch *pu, double P, double a, double x);
double ic_punch_plane_pstar(const ic_punch *pu, double s);
double ic_punch_plane_pstar_max(const ic_punch *pu, double *s_at);

#endif
