/* src/disc/discretisation.h — the interface every discretisation of the contact
 * equation implements (GSL style: one small table of functions per method,
 * selected by solver.method; adding a method is adding a file and a line in ic_schemes).
 * A table carries the scheme's numerics and its policy: which n to try, how to estimate
 * the error from several n, and where that estimate holds.
 *
 * Every method turns the simplified problem (doc/theory.md §2–3)
 *
 *   (1/pi) PV int p*(e)/(s-e) de + coef * [kernel term] = lam f(s),
 *   int p* = 1 (24),  p*(+-1) = 0 (25)
 *
 * (f the punch's right-hand side, src/punch/punch.h, received at init and kept in
 * d->punch) into a square linear system of size m in the unknowns x (x[m-1] = lam):
 *
 *   (M0 + coef * K(alpha0)) x = b
 *
 * M0 and b do not depend on the model parameters; K depends on alpha0 only.
 * For the two-parameter model coef = beta0 and K is the exponential kernel
 * sgn(s-e) exp(-|s-e|/alpha0); for the Winkler model coef = kappa and K is
 * the discretised -2 p*'(s) (no alpha0 dependence).  Matrices are dense,
 * column-major, m*m doubles.
 */
#ifndef IC_DISCRETISATION_H
#define IC_DISCRETISATION_H

#include <stddef.h>

#include "punch/punch.h"

typedef struct ic_disc ic_disc;
typedef struct ic_ladder ic_ladder; /* ladder.h: the levels a solve has climbed */
struct ic_level_values;             /* ladder.h: lam, a0/a_H, max p* of one level */

/* What a scheme may judge the scene by (its applicable() below). */
typedef struct {
  int kernel;               /* two-parameter model: the exponential kernel is present */
  int full;                 /* full problem: alpha0, beta0 follow the unknown a0 */
  double alpha0, beta0;     /* as the scene states them (full problem: at a0 = a_H) */
  double alpha_lo, beta_hi; /* their extremes over the a0 the solve may reach */
  const char *rough;        /* the punch's name if its f is not analytic (punch.h), else NULL */
  size_t breakpoints;       /* the non-smooth points the punch declares (ic_punch_breakpoints) */
  double tol;               /* solver.tol: what the solve must reach */
} ic_disc_regime;

enum { IC_DISC_KERNEL = 1 << 0, IC_DISC_WINKLER = 1 << 1 }; /* ic_disc_type.models */
/* ic_disc_type.automatic: a candidate of solver.method = auto, or one only where applicable()
 * holds (not even as the last resort elsewhere) */
enum { IC_DISC_AUTO = 1, IC_DISC_AUTO_WHERE_APPLICABLE = 2 };

typedef struct ic_disc_type {
  const char *name;   /* value of solver.method */
  /* ---- numerics */
  /* Allocate d->state for resolution d->n and set d->m. */
  int (*init)(ic_disc *d);
  void (*release)(ic_disc *d);
  /* Fill M0 (m*m) and b (m); the lam column from d->punch's f. */
  int (*constant_part)(const ic_disc *d, double *M0, double *b);
  /* Fill K (m*m) and, if dK != NULL, dK/dalpha0 (m*m), for this alpha0. */
  int (*kernel_part)(const ic_disc *d, double alpha0, double *K, double *dK);
  /* p*(s) for |s| <= 1 from the solution x. */
  double (*pressure)(const ic_disc *d, const double *x, double s);
  /* Optional: p*(s[i]) for i < count at once (NULL: pressure() point by point). */
  void (*pressure_many)(const ic_disc *d, const double *x, const double *s, double *p, size_t count);
  /* p* even in s by construction (every basis function is): the checks take the gap on
   * the side s < -1 as the mirror of s > 1's.  0 for a basis that can lean (the paper's
   * nodal values, the Winkler scheme's Chebyshev series). */
  int even;
  /* Optional: max of p* over [-1, 1] and where (*s_at), where the scheme finds it more cheaply
   * than sampling p*(s) does (NULL: solver.c samples and polishes). */
  double (*pressure_max)(const ic_disc *d, const double *x, double *s_at);

  /* ---- policy: how the adaptive solve (ladder.c) uses the scheme */
  unsigned models;    /* IC_DISC_KERNEL and/or IC_DISC_WINKLER: the layer models it solves */
  /* The scheme that takes its place for the Winkler model (t = 0); NULL: none (refused). */
  const struct ic_disc_type *winkler_form;
  int automatic;      /* a candidate of solver.method = auto (tried by cost, below) */
  size_t n_min, n_max;/* accepted n */
  size_t n_max_default; /* solver.n_max when the scene names this scheme (0: 2048) */
  size_t n_first;     /* where the automatic ladder starts */
  size_t (*next_n)(size_t n);   /* the ladder's next resolution above n */
  size_t (*coarse_n)(size_t n); /* the partner below n (clamped to n_min by the ladder) */
  double (*ratio)(size_t n, size_t nc); /* resolution ratio of the order-based estimates */
  int levels;         /* levels an estimate needs: 2 (a pair) or 3 (a triple) */
  /* Solve the levels n_cc < n_c < n (a pair: n_c < n) through the ladder, set the result's
   * error estimates and the values to report (ladder.c: ic_estimate_order,
   * ic_estimate_richardson, ic_estimate_pair). */
  int (*estimate)(ic_ladder *ld, size_t n, size_t nc, size_t ncc, struct ic_level_values *reported);
  double order;       /* order of convergence in n that the error estimate may rely on */
  double est_factor;  /* safety factor of a difference estimate (ic_estimate_pair) */
  /* ic_estimate_pair, where the pair (from n_trust on) converges at least at `order`: the
   * estimate is of the finer level, the difference divided by the tail (n/n_c)^tail_order - 1
   * that convergence of that order leaves after it (not below 1); 0: of the partner's error */
  double tail_order;
  /* NULL or: the relative rounding level of lam at n and beta0, below which no pair
   * estimate falls (ic_estimate_pair; NULL: the enriched scheme's 1e-14 n^2 (1 + beta0/2)) */
  double (*rounding)(size_t n, double beta0);
  int samples_kernel; /* the kernel is only sampled at the nodes: needs node spacing <= alpha0 */
  /* The basis is built on the punch's breakpoints at its rho (scheme/panel.c): in the full problem
   * a punch that is not scale-free moves them with a0, and the ladder rebuilds a level at the
   * rho it found until the two agree (ic_ladder_level). */
  int meshes_breakpoints;
  double resolve;     /* levels are trusted only for n * theta_edge >= resolve (ladder.c) */
  size_t n_trust;     /* and only from this n on (the first triple or pair that is asymptotic) */
  /* NULL or: a floor of its own on n for the scene's alpha0, beta0 (beside resolve) */
  size_t (*n_floor)(double alpha0, double beta0);
  /* The next n: n (e/tol)^(1/rate) times margin, at most cap n; one_step: never skip a
   * level (a pair's partner is the level below it). */
  double rate, margin, cap;
  int one_step;
  /* NULL or: does the scheme's estimate hold for this scene?  0 with the reason in why
   * (solver.method = auto then tries the next candidate; named, it warns). */
  int (*applicable)(const ic_disc_regime *g, char *why, size_t len);
  /* NULL or: the predicted warm time (ms) of a solve to g->tol where the scheme applies,
   * INFINITY where it cannot reach g->tol.  solver.method = auto tries its candidates
   * cheapest first (a NULL cost counts as infinite; ties keep the ic_schemes order). */
  double (*cost)(const ic_disc_regime *g);
  const size_t *study_n; /* the rows of the convergence study (--convergence), 0-terminated */
  size_t study_reference_n; /* > 0: the study's reference is this scheme at this n */
} ic_disc_type;

struct ic_disc {
  const ic_disc_type *type;
  size_t n;     /* resolution parameter (number of nodes / basis functions) */
  size_t m;     /* system size; x[m-1] is lam */
  ic_punch punch; /* the punch's own copy: the level outlives its caller's */
  void *state;  /* method-private */
};

extern const ic_disc_type ic_disc_paper;     /* Gauss–Chebyshev, paper eqs (27)–(28) */
extern const ic_disc_type ic_disc_spectral;  /* Chebyshev-U collocation, exact Cauchy part */
extern const ic_disc_type ic_disc_enriched;  /* the same, enriched with the edge-singular terms */
extern const ic_disc_type ic_disc_mapped;    /* the same basis in a mapped angle (MATH §6) */
extern const ic_disc_type ic_disc_winkler;   /* Winkler layer (t = 0) */
extern const ic_disc_type ic_disc_panel;     /* graded panels towards the punch's non-smooth points */

/* The estimators a table may name (ladder.c).  Order-based: |q_n - q_nc| / (r^(0.75 p) - 1),
 * or the plain difference where three levels show the sequence is not yet asymptotic. */
int ic_estimate_order(ic_ladder *ld, size_t n, size_t nc, size_t ncc, struct ic_level_values *reported);
/* Richardson-extrapolated values of the last two levels, estimated (times 3) against the
 * extrapolation one level down. */
int ic_estimate_richardson(ic_ladder *ld, size_t n, size_t nc, size_t ncc,
                           struct ic_level_values *reported);
/* A pair's difference times est_factor, checked against the level before it. */
int ic_estimate_pair(ic_ladder *ld, size_t n, size_t nc, size_t ncc, struct ic_level_values *reported);

/* For applicable(): 1 if the punch's f is analytic, else 0 with the reason in why. */
int ic_disc_smooth_only(const ic_disc_regime *g, const char *scheme, char *why, size_t len);

/* For cost(): the time at tol by interpolation in log tol between rows {tol, ms} of a
 * table sorted by decreasing tol and ended by {0, 0}; the first row's time above it,
 * INFINITY below the last (a tolerance the scheme was not seen to reach). */
double ic_disc_cost_from(const double (*rows)[2], double tol);
/* The maximum of f near the sample *x (value fx, above f(lo) and f(hi)): Brent's
 * minimiser (GSL) on -f in [lo, hi] to an interval of tol; *x moves to where it is found.
 * Returns fx where the bracket does not hold. */
double ic_disc_polish_max(double (*f)(double x, void *data), void *data, double *x, double fx, double lo,
                          double hi, double tol);

/* The maximum of p* over [-1, 1] (where: *s_at) by sampling 201 points (many: all at once)
 * and polishing the best inner one (ic_disc_polish_max on one). */
double ic_disc_sampled_max(void (*many)(const double *s, double *p, size_t count, void *data),
                           double (*one)(double s, void *data), void *data, double *s_at);

/* Every scheme, NULL-terminated, in the order solver.method = auto tries its candidates
 * and the convergence study lists them.  Adding a scheme: its file, and a line here. */
extern const ic_disc_type *const ic_schemes[];
/* The scheme named name (solver.method), or NULL. */
const ic_disc_type *ic_scheme_by_name(const char *name);
/* Resolution sequences the schemes share: n -> (3n+1)/2 along 2, 3, 5, 8, 12, 18, 27, ...
 * (a triple's coarse levels are the sequence's previous members, reused as the ladder
 * moves up), its predecessor as the partner (2n/3 off the sequence), ratio n/nc. */
size_t ic_seq_growth_next(size_t n);
size_t ic_seq_growth_coarse(size_t n);
double ic_seq_ratio(size_t n, size_t nc);
/* The sequence start, step(start), step(step(start)), ...: its first member above n, and
 * the member before n if n is one (else 0). */
size_t ic_seq_next_in(size_t start, size_t (*step)(size_t), size_t n);
size_t ic_seq_prev_in(size_t start, size_t (*step)(size_t), size_t n);

/* Allocate and initialise for the punch (copied).  IC_EUNSUP for an asymmetric punch. */
int ic_disc_init(ic_disc *d, const ic_disc_type *type, size_t n, const ic_punch *punch);
void ic_disc_release(ic_disc *d);

#endif
