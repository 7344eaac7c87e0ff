/* src/problem/complete.c — the complete contact (problem/kind.h): a flat with sharp corners
 * pressed over its whole width, a0 = b, solved by its own expansion (level/complete.c) at
 * the alpha0 and beta0 of a0 = b (the plan's, rho = 1); no scheme, no Newton: the width is
 * known, and the pressure is square-root singular at the corners (its edge coefficient). */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "adapt/climb.h"
#include "adapt/estimate.h"
#include "problem/kind.h"
#include "util/util.h"

/* its own ceiling: the dense collocation costs m^2 quadratures and an m^3 solve */
#define COMPLETE_N_MAX 384

/* The climb (adapt/climb.h) over m = 8, 12, 16, 24, 36, ...: the levels' coefficients, and
 * the last three values of the edge coefficient and the centre pressure. */
typedef struct {
  double alpha0, beta0;
  size_t n_fixed, n_max;
  double edge[3], centre[3];
  ic_complete *out;
  char *msg;
  size_t len;
} complete_climb;

static size_t next_m(void *ctx, size_t m) {
  const complete_climb *cl = ctx;
  size_t next = m < 16 ? m + 4 : m + m / 2;
  return cl->n_fixed || next > cl->n_max ? 0 : next;
}

static int level_m(void *ctx, size_t m) {
  complete_climb *cl = ctx;
  double *c = malloc(m * sizeof *c);
  if (!c) return IC_ENOMEM;
  int st = ic_complete_coefficients(cl->alpha0, cl->beta0, m, c);
  if (st) {
    free(c);
    snprintf(cl->msg, cl->len, "complete contact: the collocation system at n = %zu %s", m,
             st == IC_ESING ? "is singular" : "could not be assembled (the layer's integrals did not converge)");
    return st;
  }
  free(cl->out->c);
  cl->out->c = c;
  cl->out->m = m;
  cl->edge[0] = cl->edge[1], cl->edge[1] = cl->edge[2], cl->edge[2] = ic_complete_edge(c, m);
  cl->centre[0] = cl->centre[1], cl->centre[1] = cl->centre[2], cl->centre[2] = ic_complete_pstar(c, m, 0.0);
  return IC_OK;
}

/* From the third level on: both values' ratio estimates, with a floor at rounding (the
 * quadrature's 1e-12 relative and the solve's growth, 1e-13 sqrt(m)). */
static double estimate_m(void *ctx, size_t k) {
  complete_climb *cl = ctx;
  ic_complete *out = cl->out;
  if (k < 3 || cl->n_fixed) return INFINITY;
  double floor = 1e-13 * sqrt((double)out->m);
  out->est_edge = ic_estimate_ratio3(cl->edge[0], cl->edge[1], cl->edge[2], floor);
  out->est_centre = ic_estimate_ratio3(cl->centre[0], cl->centre[1], cl->centre[2], floor);
  out->have_estimate = 1;
  return fmax(out->est_edge, out->est_centre);
}

int ic_complete_solve(double alpha0, double beta0, size_t n_fixed, size_t n_max, double tol,
                      ic_complete *out, char *msg, size_t len) {
  memset(out, 0, sizeof *out);
  if (beta0 == 0.0 || alpha0 == 0.0 || n_fixed == 1) {
    /* the plane boundary (or the layer's term vanishing): c_0 = 1/pi exactly */
    size_t m = n_fixed ? n_fixed : 1;
    if (!(out->c = calloc(m, sizeof *out->c))) return IC_ENOMEM;
    out->c[0] = 1.0 / M_PI;
    out->m = m;
    out->edge = 1.0 / M_PI;
    out->centre = 1.0 / M_PI;
    out->est_edge = out->est_centre = 0.0;
    out->have_estimate = 1;
    return IC_OK;
  }
  complete_climb cl = {alpha0, beta0, n_fixed, n_max, {0}, {0}, out, msg, len};
  static const ic_climb climb = {level_m, estimate_m, next_m, 3};
  int st = ic_climb_run(&climb, &cl, n_fixed ? n_fixed : 8, tol, !n_fixed);
  if (st == IC_ETOL)
    snprintf(msg, len,
             "complete contact: the tolerance %g is not met by n = %zu, the last level within n = %zu "
             "(estimate %.3g)",
             tol, out->m, n_max, out->have_estimate ? fmax(out->est_edge, out->est_centre) : NAN);
  out->edge = cl.edge[2];
  out->centre = cl.centre[2];
  return st;
}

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

static double complete_pstar(const ic_result *r, double s) {
  return ic_complete_pstar(r->complete.c, r->complete.m, s);
}

static double complete_peak(const ic_result *r) { return r->complete.edge; }

const ic_problem_kind ic_kind_complete = {
    .name = "complete",
    .reports = IC_REPORTS_EDGE,
    .solve = complete_solve,
    .finish = complete_finish,
    .abscissa = ic_kind_centred_abscissa,
    .plane_pressure = complete_plane_pressure,
    .pstar = complete_pstar, /* no level: the checks of a discretised solution do not run */
    .peak = complete_peak,
    .flat_layer = 0,
    .contact = "complete",
    .no_study = "a flat with sharp corners (punch.R = 0) is in complete contact, solved by its own "
                "expansion, not by the schemes this study compares: its estimate is in the report "
                "(edge coefficient like n^-2, centre pressure like n^-4)",
    .method = complete_method,
};
