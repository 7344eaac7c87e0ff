/* src/discretisation.h — the interface every discretisation of the contact
 * equation implements (GSL style: one small table of functions per method,
 * selected by solver.method; adding a method is adding a file).
 *
 * Every method turns the simplified problem (doc/theory.md §2–3)
 *
 *   (1/pi) PV int p*(e)/(s-e) de + coef * [kernel term] = lam f(s),
 *   int p* = 1 (24),  p*(+-1) = 0 (25)
 *
 * (f the punch's right-hand side, src/punch.h, received at init and kept in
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

#include "punch.h"

typedef struct ic_disc ic_disc;

typedef struct {
  const char *name;   /* value of solver.method */
  double order;       /* order of convergence in n that the error estimate may rely on */
  int extrapolate;    /* the error expansion is clean enough for Richardson extrapolation */
  int samples_kernel; /* the kernel is only sampled at the nodes: needs node spacing <= alpha0 */
  double est_factor;  /* > 0: the estimate is est_factor |q_n - q_nc| (no order assumed) */
  double resolve;     /* levels are trusted only for n * theta_edge >= resolve (solve.c) */
  size_t n_trust;     /* and only from this n on (the first triple or pair that is asymptotic) */
  size_t n_min, n_max;/* accepted n */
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
extern const ic_disc_type ic_disc_winkler;   /* Winkler layer (t = 0) */

/* Allocate and initialise for the punch (copied).  IC_EUNSUP for an asymmetric punch. */
int ic_disc_init(ic_disc *d, const ic_disc_type *type, size_t n, const ic_punch *punch);
void ic_disc_release(ic_disc *d);

#endif
