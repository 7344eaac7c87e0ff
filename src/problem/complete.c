/* src/problem/complete.c — the complete contact (problem/kind.h): a flat with sharp corners
 * pressed over its whole width, a0 = b, solved by its own expansion (level/complete.c) at
 * the alpha0 and beta0 of a0 = b (the plan's, rho = 1); no scheme, no Newton: the width is
 * known, and the pressure is square-root singular at the corners (its edge coefficient). */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "problem/kind.h"
#include "util/util.h"

/* its own ceiling: the dense collocation costs m^2 quadratures and an m^3 solve */
#define COMPLETE_N_MAX 384

static void tolerance_missed(ic_result *r, size_t n_max) {
  size_t l = strlen(r->msg);
  double est = r->complete.have_estimate ? fmax(r->complete.est_edge, r->complete.est_centre) : NAN;
  snprintf(r->msg + l, sizeof r->msg - l,
           "%s; the edge coefficient of complete contact converges like n^-2 (impcontact(5), punch.R): "
           "solver.tol = %g is met at that n",
           n_max < r->plan->n_max ? "; n = 384 is the complete contact's ceiling whatever solver.n_max (its dense "
                                    "collocation costs n^2 quadratures)"
                                  : " (solver.n_max)",
           ic_tol_passing(est));
}

static int complete_solve(ic_result *r) {
  const ic_plan *p = r->plan;
  int two = p->model == IC_MODEL_TWO_PARAMETER;
  size_t n_max = p->n_max < COMPLETE_N_MAX ? p->n_max : COMPLETE_N_MAX;
  if (p->n_fixed > COMPLETE_N_MAX) {
    snprintf(r->msg, sizeof r->msg,
             "solver.n = %zu: the complete contact's expansion (a flat with sharp corners) goes up to n = %d",
             p->n_fixed, COMPLETE_N_MAX);
    return IC_EINVAL;
  }
  int st = ic_complete_solve(two ? p->alpha0 : 1.0, two ? p->beta0 : 0.0, p->n_fixed, n_max, p->tol,
                             &r->complete, r->msg, sizeof r->msg);
  if (st == IC_ETOL) tolerance_missed(r, n_max);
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

static int complete_finish(ic_result *r) {
  const ic_plan *p = r->plan;
  r->a_H = r->a0 = r->aH_load = r->a_plane = p->flat_b;
  r->P = r->P_H = p->P;
  r->p_max = r->p_H_max = r->p_plane_max = NAN; /* infinite at the corners: the edge coefficient */
  return IC_OK;
}

/* p = P/(pi sqrt(b^2 - x^2)), p* = 1/(pi sqrt(1 - s^2)) */
static double complete_plane_pressure(const ic_result *r, double s) {
  double ps = fabs(s) < 1.0 ? 1.0 / (M_PI * sqrt(1.0 - s * s)) : fabs(s) == 1.0 ? INFINITY : 0.0;
  return r->plan->physical ? ps * r->P / r->a0 : ps;
}

static const char *complete_method(const ic_result *r) {
  (void)r;
  return "complete";
}

static double complete_peak(const ic_result *r) { return r->complete.edge; }

const ic_problem_kind ic_kind_complete = {
    .name = "complete",
    .reports = IC_REPORTS_EDGE,
    .solve = complete_solve,
    .finish = complete_finish,
    .abscissa = ic_kind_centred_abscissa,
    .plane_pressure = complete_plane_pressure,
    .peak = complete_peak,
    .flat_layer = 0,
    .contact = "complete",
    .no_study = "a flat with sharp corners (punch.R = 0) is in complete contact, solved by its own "
                "expansion, not by the schemes this study compares: its estimate is in the report "
                "(edge coefficient like n^-2, centre pressure like n^-4)",
    .method = complete_method,
};
