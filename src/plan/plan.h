/* src/plan/plan.h — the plan a scene makes: which problem, which stages run, with which
 * numbers (plan.c).
 *
 * FFTW's idea: reading a scene decides once what work it needs (closed-form Hertz or a
 * discretised solve; averaging or given t and k; linear solve or Newton); executing the plan
 * (pipeline/) does only that work.
 */
#ifndef IC_PLAN_H
#define IC_PLAN_H

#include <stdatomic.h>
#include <stddef.h>

#include "impcontact.h"
#include "disc/discretisation.h"
#include "micro/microgeometry.h"
#include "punch/punch.h"
#include "scene/scene.h"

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

/* How the layer enters, in the problem's own variable rho = a0/a_H:
 * alpha0 = Ahat/rho, coef = Chat * rho^cpow (two-parameter: beta0 = Bhat rho,
 * cpow = 1; Winkler: kappa = Khat/rho, cpow = -1). */
typedef struct {
  double Ahat, Chat, cpow;
} ic_scaling;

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
/* The plan: what a scene asks and with which numbers, micro-geometry included, prepared
 * once (ic_plan_prepare) and never changed by executing it (ic_plan_execute); every
 * result holds a counted reference to its plan. */
typedef struct ic_plan {
  atomic_int refs;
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
  /* the pressure is bounded where the punch says so (not at the wedge's apex, nor a power's
   * below 1): p_max is then held to solver.tol.  (On the Winkler layer every apex is bounded,
   * p* ~ |s|^k, but the winkler scheme's p_max converges too slowly there to be held.) */
  int peak_bounded;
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
#endif
