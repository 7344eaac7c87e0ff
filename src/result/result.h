/* src/result/result.h — the plan a scene makes (which stages run) and the result of executing it.
 *
 * FFTW's idea: reading a scene decides once what work it needs (closed-form
 * Hertz or a discretised solve; averaging or given t and k; linear solve or
 * Newton); executing the plan does only that work.
 */
#ifndef IC_RESULT_H
#define IC_RESULT_H

#include <stdatomic.h>
#include <stddef.h>

#include "impcontact.h"
#include "micro/microgeometry.h"
#include "scene/scene.h"
#include "punch/punch.h"
#include "level/solver.h"
#include "level/complete.h"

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

#define IC_MAX_WARNINGS 16
#define IC_MAX_CANDIDATES 4

/* Loaded tables and the last cell averages, shared by the plans of a sweep, a
 * convergence study or a batch line's repeats: each table file is read once, and the
 * averages are computed again only when the surface changes.  Counted references: a
 * plan keeps its cache alive.  One thread at a time. */
typedef struct ic_plan_cache ic_plan_cache;
int ic_plan_cache_new(ic_plan_cache **out);
void ic_plan_cache_unref(ic_plan_cache *c);
/* How many table files the cache has read, and how many times it computed cell averages
 * (tests: a sweep reads each table once). */
size_t ic_plan_cache_reads(const ic_plan_cache *c);
size_t ic_plan_cache_averagings(const ic_plan_cache *c);
/* ic_sweep_write with the caller's cache (it creates one of its own). */
int ic_sweep_write_with(const ic_scene *sc, ic_plan_cache *cache, FILE *f, ic_format format,
                        ic_progress_fn progress, void *data, char *msg, size_t msglen);

/* The plan: what a scene asks and with which numbers, micro-geometry included, prepared
 * once (ic_plan_prepare) and never changed by executing it (ic_plan_execute); every
 * result holds a counted reference to its plan. */
typedef struct ic_plan {
  atomic_int refs;
  const struct ic_problem_kind *kind; /* centred, asymmetric or complete (problem/kind.h) */
  ic_plan_cache *cache; /* owns the tables surface points to */
  int problem, model, physical;
  int averaging; /* the microgeometry stage ran (or its cached averages were reused) */
  mg_surface surface;
  mg_averages avg;
  double time_microgeometry_s;
  ic_punch punch; /* its shape, right-hand side and plane-boundary law (punch.h) */
  /* a flat with sharp corners (punch.R = 0): complete contact over the flat, a0 = b,
   * solved by complete.c instead of the schemes; b its half-width (m) */
  int complete;
  double flat_b;
  double E, nu, mu, lambda, R, a0_given, P;
  /* the half-plane's compliance (1 - nu)/mu of every Cauchy term, Hertz and plane reference
   * is (1 - nu)/mu_c: mu_c = mu for a rigid punch; an elastic one (punch.E, punch.nu) adds
   * its own, 1/E*_c = (1 - nu^2)/E + (1 - nu_p^2)/E_p, mu_c = (1 - nu) E*_c / 2.  t and k
   * stay the half-space's (mu, lambda): the boundary layer is its own. */
  double mu_c;
  int elastic_punch;
  double E_punch, nu_punch, E_composite;
  double t, k, ell;
  double alpha0, beta0, kappa; /* simplified problem */
  ic_scaling scaling;          /* full problem */
  double a_H;
  /* the asymmetric contact (asymmetric.c): punch.tilt set, or a moment given (load.M or
   * load.eccentricity; the tilt is then unknown) */
  int asym, moment_given;
  double tilt, M;
  int method;
  int automatic; /* solver.method = auto: candidates are passed over and fall back */
  /* The schemes to try in order (solver.method = auto: every automatic one that solves
   * the model; else the named one, or its Winkler form) and what they judge by. */
  const ic_disc_type *candidates[IC_MAX_CANDIDATES];
  size_t ncandidates;
  ic_disc_regime regime;
  size_t n_fixed, n_max;
  double tol;
  int bracket;
  int pressure;
  size_t points;
  int flat_layer, flat_layer_set; /* output.flat_layer (default yes), and whether the scene set it */
  char *warnings[IC_MAX_WARNINGS]; /* keys the scene sets to no effect */
  size_t nwarnings;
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
  int have_plane, plane_known; /* have_plane: plane_level is owned; plane_known: the values */
  double plane_a, plane_centre, plane_pmax;
  ic_level plane_level;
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

/* Prepare the plan of a scene (cross-key rules, tables, micro-geometry, model
 * parameters, candidate schemes).  On failure *out is NULL, msg says why, and *stages
 * (may be NULL) the stages that ran.  numbers_only: stop after reading the scene's numbers
 * (the premises need no more). */
int ic_plan_prepare(const ic_scene *sc, ic_plan_cache *cache, int numbers_only, ic_plan **out,
                    unsigned *stages, char *msg, size_t msglen);
const ic_plan *ic_plan_ref(const ic_plan *p);
void ic_plan_unref(const ic_plan *p);
/* A copy of p that solves by scheme t (or its Winkler form) at the fixed resolution n,
 * sharing p's tables and averages: the convergence study's rows. */
int ic_plan_with_scheme(const ic_plan *p, const ic_disc_type *t, size_t n, ic_plan **out,
                        char *msg, size_t msglen);
/* Execute a prepared plan from the warm start hint (may be NULL). */
int ic_plan_execute(const ic_plan *p, const ic_hint *hint, ic_result **out);

/* For tests/test_asymmetric.c: the mapped basis' Cauchy block of N modes at its N+1
 * collocation angles t_i = (2i+1) pi/(2(N+1)) (T: (N+1) x N, column-major), m0 and m1 (N);
 * s_i = cos g(t_i) in s (N+1). */
int ic_asym_mapped_block(size_t N, double *T, double *m0, double *m1, double *s);
extern const ic_disc_type ic_disc_asymmetric;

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
