/* src/result.h — the plan a scene makes (which stages run) and the result of executing it.
 *
 * FFTW's idea: reading a scene decides once what work it needs (closed-form
 * Hertz or a discretised solve; averaging or given t and k; linear solve or
 * Newton); executing the plan does only that work.
 */
#ifndef IC_RESULT_H
#define IC_RESULT_H

#include <stddef.h>

#include "impcontact.h"
#include "microgeometry.h"
#include "scene.h"
#include "solver.h"

enum { IC_PROBLEM_SIMPLIFIED = 0, IC_PROBLEM_FULL };
enum { IC_MODEL_HERTZ = 0, IC_MODEL_TWO_PARAMETER, IC_MODEL_WINKLER };

/* Stages, in pipeline order; "stages" in the output lists those that ran. */
enum {
  IC_STAGE_SCENE = 1 << 0,
  IC_STAGE_MICROGEOMETRY = 1 << 1,
  IC_STAGE_PARAMETERS = 1 << 2,
  IC_STAGE_HERTZ = 1 << 3,
  IC_STAGE_DISCRETISATION = 1 << 4,
  IC_STAGE_LINEAR = 1 << 5,
  IC_STAGE_NEWTON = 1 << 6,
  IC_STAGE_BRACKET = 1 << 7,
  IC_STAGE_CHECKS = 1 << 8,
  IC_STAGE_REPORT = 1 << 9
};

typedef struct {
  int problem, model, physical;
  int averaging; /* run the microgeometry stage */
  mg_surface surface;
  mg_table profile_table, shape_table;
  double E, nu, mu, lambda, R, a0_given, P;
  double t, k;
  double alpha0, beta0, kappa; /* simplified problem */
  ic_scaling scaling;          /* full problem */
  double a_H;
  int method;
  const ic_disc_type *disc;
  size_t n_fixed, n_max;
  double tol;
  int bracket;
  int pressure;
  size_t points;
} ic_plan;

/* Warm start for a solve (sweeps: from the neighbouring point).  It may save work, never
 * change the answer beyond its estimate: the scheme is chosen for the point itself, and
 * the ladder starting at n still checks the estimate and the resolution floor there. */
typedef struct {
  double rho; /* start for a0/a_H (full problem); 0: the Hertz width */
  size_t n;   /* first resolution of the automatic ladder; 0: the method's smallest */
  const ic_disc_type *disc; /* the scheme n belongs to (solver.method = auto starts with it) */
} ic_hint;

#define IC_MAX_WARNINGS 16

struct ic_result {
  int status;
  char msg[1024];
  ic_plan plan;
  unsigned stages;
  mg_averages avg;
  double ell;
  double alpha0, beta0, kappa, lam, rho;
  double a0, a_H, P, P_H, p_max, p_H_max, pstar_max, s_max;
  double aH_load; /* Hertz half-width for the load P (= a_H in the full problem) */
  size_t n, n_prev;
  int have_estimate;
  double est_lam, est_a0, est_pmax;
  double time_s, time_microgeometry_s;
  double rcond;
  int have_nonlinear;
  ic_nonlinear_stats nl;
  ic_hint hint;
  ic_level level; /* final level, for the pressure (empty for Hertz) */
  int have_level;
  char *warnings[IC_MAX_WARNINGS];
  size_t nwarnings;
};

int ic_solve_hinted(const ic_scene *sc, const ic_hint *hint, ic_result **out);
/* Named scalar results, in report order; returns the count. */
typedef struct {
  const char *name;
  double value;
  int present;
} ic_named;
size_t ic_result_collect(const ic_result *r, ic_named *out, size_t cap);

/* Build the plan from the scene (validation of cross-key rules). */
int ic_plan_make(const ic_scene *sc, ic_plan *plan, char *msg, size_t msglen);
void ic_plan_release(ic_plan *plan);
/* Warn (ic_result_warn) about keys the user set that the plan leaves unused. */
void ic_plan_warn_unused(const ic_scene *sc, const ic_plan *plan, ic_result *r);
/* Contact-assumption and model-premise checks after a solve (checks.c). */
void ic_checks_run(ic_result *r);
void ic_result_warn(ic_result *r, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
