/* src/punch.h — the punch: its shape, the right-hand side it gives the contact equation, and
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
 * Only the cylinder exists so far (ic_punch_cylinder).  What the table is shaped for (MATH §7):
 * power-law punches (scale-free, lam = rho^k, a table of their own), flat punches with rounded
 * corners (not scale-free: f would depend on a0/b, which the schemes' constant lam column does
 * not carry yet), and tilted or asymmetric punches (symmetric = 0: the centre c becomes an
 * unknown fixed by the second end condition; no scheme solves for it yet, so ic_disc_init
 * refuses them).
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
   * in nondimensional form p*(s) and its maximum (where: *s_at). */
  double (*width_from_load)(const ic_punch *pu, double mu, double nu, double P);
  double (*load_from_width)(const ic_punch *pu, double mu, double nu, double a);
  double (*peak_pressure)(const ic_punch *pu, double P, double a);
  double (*plane_pressure)(const ic_punch *pu, double P, double a, double x);
  double (*plane_pstar)(const ic_punch *pu, double s);
  double (*plane_pstar_max)(const ic_punch *pu, double *s_at);
} ic_punch_type;

/* A punch: its table and its parameters (named by type->param_names).  Small and
 * self-contained, so holders copy it (a level keeps its own copy). */
struct ic_punch {
  const ic_punch_type *type;
  double param[IC_PUNCH_MAX_PARAMS];
};

extern const ic_punch_type ic_punch_type_cylinder; /* g = x^2/(2R): Hertz */

/* The cylinder as the schemes and the nondimensional stages see it: its radius is
 * not needed there and is NAN, so a physical law asked of it answers NAN. */
const ic_punch *ic_punch_cylinder(void);
/* A cylinder of radius R (m), for the physical laws too. */
ic_punch ic_punch_cylinder_of_radius(double R);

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
