/* src/level/solver.h — the linear (simplified) and nonlinear (full) solves over a discretisation.
 *
 * A level is one resolution n of one method: its matrices, its UMFPACK
 * factorisation (symbolic analysis kept) and its last solution.  The
 * adaptive drivers walk a sequence of levels until the a-posteriori error
 * estimate meets the tolerance.
 */
#ifndef IC_SOLVER_H
#define IC_SOLVER_H

#include <stddef.h>

#include "disc/discretisation.h"
#include "nonlinear/nonlinear.h"
#include "plan/plan.h"
#include "linalg/linsolve.h"

typedef struct {
  ic_disc d;
  size_t m;
  double *M0, *b, *K, *dK, *A, *x, *work; /* all but dK in block; dK when first needed */
  double *block;
  ic_lu *lu;
  double alpha_K; /* alpha0 at which K (and dK if have_dK) were assembled */
  int have_K, have_dK;
  /* lu holds the factors of A = M0 + lu_coef K(lu_alpha) (M0's lam column as it is now) */
  int have_lu;
  double lu_coef, lu_alpha;
  double rcond;   /* of the last factorisation */
  unsigned long kernels, factors; /* assemblies of K (with or without dK) and LU factorisations */
  /* A punch that is not scale-free (punch.h): M0's lam column holds f at rho_col, and dcol
   * its derivative in rho there (NULL for scale-free punches: the column is fixed). */
  double *dcol, *scratch, rho_col;
} ic_level;

/* The level keeps its own copy of the punch (L->d.punch): its right-hand side
 * and, in the full problem, lam(rho). */
int ic_level_init(ic_level *L, const ic_disc_type *type, size_t n, const ic_punch *punch);
void ic_level_free(ic_level *L);
/* After the level's last solve: release the matrices, dK and the LU factors, keeping the
 * scheme's state, the punch and x (what the pressure, the checks and the writers read).
 * The ladder keeps its finest level so while it solves the next, which can then reuse
 * that memory; and a result holds no more than it reads. */
void ic_level_keep_solution(ic_level *L);
/* The full problem at rho: rebuild M0's lam column (and dcol) from the punch at rho, through
 * the scheme's constant_part, unless the punch is scale-free or it is there already.
 * IC_ENOCONV where the punch cannot be at rho (punch.h: ic_punch_rho_ok). */
int ic_level_follow_rho(ic_level *L, double rho);
/* Assemble K(alpha) (and dK) unless cached. */
int ic_level_kernel(ic_level *L, double alpha, int want_dK);
/* A = M0 + coef K(alpha) into L->A and factor it, unless lu holds that A already (the full
 * problem's linear start and its first preconditioner setup are at the same point). */
int ic_level_factor(ic_level *L, double coef, double alpha);
/* ic_level_factor, then solve A x = b.  x[m-1] = lam. */
int ic_level_solve_linear(ic_level *L, double coef, double alpha);
double ic_level_pressure(const ic_level *L, double s);
/* p*(s[i]), i < count: the sampling loops of the checks and the maximum search. */
void ic_level_pressure_many(const ic_level *L, const double *s, double *p, size_t count);
/* max of p* over [-1, 1] and where it is. */
double ic_level_pressure_max(const ic_level *L, double *s_at);

/* Full problem at one level: find rho and x with F = 0.  rho_io holds the
 * start value on entry.  use_bracket selects the Brent path. */
int ic_level_solve_full(ic_level *L, const ic_scaling *sc, int use_bracket, double *rho_io,
                        ic_nonlinear_stats *stats, char *msg, size_t msglen);

#endif
