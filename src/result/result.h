/* src/result/result.h — the result of executing a plan (plan/plan.h): values, estimates,
 * the level it keeps, warnings; the pipeline's entry points and the checks' findings. */
#ifndef IC_RESULT_H
#define IC_RESULT_H

#include <stddef.h>

#include "impcontact.h"
#include "plan/plan.h"
#include "level/solver.h"
#include "level/complete.h"
#include "nonlinear/nonlinear.h"

/* ic_sweep_write with the caller's cache (it creates one of its own). */
int ic_sweep_write_with(const ic_scene *sc, ic_plan_cache *cache, FILE *f, ic_format format,
                        ic_progress_fn progress, void *data, char *msg, size_t msglen);

/* Warm start for a solve (sweeps: from the neighbouring point).  It may save work, never
 * change the answer beyond its estimate: the scheme is chosen for the point itself, and
 * the ladder starting at n still checks the estimate and the resolution floor there. */
typedef struct {
  double rho; /* start for a0/a_H (full problem); 0: the Hertz width */
  size_t n;   /* first resolution of the automatic ladder; 0: the method's smallest */
  const ic_disc_type *disc; /* the scheme n belongs to (solver.method = auto starts with it) */
} ic_hint;


struct ic_result {
  int status;
  const struct ic_problem_kind *kind; /* centred, asymmetric or complete (result/kind.h) */
  char msg[1024];
  const ic_plan *plan; /* NULL when the scene could not be planned */
  const ic_disc_type *scheme; /* the scheme that produced (or last tried) the answer */
  unsigned stages;
  mg_averages avg;
  double ell;
  double alpha0, beta0, kappa, lam, rho;
  double a0, a_H, P, P_H, p_max, p_H_max, pstar_max, s_max;
  double aH_load; /* Hertz half-width for the load P (= a_H in the full problem) */
  /* the plane-boundary reference of this contact: the centred one's (aH_load, p_H_max), or
   * for the asymmetric contact of a punch other than the cylinder the tilted one's */
  double a_plane, p_plane_max;
  /* the asymmetric contact: on (centre - a0, centre + a0), the tilt (given or solved), the
   * moment about x = 0, and the estimates of the centre (relative to a0) and the tilt */
  int asym, no_lam; /* no_lam: lam (P_plane/P) undefined for this contact: not reported */
  double centre, tilt, moment, est_centre, est_tilt;
  /* its plane-boundary reference for the same punch and load (problem/asymmetric.c): the same
   * solver with the layer off, on (plane_centre - plane_a, plane_centre + plane_a) */
  int plane_known; /* the values below */
  double plane_a, plane_centre, plane_pmax;
  void *kind_solution; /* the kind's own solution (the asymmetric contact's), its release frees */
  size_t n, n_prev;
  int have_estimate;
  double est_lam, est_a0, est_pmax;
  double time_s, time_microgeometry_s;
  double rcond;
  int have_nonlinear;
  ic_nonlinear_stats nl;
  ic_hint hint;
  ic_level level; /* final level, for the pressure (empty for Hertz) */
  ic_complete complete; /* complete contact (plan->complete): its expansion and estimates */
  int have_complete;
  /* output.flat_layer: a0 of the same scene with a flat boundary over the same layer */
  int have_flat;
  double a0_flat;
  /* a_moment = 2 sqrt(int x^2 p dx / P) of the model's pressure (physical scenes) */
  int have_a_moment;
  double a_moment;
  /* the wedge's log-singular apex: p* ~ pstar_log ln(1/|s|), p ~ p_log ln(1/|x|) (Pa) */
  int have_log;
  double pstar_log, p_log;
  int have_level;
  char *warnings[IC_MAX_WARNINGS];
  size_t nwarnings;
};

/* Solve a scene: prepare its plan (tables through cache, or a private one if NULL), then
 * execute it from the warm start hint (may be NULL). */
int ic_solve_hinted(const ic_scene *sc, const ic_hint *hint, ic_plan_cache *cache, ic_result **out);
/* The flat-layer baseline of a solved r (output.flat_layer), which ic_solve adds itself. */
void ic_solve_flat_layer(const ic_scene *sc, ic_result *r);
/* Named scalar results, in report order; returns the count.  IC_RESULT_NVALUES bounds how
 * many names a result lists (tests/test_record.c checks that the list stays below it). */
enum { IC_RESULT_NVALUES = 64 };
typedef struct {
  const char *name;
  double value;
  int present;
} ic_named;
size_t ic_result_collect(const ic_result *r, ic_named *out, size_t cap);

/* The kind of contact problem p poses (result/kind.h; the pipeline's). */
const struct ic_problem_kind *ic_plan_kind(const ic_plan *p);
/* Execute a prepared plan from the warm start hint (may be NULL). */
int ic_plan_execute(const ic_plan *p, const ic_hint *hint, ic_result **out);

/* For tests/test_asymmetric.c: the mapped basis' Cauchy block of N modes at its N+1
 * collocation angles t_i = (2i+1) pi/(2(N+1)) (T: (N+1) x N, column-major), m0 and m1 (N);
 * s_i = cos g(t_i) in s (N+1). */
int ic_asym_mapped_block(size_t N, double *T, double *m0, double *m1, double *s);

/* Findings of the checks after a solve (checks.c): warnings, in order. */
typedef struct {
  char text[IC_MAX_WARNINGS][512];
  size_t n;
} ic_findings;
void ic_checks_run(const ic_result *r, ic_findings *f);
/* Premise warnings the plan alone raises (no solve needed), into f. */
void ic_plan_premises(const ic_plan *p, ic_findings *f);

/* Add a warning to the result (result.c). */
void ic_result_warn(ic_result *r, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
