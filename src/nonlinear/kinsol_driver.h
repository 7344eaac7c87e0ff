/* src/nonlinear/kinsol_driver.h — the one KINSOL Newton–Krylov driver of the nonlinear solves: the
 * full problem at one level (newton.c) and the asymmetric contact (asymmetric.c). */
#ifndef IC_KINSOL_DRIVER_H
#define IC_KINSOL_DRIVER_H

#include <stddef.h>

#include <kinsol/kinsol.h>
#include <sundials/sundials_context.h>

#include "nonlinear/nonlinear.h"

/* KINSOL glue shared by the full problem (newton.c) and the asymmetric contact
 * (asymmetric.c).  SUNDIALS 6 and 7 differ in a few names: */
#if defined(SUNDIALS_VERSION_MAJOR) && SUNDIALS_VERSION_MAJOR >= 7
#define IC_SUN_COMM_NULL SUN_COMM_NULL
typedef sunbooleantype ic_sunbool;
#elif defined(SUNDIALS_VERSION_MAJOR)
#define IC_SUN_COMM_NULL NULL
typedef booleantype ic_sunbool;
#endif
enum { IC_KINSOL_MSG_LEN = 512 };
/* KINSOL's error messages go to msg (IC_KINSOL_MSG_LEN chars, emptied here), not stderr:
 * the library never prints.  Call once per KINSOL instance, after KINCreate. */
void ic_kinsol_quiet(void *kmem, void *ctx, char *msg); /* ctx: the SUNContext */
/* After KINSol: add the run's counters to stats (fnorm and flag replaced); 1 if the flag
 * and the final residual count as convergence (a stalled step or line search at a scaled
 * residual below 1e-11 does). */
int ic_kinsol_finish(void *kmem, int flag, ic_nonlinear_stats *stats);


/* A system F(u) = 0 of n unknowns: KINSOL's callbacks on the caller's data, the equations'
 * scales (1 / the size of their terms at the start: with large beta0 the kernel's terms are
 * large and their rounding sets the residual's floor, out of reach of an unscaled tolerance),
 * the unknown constrained positive (rho = a0/a_H), and the Krylov settings the system's
 * preconditioner calls for.  Both tolerances and the iteration limit are the same for every
 * system: a scaled residual of 1e-13, scaled steps of 1e-15, 100 Newton iterations, KINSOL's
 * line search. */
typedef struct {
  size_t n;
  KINSysFn residual;
  KINLsPrecSetupFn psetup;
  KINLsPrecSolveFn psolve;
  KINLsJacTimesVecFn jtimes;
  void *data;
  const double *fscale;   /* n */
  size_t positive;        /* index of the unknown kept > 0 */
  int krylov_dim;         /* SPGMR's Krylov space */
  int krylov_restarts;    /* its restarts (0: KINSOL's default, none) */
  long max_setup_calls;   /* Newton iterations between preconditioner setups */
  double eta;             /* the constant forcing term of the Krylov solves */
  char *kinsol_msg;       /* IC_KINSOL_MSG_LEN: KINSOL's last message */
} ic_newton_system;

/* Solve from u (n); on success u holds the solution, else last (if not NULL, n) the last
 * iterate and u is unchanged.  IC_OK; IC_ENOMEM; IC_EUNSUP when KINSOL could not be set up;
 * IC_ENOCONV when it did not converge, *flag its return flag (ic_kinsol_sentence). */
int ic_newton_solve(const ic_newton_system *sys, SUNContext ctx, double *u, double *last,
                    ic_nonlinear_stats *stats, int *flag);
/* Continuation in a parameter t from `from` (where the start is close: the plane boundary, a
 * Hertz-like load) to `to`: solve(t, first, data) at each step, the step dt growing by `grow`
 * after a success and halved back from the last solved t after a failure, at most
 * max_halvings times; a failure at `from` itself ends it.  solve must leave its state at the
 * last solved t when it fails.  Returns IC_OK when `to` was solved, else the failing solve's
 * status; *steps counts the solves. */
typedef struct {
  double from, to, step, grow;
  int max_halvings;
} ic_continuation;
int ic_continue(const ic_continuation *c, int (*solve)(double t, int first, void *data), void *data, int *steps);

/* KINSOL's return flags in words. */
const char *ic_kinsol_sentence(int flag);

#endif
