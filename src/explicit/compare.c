/* src/explicit/compare.c — ic_explicit_compare: the model beside the explicit solution, the
 * layer depth at which the model's a_moment matches, and the load curve. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "impcontact.h"
#include "util/util.h"
#include "explicit/explicit_object.h"

/* The model's a_moment for the scene with one key changed (NAN where it has no answer). */
static double model_moment_with(const ic_scene *sc, const char *key, double value, double *a0, double *pmax) {
  ic_scene *c = NULL;
  if (ic_scene_clone(sc, &c)) return NAN;
  char buf[40];
  snprintf(buf, sizeof buf, "%.17g", value);
  ic_result *r = NULL;
  double m = NAN;
  if (ic_scene_set(c, key, buf) == IC_OK && ic_scene_set(c, "output.flat_layer", "no") == IC_OK &&
      ic_solve(c, &r) == IC_OK) {
    if (ic_result_get(r, "a_moment", &m)) m = NAN;
    if (a0 && ic_result_get(r, "a0", a0)) *a0 = NAN;
    if (pmax && ic_result_get(r, "p_max", pmax)) *pmax = NAN;
  }
  ic_result_free(r);
  ic_scene_free(c);
  return m;
}

typedef struct {
  const ic_scene *sc;
  double target;
} match_ctx;

static double match_f(double logH, void *data) {
  const match_ctx *m = data;
  return model_moment_with(m->sc, "surface.H", exp(logH), NULL, NULL) - m->target;
}

/* H_match: a root of a_moment_model(H) - a_moment_explicit on log H, bracketed on a grid of
 * 13 depths from just above the profile's depth (the premise H > max h0) to 100 times the
 * scene's H, then Brent (gsl_root_fsolver_brent) to 1e-6 in H. */
static void find_match(const ic_scene *sc, ic_explicit *e, double H) {
  double lo = e->hmax > 0.0 ? e->hmax * 1.001 : 1e-3 * H, hi = 100.0 * H;
  e->H_lo = lo, e->H_hi = hi;
  match_ctx m = {sc, e->q[0].v[XQ_MOMENT]};
  enum { NG = 13 };
  double xs[NG], fs[NG];
  for (int i = 0; i < NG; i++) {
    xs[i] = log(lo) + (log(hi) - log(lo)) * i / (NG - 1);
    fs[i] = match_f(xs[i], &m);
  }
  for (int i = 0; i + 1 < NG; i++) {
    if (!isfinite(fs[i]) || !isfinite(fs[i + 1]) || (fs[i] > 0) == (fs[i + 1] > 0)) continue;
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!s) return;
    gsl_function F = {match_f, &m};
    ic_gsl_quiet();
    if (gsl_root_fsolver_set(s, &F, xs[i], xs[i + 1]) == GSL_SUCCESS) {
      for (int it = 0; it < 60; it++) {
        if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS) break;
        double a = gsl_root_fsolver_x_lower(s), b = gsl_root_fsolver_x_upper(s);
        if (gsl_root_test_interval(a, b, 1e-7, 0.0) == GSL_SUCCESS) {
          e->H_match = exp(gsl_root_fsolver_root(s));
          e->have_match = 1;
          break;
        }
      }
    }
    gsl_root_fsolver_free(s);
    return;
  }
}

int ic_explicit_compare(const ic_scene *sc, const ic_result *model, ic_explicit *e) {
  if (!e || !sc || !model) return IC_EINVAL;
  if (e->status) return e->status;
  double H = NAN;
  if (ic_result_get(model, "a_moment", &e->model_a_moment) == IC_OK) e->have_model = 1;
  const ic_plan *pl = model->plan;
  if (pl) H = pl->surface.H;
  if (isfinite(H) && H > 0.0) find_match(sc, e, H);
  size_t nc = ic_scene_user_set(sc, IC_K_EXPLICIT_LOAD_CURVE) ? (size_t)ic_scene_num(sc, IC_K_EXPLICIT_LOAD_CURVE) : 4;
  free(e->curve);
  e->curve = NULL;
  e->ncurve = 0;
  if (!nc) return IC_OK;
  if (!(e->curve = malloc(nc * XC_N * sizeof *e->curve))) return IC_ENOMEM;
  for (size_t k = 0; k < nc; k++) {
    double *row = e->curve + k * XC_N;
    double P = e->P / pow(2.0, (double)(nc - 1 - k));
    row[XC_P] = P;
    if (k + 1 == nc) { /* the scene's own load: the solves at hand */
      row[XC_A0] = e->q[0].v[XQ_A0], row[XC_MOMENT] = e->q[0].v[XQ_MOMENT];
      row[XC_PPERIOD] = e->q[0].v[XQ_PPERIOD];
      row[XC_MOMENT_MODEL] = e->model_a_moment;
      if (ic_result_get(model, "a0", &row[XC_A0_MODEL])) row[XC_A0_MODEL] = NAN;
      if (ic_result_get(model, "p_max", &row[XC_PMAX_MODEL])) row[XC_PMAX_MODEL] = NAN;
      continue;
    }
    row[XC_MOMENT_MODEL] = model_moment_with(sc, "load.P", P, &row[XC_A0_MODEL], &row[XC_PMAX_MODEL]);
    ic_scene *c = NULL;
    ic_explicit *x = NULL;
    char buf[40];
    snprintf(buf, sizeof buf, "%.17g", P);
    row[XC_A0] = row[XC_MOMENT] = row[XC_PPERIOD] = NAN;
    if (!ic_scene_clone(sc, &c) && !ic_scene_set(c, "load.P", buf) && !ic_explicit_solve(c, &x)) {
      row[XC_A0] = x->q[0].v[XQ_A0], row[XC_MOMENT] = x->q[0].v[XQ_MOMENT];
      row[XC_PPERIOD] = x->q[0].v[XQ_PPERIOD];
    }
    ic_explicit_free(x);
    ic_scene_free(c);
  }
  e->ncurve = nc;
  return IC_OK;
}
