/* src/pipeline/pipeline.c — executes a prepared plan: the solve of the plan's problem kind
 * (problem/kind.h: centred, asymmetric or complete), which the pipeline does not name; then
 * the derived values, the checks and the moment width. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "problem/kind.h"
#include "util/util.h"

/* The layer's parameters at the solved a0 (the full problem's follow it), then the kind's
 * values in physical units, the warnings and the checks. */
static void layer_values(ic_result *r) {
  const ic_plan *p = r->plan;
  if (p->problem == IC_PROBLEM_FULL && p->model != IC_MODEL_HERTZ) {
    r->alpha0 = p->scaling.Ahat / r->rho;
    if (p->model == IC_MODEL_WINKLER)
      r->kappa = p->scaling.Chat / r->rho;
    else if (p->model == IC_MODEL_TWO_PARAMETER)
      r->beta0 = p->scaling.Chat * r->rho;
  } else {
    r->alpha0 = p->alpha0;
    r->beta0 = p->beta0;
    r->kappa = p->kappa;
  }
}

/* An apex where the pressure is not bounded.  The wedge's is log-singular with a known
 * coefficient: p_max is infinite, and the coefficient is reported in its place. */
static void unbounded_warning(ic_result *r) {
  const ic_plan *p = r->plan;
  r->est_pmax = INFINITY;
  double k = ic_punch_apex_exponent(&p->punch);
  if (p->model == IC_MODEL_WINKLER) {
    ic_result_warn(r, "on the Winkler layer the pressure at the punch's apex is bounded (p* ~ |s|^%g there), but "
                      "the winkler scheme's p_max converges only algebraically and is not held to solver.tol: it "
                      "is the discretisation's at n = %zu", k, r->n);
    return;
  }
  double C = ic_punch_apex_log_coefficient(&p->punch, p->mu_c, p->nu); /* NAN but for the wedge */
  if (!isnan(C)) {
    /* p* ~ (lam/pi) ln(1/|s|): the plane law's 1/pi times lam = P_plane(a0)/P */
    r->have_log = 1;
    r->pstar_log = r->lam / M_PI;
    r->p_log = C;
    r->pstar_max = r->p_max = INFINITY;
    ic_result_warn(r, "the wedge's pressure is log-singular at its apex, p ~ C ln(1/|x|) with C = E* cot(alpha)/pi "
                      "= %.6g Pa (p_log_coefficient): p_max is infinite", r->p_log);
    return;
  }
  if (k < 1)
    ic_result_warn(r, "the pressure of a power punch of exponent %g < 1 is singular at its apex like "
                      "|x|^(%g): p_max is the discretisation's at n = %zu (it grows with n), not a "
                      "converged value, and the sampled pressure oscillates about the exact one "
                      "within a0/2 of the apex (solver.tol judges lam and a0 only)", k, k - 1.0, r->n);
}

static int finish(ic_result *r) {
  layer_values(r);
  int st = r->kind->finish(r);
  if (st) return st;
  if (r->have_level && !r->plan->peak_bounded) unbounded_warning(r);
  ic_findings f = {.n = 0};
  ic_checks_run(r, &f);
  r->stages |= IC_STAGE_CHECKS;
  for (size_t i = 0; i < f.n; i++) ic_result_warn(r, "%s", f.text[i]);
  double vals[] = {r->lam, r->rho, r->have_log ? 0.0 : r->kind->peak(r), r->alpha0, r->beta0, r->kappa};
  for (size_t i = 0; i < sizeof vals / sizeof *vals; i++)
    if (!isfinite(vals[i])) {
      snprintf(r->msg, sizeof r->msg, "a computed value is not finite (NaN or Inf)");
      return IC_ENONFINITE;
    }
  r->stages |= IC_STAGE_REPORT;
  return IC_OK;
}

/* The kind of contact the plan's scene poses (the plan marks it: ic_plan.complete, .asym). */
const ic_problem_kind *ic_plan_kind(const ic_plan *p) {
  return p->complete ? &ic_kind_complete : p->asym ? &ic_kind_asymmetric : &ic_kind_centred;
}

static ic_result *result_new(const ic_hint *hint) {
  ic_result *r = calloc(1, sizeof *r);
  if (r && hint) r->hint = *hint;
  return r;
}

static int failed(ic_result *r, int st, double t0) {
  if (!r->msg[0]) snprintf(r->msg, sizeof r->msg, "%s", ic_strerror(st));
  r->status = st;
  r->time_s = ic_clock() - t0;
  return st;
}

/* a_moment = 2 sqrt(int x^2 p dx / P) of the model's pressure, the smooth measure of the
 * contact's width the explicit solution is compared by (Hertz: a_moment = a0).  With s =
 * sin(theta) the square-root ends of p* (and the inverse square roots of complete contact)
 * become smooth factors of cos(theta), so GSL's adaptive Gauss-Kronrod converges fast. */
static double moment_integrand(double th, void *data) {
  const ic_result *r = data;
  double s = sin(th), ps = 0.0;
  ic_result_pressure(r, s, &ps);
  double x = r->kind->abscissa(r, s);
  return x * x * ps * cos(th);
}

static void model_moment(ic_result *r) {
  if (!r->plan->physical || !(r->a0 > 0.0)) return;
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
  if (!w) return;
  gsl_function F = {moment_integrand, r};
  double v, err;
  ic_gsl_quiet();
  int st = gsl_integration_qag(&F, -M_PI / 2, M_PI / 2, 0.0, 1e-10, 200, GSL_INTEG_GAUSS21, w, &v, &err);
  gsl_integration_workspace_free(w);
  if ((st == GSL_SUCCESS || st == GSL_EROUND) && v >= 0.0) {
    r->a_moment = 2.0 * sqrt(v);
    r->have_a_moment = 1;
  }
}

int ic_plan_execute(const ic_plan *p, const ic_hint *hint, ic_result **out) {
  ic_result *r = *out = result_new(hint);
  if (!r) return IC_ENOMEM;
  double t0 = ic_clock();
  r->plan = ic_plan_ref(p);
  r->stages = IC_STAGE_SCENE | IC_STAGE_PARAMETERS | (p->averaging ? IC_STAGE_MICROGEOMETRY : 0);
  for (size_t i = 0; i < p->nwarnings; i++) ic_result_warn(r, "%s", p->warnings[i]);
  r->avg = p->avg;
  r->ell = p->ell;
  r->time_microgeometry_s = p->time_microgeometry_s;
  r->scheme = p->ncandidates ? p->candidates[0] : NULL;
  r->kind = ic_plan_kind(p);
  int st = r->kind->solve(r);
  if (!st) st = finish(r);
  if (st) return failed(r, st, t0);
  model_moment(r);
  r->time_s = ic_clock() - t0;
  return IC_OK;
}

/* The model's own baseline (output.flat_layer): the same scene with a flat boundary,
 * surface.amplitude = 0 (a table's profile as a sine of amplitude 0), over the same layer of
 * depth H with the same shape and decay.  Eq. (15) still gives t = mu H/6, k = (lambda +
 * 2 mu)/H for the linear decay there: much of a0/a_H can be the layer's, not the
 * undulations' (doc/theory.md, "What the undulations do").  The text report says so where
 * the undulations move a0 less than the layer does: a note, not a warning (no premise is
 * violated, and it holds for most scenes of the paper's model, the default one included). */
void ic_solve_flat_layer(const ic_scene *sc, ic_result *r) {
  const ic_plan *p = r->plan;
  if (!p->flat_layer || !p->physical || !p->averaging || p->problem != IC_PROBLEM_FULL || !r->kind->flat_layer)
    return;
  ic_scene *c = NULL;
  ic_result *f = NULL;
  if (ic_scene_clone(sc, &c)) return;
  int st = IC_OK;
  if (p->surface.profile == MG_PROFILE_TABLE) { /* a sine of amplitude 0 over the table's period */
    const mg_table *t = p->surface.profile_table;
    double l = p->surface.period > 0 ? p->surface.period : t && t->n ? t->x[t->n - 1] - t->x[0] : 0.0;
    char buf[32];
    snprintf(buf, sizeof buf, "%.17g", l);
    st = l > 0 ? ic_scene_set(c, "surface.profile", "sine") : IC_EINVAL;
    if (!st) st = ic_scene_set(c, "surface.period", buf);
  }
  if (!st) st = ic_scene_set(c, "surface.amplitude", "0");
  if (!st) st = ic_scene_set(c, "output.flat_layer", "no");
  if (!st) st = ic_solve_hinted(c, NULL, NULL, &f);
  if (!st && isfinite(f->a0)) {
    r->have_flat = 1;
    r->a0_flat = f->a0;
  }
  ic_result_free(f);
  ic_scene_free(c);
}

int ic_solve(const ic_scene *sc, ic_result **out) {
  int st = ic_solve_hinted(sc, NULL, NULL, out);
  if (!st && *out && (*out)->plan) {
    double t0 = ic_clock(), t = (*out)->time_s;
    ic_solve_flat_layer(sc, *out);
    (*out)->time_s = t + (ic_clock() - t0);
  }
  return st;
}

int ic_solve_hinted(const ic_scene *sc, const ic_hint *hint, ic_plan_cache *cache, ic_result **out) {
  double t0 = ic_clock();
  ic_plan *p;
  char msg[sizeof((ic_result *)0)->msg] = "";
  unsigned stages = 0;
  int st = ic_plan_prepare(sc, cache, 0, &p, &stages, msg, sizeof msg);
  if (st) {
    ic_result *r = *out = result_new(hint);
    if (!r) return IC_ENOMEM;
    r->stages = stages;
    snprintf(r->msg, sizeof r->msg, "%s", msg);
    return failed(r, st, t0);
  }
  st = ic_plan_execute(p, hint, out);
  ic_plan_unref(p); /* the result holds its own reference */
  if (*out) (*out)->time_s = ic_clock() - t0;
  return st;
}
