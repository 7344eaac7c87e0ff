/* src/problem/centred.c — the centred contact (problem/kind.h): Hertz in closed form, or the
 * plan's candidate schemes in turn, each on its ladder of levels (adapt/ladder.c).
 *
 * solver.method = auto: the candidates are the automatic schemes of the model, cheapest
 * first (plan.c).  One whose applicable() judgement rejects the scene is passed over; one
 * that fails to meet solver.tol (extreme parameters, or a tolerance near rounding) hands
 * over to the next.  A scheme the scene names runs whatever its judgement, with a warning
 * where it rejects the scene.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "adapt/ladder.h"
#include "problem/kind.h"

/* Plane boundary: closed form, no matrix, no Newton. */
static void closed_form(ic_result *r) {
  r->stages |= IC_STAGE_HERTZ;
  r->lam = 1.0;
  r->rho = 1.0;
  r->pstar_max = ic_punch_plane_pstar_max(&r->plan->punch, &r->s_max);
  r->have_estimate = 1;
  r->est_lam = r->est_a0 = r->est_pmax = 0.0;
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

void ic_kind_rough_remark(ic_result *r, int st) {
  if (st != IC_ETOL || ic_punch_smooth(&r->plan->punch)) return;
  size_t l = strlen(r->msg);
  snprintf(r->msg + l, sizeof r->msg - l,
           "; the %s punch's right-hand side is not analytic, so the schemes converge only "
           "algebraically (impcontact(5), punch.profile)",
           r->plan->punch.type->name);
}

static int centred_solve(ic_result *r) {
  const ic_plan *p = r->plan;
  if (p->model == IC_MODEL_HERTZ && ic_punch_plane_closed_form(&p->punch)) {
    closed_form(r);
    return IC_OK;
  }
  int st = solve_discrete(r);
  ic_kind_rough_remark(r, st);
  return st;
}

void ic_kind_centred_values(ic_result *r) {
  const ic_plan *p = r->plan;
  if (!p->physical) return;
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

static int centred_finish(ic_result *r) {
  ic_kind_centred_values(r);
  return IC_OK;
}

/* Hertz's elliptic law p_H_max sqrt(1 - (x/a_H)^2) over its own half-width for the load (the
 * punch's plane law for another punch), or its p*(s) in the nondimensional variables. */
double ic_kind_centred_plane_pressure(const ic_result *r, double s) {
  const ic_punch *pu = &r->plan->punch;
  if (r->plan->physical) return ic_punch_plane_pressure(pu, r->P, r->aH_load, s * r->a0);
  return ic_punch_plane_pstar(pu, s);
}

static const char *centred_method(const ic_result *r) {
  if (!r->scheme) return "";
  return r->plan->model == IC_MODEL_HERTZ && ic_punch_plane_closed_form(&r->plan->punch) ? "closed-form"
                                                                                         : r->scheme->name;
}

double ic_kind_centred_peak(const ic_result *r) { return r->pstar_max; }

static double centred_pstar(const ic_result *r, double s) {
  if (fabs(s) >= 1.0) return 0.0;
  return r->have_level ? ic_level_pressure(&r->level, s) : ic_punch_plane_pstar(&r->plan->punch, s);
}
static void centred_pstar_many(const ic_result *r, const double *s, double *p, size_t count) {
  ic_level_pressure_many(&r->level, s, p, count);
}
/* the level's punch: a punch that is not scale-free follows rho there */
static double centred_gap_rhs(const ic_result *r, double s) { return r->lam * ic_punch_rhs(&r->level.d.punch, s); }
static size_t centred_modes(const ic_result *r) { return r->level.d.n; }
static int centred_mirrored(const ic_result *r) { return r->level.d.type->even; }

double ic_kind_centred_abscissa(const ic_result *r, double s) {
  return r->plan->physical ? s * r->a0 : s;
}

const ic_problem_kind ic_kind_centred = {
    .name = "centred",
    .reports = IC_REPORTS_PEAK,
    .solve = centred_solve,
    .finish = centred_finish,
    .abscissa = ic_kind_centred_abscissa,
    .plane_pressure = ic_kind_centred_plane_pressure,
    .pstar = centred_pstar,
    .pstar_many = centred_pstar_many,
    .gap_rhs = centred_gap_rhs,
    .modes = centred_modes,
    .mirrored = centred_mirrored,
    .method = centred_method,
    .peak = ic_kind_centred_peak,
    .flat_layer = 1,
};
