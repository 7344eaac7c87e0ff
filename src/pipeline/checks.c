/* src/pipeline/checks.c — after every solve: are the contact assumptions and the model's premises met?
 *
 * Violations become findings, which the pipeline turns into warnings (in "warnings" and
 * on stderr), never silence:
 *  - p* >= 0 inside the contact (a tensile contact pressure means the
 *    assumed contact region is wrong);
 *  - no interpenetration just outside it: with -u2'(x) the operator of the
 *    integral equation (doc/theory.md §2), the gap between punch and surface obeys
 *      gap'(s) = lam f(s) - LHS[p*](s),  gap(+-1) = 0,  f the punch's (src/punch/punch.h),
 *    and must stay >= 0 on 1 < |s| <= 2, both sides (in the units of eq. (23));
 *  - the averaged model's premises: the period l small against a0 and H;
 *  - the premises of linear elasticity on a half-space, in physical scenes:
 *    a modulus and a load within reach of real solids (these need no solve,
 *    and ic_scene_premises reports them before it), a contact half-width
 *    small against the radius, a peak pressure small against the modulus.
 */
#include "config.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_integration.h>

#include "result/kind.h"
#include "result/result.h"

enum { GAP_THETA = 256, GAP_PANELS = 20, GAP_GL = 4 }; /* 256: a table GSL has precomputed */

typedef struct {
  const ic_result *r;
  double alpha, side;
} kernel_ctx;

/* p*(e) exp(-(1 - side e)/alpha0) in e = cos(th): the kernel term beyond the edge
 * s = side (+1 or -1), referred to that edge. */
static double edge_weight(double th, void *data) {
  const kernel_ctx *k = data;
  double e = cos(th);
  return k->r->kind->pstar(k->r, e) * exp(-(1.0 - k->side * e) / k->alpha) * sin(th);
}

/* What the gap on one side needs of the solution: p* sin(th) w_q / pi at Gauss
 * nodes e_q = cos(th_q) (for the Cauchy term), the layer's coefficient and
 * alpha0 (coef = 0 without the exponential kernel), and the kind's lam f. */
typedef struct {
  const ic_result *r;
  const double *e, *w;
  double coef, alpha;
} gap_ctx;

/* Smallest gap beyond the edge s = side on 1 < |s| <= 2, relative to its largest
 * magnitude there (*rel; *s_at where); 0 on success.  With u = side s > 1 the
 * gap is int_1^u D, D(u) = side (lam f(side u) - Cauchy(side u)) minus the
 * layer's term side beta0 int p* sgn(s-e) e^(-|s-e|/alpha0) de, which outside
 * the contact is beta0 C e^(-(u-1)/alpha0), C = int p* e^(-(1 - side e)/alpha0). */
static int gap_side(const gap_ctx *g, double side, gsl_integration_workspace *ws,
                    const gsl_integration_glfixed_table *g4, double *rel, double *s_at) {
  double C = 0.0;
  if (g->coef != 0.0 && g->alpha > 0) {
    kernel_ctx kc = {g->r, g->alpha, side};
    gsl_function F = {edge_weight, &kc};
    double err;
    if (gsl_integration_qag(&F, 0.0, M_PI, 1e-12, 1e-8, 200, GSL_INTEG_GAUSS21, ws, &C, &err))
      return 1;
  }
  double gap = 0.0, gmax = 0.0, gmin = 0.0, umin = 0.0;
  for (int k = 0; k < GAP_PANELS; k++) {
    double a = 1.0 + (double)k / GAP_PANELS, b = a + 1.0 / GAP_PANELS;
    double u[GAP_GL], wt[GAP_GL], t[GAP_GL], cauchy[GAP_GL] = {0}; /* (1/pi) int p*(e)/(t-e) de, |t| > 1 */
    for (size_t q = 0; q < GAP_GL; q++) {
      gsl_integration_glfixed_point(a, b, q, &u[q], &wt[q], g4);
      t[q] = side * u[q];
    }
    /* the panel's nodes side by side: independent sums, which the compiler can vectorise */
    for (size_t i = 0; i < GAP_THETA; i++)
      for (size_t q = 0; q < GAP_GL; q++) cauchy[q] += g->w[i] / (t[q] - g->e[i]);
    for (size_t q = 0; q < GAP_GL; q++) {
      double D = side * (g->r->kind->gap_rhs(g->r, t[q]) - cauchy[q]) -
                 g->coef * C * exp(-(u[q] - 1.0) / g->alpha);
      gap += wt[q] * D;
    }
    if (fabs(gap) > gmax) gmax = fabs(gap);
    if (gap < gmin) gmin = gap, umin = b;
  }
  *rel = gmax > 0 ? gmin / gmax : 0.0;
  *s_at = side * umin;
  return 0;
}

/* Smallest gap on 1 < |s| <= 2, relative to its largest magnitude on that side;
 * +1 if none computed.  With -u2'(x) the operator of the integral equation
 * (doc/theory.md §2), the gap between punch and surface obeys
 * gap'(s) = lam f(s) - LHS[p*](s), gap(+-1) = 0. */
static double gap_min(const ic_result *r, double *s_at) {
  const ic_plan *p = r->plan;
  gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc(GAP_THETA);
  gsl_integration_glfixed_table *g4 = gsl_integration_glfixed_table_alloc(GAP_GL);
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(200);
  double *e = malloc(GAP_THETA * sizeof(double)), *w = malloc(GAP_THETA * sizeof(double));
  double result = 1.0;
  if (!gl || !g4 || !ws || !e || !w) goto done;
  /* p* sin(th) at Gauss nodes in th, once for both sides */
  for (size_t q = 0; q < GAP_THETA; q++) {
    double x, wq;
    gsl_integration_glfixed_point(0.0, M_PI, q, &x, &wq, gl);
    e[q] = cos(x);
    w[q] = wq * sin(x) / M_PI;
  }
  double pq[GAP_THETA];
  r->kind->pstar_many(r, e, pq, GAP_THETA);
  for (size_t q = 0; q < GAP_THETA; q++) w[q] *= pq[q];
  int two = p->model == IC_MODEL_TWO_PARAMETER;
  gap_ctx g = {r, e, w, two ? r->beta0 : 0.0, r->alpha0};
  double right, left = INFINITY, s_right, s_left = 0.0;
  /* A scheme whose p* is even by construction has the side s < -1 as the mirror image of
   * s > 1 (up to rounding), which it reports, as it did before the left side was checked
   * too: only a basis that can lean needs the left side computed. */
  int mirrored = r->kind->mirrored(r);
  if (gap_side(&g, +1.0, ws, g4, &right, &s_right) || (!mirrored && gap_side(&g, -1.0, ws, g4, &left, &s_left)))
    goto done;
  int use_left = left < right - 1e-9;
  result = use_left ? left : right;
  *s_at = use_left ? s_left : s_right;
done:
  if (gl) gsl_integration_glfixed_table_free(gl);
  if (g4) gsl_integration_glfixed_table_free(g4);
  if (ws) gsl_integration_workspace_free(ws);
  free(e), free(w);
  return result;
}

/* Physical plausibility.  The moduli of solids run from soft rubber (about
 * 1e6 Pa) to diamond (1.2e12 Pa): a decade of slack either side still
 * catches the usual slip, a modulus typed in GPa or MPa into a key in Pa
 * (E = 70 for aluminium), which moves it nine or six decades. */
#define PREMISE_E_MIN 1e5
#define PREMISE_E_MAX 1e13
/* A continuum contact narrower than a nanometre is a few atoms wide. */
#define PREMISE_A_MIN 1e-9

static void find(ic_findings *f, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
static void find(ic_findings *f, const char *fmt, ...) {
  if (f->n >= IC_MAX_WARNINGS) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(f->text[f->n++], sizeof f->text[0], fmt, ap);
  va_end(ap);
}

void ic_plan_premises(const ic_plan *p, ic_findings *f) {
  if (!p->physical) return;
  int e_ok = p->E >= PREMISE_E_MIN && p->E <= PREMISE_E_MAX;
  if (p->E < PREMISE_E_MIN) {
    char guess[200] = "";
    double g = p->E * 1e9, m = p->E * 1e6;
    int gi = g >= PREMISE_E_MIN && g <= PREMISE_E_MAX, mi = m >= PREMISE_E_MIN && m <= PREMISE_E_MAX;
    if (gi && mi)
      snprintf(guess, sizeof guess, ": did you mean %g GPa (%g Pa) or %g MPa (%g Pa)?", p->E, g, p->E, m);
    else if (gi || mi)
      snprintf(guess, sizeof guess, ": did you mean %g %s (%g Pa)?", p->E, gi ? "GPa" : "MPa", gi ? g : m);
    find(f, "the elastic modulus E = %g Pa is many orders of magnitude below that of any solid "
             "(soft rubber about 1e6 Pa, steel 2.1e11 Pa)%s material.E and material.mu are in Pa",
             p->E, guess[0] ? guess : ":");
  } else if (p->E > PREMISE_E_MAX) {
    find(f, "the elastic modulus E = %g Pa is orders of magnitude above that of any solid (diamond "
             "about 1.2e12 Pa): material.E and material.mu are in Pa",
             p->E);
  }
  /* A load beyond E R: the Hertz contact would be wider than the cylinder
   * (a_H/R = sqrt(4 (1 - nu^2) P/(pi E R))) and its peak pressure half of E;
   * no solid carries that elastically.  Judged only against a plausible E,
   * or an E typed in the wrong unit would be blamed on the load. */
  if (e_ok && p->problem == IC_PROBLEM_FULL && p->P > p->E * p->R) {
    double pH = ic_punch_peak_pressure(&p->punch, p->P, p->a_H);
    find(f, "the load P = %g N/m is %.3g times E R = %g N/m, beyond what any solid carries "
             "elastically (the Hertz contact would be %.3g R wide, its peak pressure %.3g E): check "
             "load.P, a force per metre of the cylinder's length",
             p->P, p->P / (p->E * p->R), p->E * p->R, 2.0 * p->a_H / p->R, pH / p->E);
  }
  if (e_ok && p->a_H > 0 && p->a_H < PREMISE_A_MIN) {
    if (p->problem == IC_PROBLEM_FULL)
      find(f,   "the load P = %g N/m gives a Hertz half-width a_H = %.3g m, below atomic dimensions "
               "(1 nm), where a continuum model does not apply: check load.P (N/m) and punch.R (m)",
               p->P, p->a_H);
    else
      find(f,   "the contact half-width load.a0 = %g m is below atomic dimensions (1 nm), where a "
               "continuum model does not apply: load.a0 is in m",
               p->a_H);
  }
}

size_t ic_scene_premises(const ic_scene *sc, void (*fn)(const char *warning, void *data), void *data) {
  ic_plan *p;
  char msg[1024];
  if (ic_plan_prepare(sc, NULL, 1, &p, NULL, msg, sizeof msg) != IC_OK)
    return 0; /* ic_solve reports the scene's error */
  ic_findings f = {.n = 0};
  ic_plan_premises(p, &f);
  ic_plan_unref(p);
  for (size_t i = 0; i < f.n; i++)
    if (fn) fn(f.text[i], data);
  return f.n;
}

/* Is the pressure of the final level compressive, and the gap outside the contact open? */
static void contact_checks(const ic_result *r, ic_findings *f) {
  /* Equal steps in the angle of s = cos(angle), 8 per mode of the level's
   * expansion (between 200 and 999): they resolve its finest features,
   * which crowd towards the edges as the Chebyshev nodes do. */
  enum { SIGN_MAX = 999 };
  size_t ns = 8 * r->kind->modes(r) + 1;
  ns = ns < 200 ? 200 : ns > SIGN_MAX ? SIGN_MAX : ns;
  double worst = 0.0, s_at = 0.0, ss[SIGN_MAX], ps[SIGN_MAX];
  for (size_t i = 0; i < ns; i++) ss[i] = cos(M_PI * (double)(i + 1) / (double)(ns + 1));
  r->kind->pstar_many(r, ss, ps, ns);
  for (size_t i = 0; i < ns; i++)
    if (ps[i] < worst) worst = ps[i], s_at = ss[i];
  if (worst < -10.0 * fmax(r->est_pmax, 1e-12) * r->pstar_max)
    find(f, "contact pressure is negative inside the contact (p* = %.3g at s = %.3f): "
                      "the contact assumption fails for these parameters",
                   worst, s_at);
  double sg = 0.0;
  double gm = gap_min(r, &sg);
  if (gm < -1e-6)
    find(f, "the surface penetrates the punch just outside the contact (gap %.3g of its "
                      "range at s = %.2f): the contact width is not consistent",
                   gm, sg);
}

void ic_checks_run(const ic_result *r, ic_findings *f) {
  const ic_plan *p = r->plan;
  if (r->have_level) contact_checks(r, f);
  if (p->averaging) {
    const mg_table *pt = p->surface.profile_table;
    double l = p->surface.period > 0 ? p->surface.period : pt && pt->n ? pt->x[pt->n - 1] - pt->x[0] : 0.0;
    if (l > 0 && p->physical && l > r->a0 / 5.0)
      find(f, "period l = %g m is not small against the contact half-width a0 = %g m "
                        "(l > a0/5): the averaged model's premise l << a0 is violated",
                     l, r->a0);
    if (l > 0 && l > p->surface.H / 5.0)
      find(f, "period l = %g m is not small against the layer depth H = %g m (l > H/5): "
                        "the averaged model's premise l << H is violated",
                     l, p->surface.H);
  }
  if (p->physical) {
    ic_plan_premises(p, f);
    char why[sizeof f->text[0]];
    if (!ic_punch_shallow(&p->punch, p->R, r->centre, r->a0, why, sizeof why))
      find(f, "%s", why);
    /* Linear elasticity is first order in the strain, of order p/E: at 1 %
     * the neglected terms are as large as the model's other simplifications,
     * and metals have yielded long before (yield strains 0.1 to 1 %). */
    if (r->p_max > p->E / 100.0)
      find(f, "the peak pressure p_max = %.3g Pa is not small against the modulus E = %.3g Pa "
                        "(p_max > E/100): strains of order p_max/E beyond 1 %% leave linear "
                        "elasticity, and most solids yield well before",
                     r->p_max, p->E);
  }
}
