/* src/pipeline/pipeline.c — executes a prepared plan: Hertz in closed form, or the discretised solve
 * by the plan's candidate schemes in turn; then the derived values and the checks.
 *
 * solver.method = auto: the candidates are the automatic schemes of the model in the
 * order of ic_schemes (the enriched scheme, then the plain spectral one).  One whose
 * applicable() judgement rejects the scene is passed over; one that fails to meet
 * solver.tol (extreme parameters, or a tolerance near rounding) hands over to the next.
 * A scheme the scene names runs whatever its judgement, with a warning where it
 * rejects the scene.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "adapt/ladder.h"
#include "util/util.h"

/* Plane boundary: closed form, no matrix, no Newton. */
static void closed_form(ic_result *r) {
  r->stages |= IC_STAGE_HERTZ;
  r->lam = 1.0;
  r->rho = 1.0;
  r->pstar_max = ic_punch_plane_pstar_max(&r->plan->punch, &r->s_max);
  r->have_estimate = 1;
  r->est_lam = r->est_a0 = r->est_pmax = 0.0;
}

/* A flat with sharp corners: complete contact over the flat (complete.c), at the alpha0 and
 * beta0 of a0 = b (the plan's, rho = 1); no scheme, no Newton: the width is known. */
static int solve_complete(ic_result *r) {
  const ic_plan *p = r->plan;
  int two = p->model == IC_MODEL_TWO_PARAMETER;
  /* its own ceiling: the dense collocation costs m^2 quadratures and an m^3 solve */
  size_t n_max = p->n_max < 384 ? p->n_max : 384;
  if (p->n_fixed > 384) {
    snprintf(r->msg, sizeof r->msg,
             "solver.n = %zu: the complete contact's expansion (a flat with sharp corners) goes up to n = 384",
             p->n_fixed);
    return IC_EINVAL;
  }
  int st = ic_complete_solve(two ? p->alpha0 : 1.0, two ? p->beta0 : 0.0, p->n_fixed, n_max, p->tol,
                             &r->complete, r->msg, sizeof r->msg);
  if (st == IC_ETOL) {
    size_t l = strlen(r->msg);
    double est = r->complete.have_estimate ? fmax(r->complete.est_edge, r->complete.est_centre) : NAN;
    snprintf(r->msg + l, sizeof r->msg - l,
             "%s; the edge coefficient of complete contact converges like n^-2 (impcontact(5), punch.R): "
             "solver.tol = %g is met at that n",
             n_max < p->n_max ? "; n = 384 is the complete contact's ceiling whatever solver.n_max (its dense "
                                "collocation costs n^2 quadratures)"
                              : " (solver.n_max)",
             ic_tol_passing(est));
  }
  if (st) {
    ic_complete_free(&r->complete);
    return st;
  }
  r->have_complete = 1;
  r->stages |= IC_STAGE_DISCRETISATION | IC_STAGE_LINEAR;
  r->n = r->complete.m;
  r->lam = 1.0;
  r->rho = 1.0;
  r->pstar_max = INFINITY; /* square-root singular corners */
  r->s_max = 1.0;
  r->have_estimate = r->complete.have_estimate;
  r->est_lam = r->est_a0 = 0.0; /* the width is the flat's, the load is given */
  r->est_pmax = NAN;
  return IC_OK;
}

/* Both candidates failed to meet the tolerance: the first one's account, which came
 * closer, with the fallback's. */
static void both_failed(ic_result *r, const char *first, const ic_disc_type *t, int st) {
  char second[sizeof r->msg];
  snprintf(second, sizeof second, "%s", r->msg);
  if (st == IC_ETOL && r->have_estimate)
    snprintf(r->msg, sizeof r->msg, "%.900s (the %s fallback: estimate %.3g at n = %zu)", first, t->name,
             fmax(r->est_lam, fmax(r->est_a0, r->est_pmax)), r->n);
  else
    snprintf(r->msg, sizeof r->msg, "%.600s (the %s fallback: %.300s)", first, t->name, second);
}

static int solve_discrete(ic_result *r) {
  const ic_plan *p = r->plan;
  int automatic = p->automatic, st = IC_OK, st_first = IC_OK;
  char first[sizeof r->msg] = "";
  for (size_t i = 0; i < p->ncandidates; i++) {
    const ic_disc_type *t = p->candidates[i];
    int last = i + 1 == p->ncandidates;
    char why[512];
    if (t->applicable && !t->applicable(&p->regime, why, sizeof why)) {
      if (automatic && !last) continue;
      if (!automatic) ic_result_warn(r, "%s", why);
    }
    if (st) { /* a fallback starts afresh */
      st_first = st;
      snprintf(first, sizeof first, "%s", r->msg);
      if (r->have_level) ic_level_free(&r->level);
      r->have_level = 0;
      r->have_estimate = 0;
      r->msg[0] = '\0';
    }
    r->scheme = t;
    st = ic_ladder_run(r, t);
    if (st && st_first == IC_ETOL && first[0]) both_failed(r, first, t, st);
    if (!st || last || !automatic || p->n_fixed || ic_status_is_input_error(st) || st == IC_ENOMEM) break;
  }
  return st;
}

/* a0, P, p_max in physical units, and the Hertz values beside them. */
static void finish_values(ic_result *r) {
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
  if (p->complete) {
    r->a_H = r->a0 = r->aH_load = r->a_plane = p->flat_b;
    r->P = r->P_H = p->P;
    r->p_max = r->p_H_max = r->p_plane_max = NAN; /* infinite at the corners: the edge coefficient */
    return;
  }
  if (p->physical) {
    r->a_H = p->a_H;
    r->a0 = r->rho * p->a_H;
    if (p->problem == IC_PROBLEM_FULL) {
      r->P = p->P;
      /* P_H is the plane-boundary (Hertz) load of the half-width a0 in both problems: the
       * paper's lam = P_H/P, so that P_over_PH is P/P_H (not the load of a_H, which is P) */
      r->P_H = r->no_lam ? NAN : r->lam * r->P;
    } else {
      /* a_H^2 = 2 P_H R (1-nu)/(pi mu) gives the Hertz load of the prescribed width */
      r->P_H = ic_punch_load_from_width(&p->punch, p->mu_c, p->nu, p->a_H);
      r->P = r->P_H / r->lam;
    }
    r->p_max = r->pstar_max * r->P / r->a0;
    /* Hertz for the same load P (its width is a_H only in the full problem) */
    r->aH_load = ic_punch_width_from_load(&p->punch, p->mu_c, p->nu, r->P);
    r->p_H_max = ic_punch_peak_pressure(&p->punch, r->P, r->aH_load);
    r->a_plane = r->aH_load, r->p_plane_max = r->p_H_max;
  }
}

static int finish(ic_result *r) {
  finish_values(r);
  if (r->asym && r->plan->physical) {
    int st = ic_asym_plane(r);
    if (st) return st;
    /* another punch than the cylinder: a_plane and p_plane_max are the tilted (or eccentric)
     * plane contact's, not the centred one's (the cylinder's are Hertz's, shifted) */
    if (!ic_punch_is_cylinder(&r->plan->punch)) { /* a_H and p_H_max stay the centred ones */
      r->a_plane = r->plane_known ? r->plane_a : NAN;
      r->p_plane_max = r->plane_known ? r->plane_pmax : NAN;
    }
  }
  if (r->have_level && !ic_punch_pressure_bounded(&r->plan->punch)) {
    r->est_pmax = INFINITY;
    const ic_punch *pu = &r->plan->punch;
    double k = pu->type == &ic_punch_type_power ? pu->param[1] : 1.0;
    if (k < 1)
      ic_result_warn(r, "the pressure of a power punch of exponent %g < 1 is singular at its apex like "
                        "|x|^(%g): p_max is the discretisation's at n = %zu (it grows with n), not a "
                        "converged value, and the sampled pressure oscillates about the exact one "
                        "within a0/2 of the apex (solver.tol judges lam and a0 only)", k, k - 1.0, r->n);
    else
      ic_result_warn(r, "the wedge's pressure is log-singular at its apex: p_max is the discretisation's "
                        "at n = %zu (it grows like log n), not a converged value",
                     r->n);
  }
  ic_findings f = {.n = 0};
  ic_checks_run(r, &f);
  r->stages |= IC_STAGE_CHECKS;
  for (size_t i = 0; i < f.n; i++) ic_result_warn(r, "%s", f.text[i]);
  double vals[] = {r->lam, r->rho, r->have_complete ? r->complete.edge : r->pstar_max, r->alpha0, r->beta0,
                   r->kappa};
  for (size_t i = 0; i < sizeof vals / sizeof *vals; i++)
    if (!isfinite(vals[i])) {
      snprintf(r->msg, sizeof r->msg, "a computed value is not finite (NaN or Inf)");
      return IC_ENONFINITE;
    }
  r->stages |= IC_STAGE_REPORT;
  return IC_OK;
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
  double x = r->asym ? r->centre + s * r->a0 : s * r->a0;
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
  int st = IC_OK;
  if (p->complete)
    st = solve_complete(r);
  else if (p->asym)
    st = ic_asym_solve(r);
  else if (p->model == IC_MODEL_HERTZ && ic_punch_is_cylinder(&p->punch))
    closed_form(r);
  else
    st = solve_discrete(r);
  if (st == IC_ETOL && !p->complete && !ic_punch_smooth(&p->punch)) {
    size_t l = strlen(r->msg);
    snprintf(r->msg + l, sizeof r->msg - l,
             "; the %s punch's right-hand side is not analytic, so the schemes converge only "
             "algebraically (impcontact(5), punch.profile)",
             p->punch.type->name);
  }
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
  if (!p->flat_layer || !p->physical || !p->averaging || p->problem != IC_PROBLEM_FULL || p->asym || p->complete)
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
