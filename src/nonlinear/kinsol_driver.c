/* src/nonlinear/kinsol_driver.c — the one KINSOL Newton–Krylov driver (kinsol_driver.h): vectors, the
 * solver's settings, the run and its counters; and KINSOL's messages kept from stderr. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include "impcontact.h"
#include "nonlinear/kinsol_driver.h"

/* KINSOL's messages into the caller's buffer (IC_KINSOL_MSG_LEN chars) instead of stderr. */
#if SUNDIALS_VERSION_MAJOR < 7
static void kinsol_quiet(int code, const char *module, const char *function, char *text, void *data) {
  (void)code, (void)module;
  snprintf(data, IC_KINSOL_MSG_LEN, "%s: %s", function, text);
}
#else
/* SUNDIALS 7: KINSetErrHandlerFn is gone; errors go through the context's
 * handler stack, whose default handler logs them to stderr. */
static void kinsol_quiet(int line, const char *func, const char *file, const char *msg,
                         SUNErrCode code, void *data, SUNContext ctx) {
  (void)line, (void)file, (void)code, (void)ctx;
  snprintf(data, IC_KINSOL_MSG_LEN, "%s: %s", func ? func : "?", msg ? msg : "");
}
#endif

void ic_kinsol_quiet(void *kmem, void *ctx, char *msg) {
  msg[0] = '\0';
#if SUNDIALS_VERSION_MAJOR < 7
  (void)ctx;
  KINSetErrHandlerFn(kmem, kinsol_quiet, msg);
#else
  (void)kmem;
  SUNContext_ClearErrHandlers((SUNContext)ctx); /* drop the default stderr logger; once per run */
  SUNContext_PushErrHandler((SUNContext)ctx, kinsol_quiet, msg);
#endif
}

int ic_kinsol_finish(void *kmem, int flag, ic_nonlinear_stats *stats) {
  long nni = 0, nli = 0, npe = 0, nfe = 0;
  double fnorm = NAN;
  KINGetNumNonlinSolvIters(kmem, &nni);
  KINGetNumLinIters(kmem, &nli);
  KINGetNumPrecEvals(kmem, &npe);
  KINGetNumFuncEvals(kmem, &nfe);
  KINGetFuncNorm(kmem, &fnorm);
  stats->nni += nni, stats->nli += nli, stats->npe += npe, stats->nfe += nfe;
  stats->fnorm = fnorm;
  stats->flag = flag;
  /* The residuals are scaled by the size of their terms, so 1e-11 is a few hundred
   * roundings: a step below tolerance, or a line search that cannot decrease the residual
   * further, at that level is convergence. */
  return flag == KIN_SUCCESS || flag == KIN_INITIAL_GUESS_OK ||
         ((flag == KIN_STEP_LT_STPTOL || flag == KIN_LINESEARCH_NONCONV) && fnorm < 1e-11);
}

/* KINSOL's return flags in words. */
const char *ic_kinsol_sentence(int flag) {
  switch (flag) {
  case KIN_MEM_FAIL: return "KINSOL ran out of memory";
  case KIN_ILL_INPUT: return "KINSOL rejected its input";
  case KIN_LINESEARCH_NONCONV:
    return "the line search could not find a step that reduces the residual enough";
  case KIN_MAXITER_REACHED: return "Newton's method did not converge within the iteration limit";
  case KIN_MXNEWT_5X_EXCEEDED:
    return "five successive Newton steps were longer than the maximum step (the iteration diverges)";
  case KIN_LINESEARCH_BCFAIL: return "the line search failed its beta condition repeatedly";
  case KIN_LINSOLV_NO_RECOVERY: return "the Krylov solver failed and could not recover";
  case KIN_LINIT_FAIL: return "the linear solver could not be initialised";
  case KIN_LSETUP_FAIL: return "the preconditioner setup (UMFPACK factorisation) failed";
  case KIN_LSOLVE_FAIL: return "the preconditioned Krylov solve failed";
  case KIN_SYSFUNC_FAIL: return "the residual could not be evaluated";
  case KIN_FIRST_SYSFUNC_ERR: return "the residual failed at the initial guess";
  case KIN_REPTD_SYSFUNC_ERR: return "the residual failed repeatedly";
  case KIN_STEP_LT_STPTOL: return "Newton's steps became smaller than the step tolerance";
  default: return "KINSOL failed";
  }
}

int ic_continue(const ic_continuation *c, int (*solve)(double t, int first, void *data), void *data, int *steps) {
  double t = c->from, t_ok = c->from, dt = c->step;
  int halvings = 0, st;
  *steps = 0;
  for (;;) {
    st = solve(t, *steps == 0, data);
    ++*steps;
    if (st == IC_OK) {
      if (t == c->to) return IC_OK;
      t_ok = t;
      t += dt;
      if ((dt > 0 && t > c->to) || (dt < 0 && t < c->to)) t = c->to;
      dt *= c->grow;
    } else if (st == IC_ENOCONV && t != c->from && halvings < c->max_halvings) {
      dt = 0.5 * (t - t_ok);
      t = t_ok + dt;
      halvings++;
    } else
      return st;
  }
}

int ic_newton_solve(const ic_newton_system *sys, SUNContext ctx, double *uio, double *last,
                    ic_nonlinear_stats *stats, int *flag) {
  size_t n = sys->n;
  int result = IC_ENOMEM;
  void *kmem = NULL;
  SUNLinearSolver LS = NULL;
  *flag = 0;
  N_Vector u = N_VNew_Serial((sunindextype)n, ctx), scale = N_VNew_Serial((sunindextype)n, ctx);
  N_Vector fscale = N_VNew_Serial((sunindextype)n, ctx), cons = N_VNew_Serial((sunindextype)n, ctx);
  if (!u || !scale || !fscale || !cons) goto done;
  double *ud = N_VGetArrayPointer(u);
  memcpy(ud, uio, n * sizeof(double));
  memcpy(N_VGetArrayPointer(fscale), sys->fscale, n * sizeof(double));
  N_VConst(1.0, scale);
  N_VConst(0.0, cons);
  N_VGetArrayPointer(cons)[sys->positive] = 2.0; /* > 0 */
  kmem = KINCreate(ctx);
  if (!kmem) goto done;
  ic_kinsol_quiet(kmem, ctx, sys->kinsol_msg);
  LS = SUNLinSol_SPGMR(u, SUN_PREC_RIGHT, sys->krylov_dim, ctx);
  if (!LS) goto done;
  result = IC_EUNSUP;
  if ((sys->krylov_restarts && SUNLinSol_SPGMRSetMaxRestarts(LS, sys->krylov_restarts) != 0) ||
      KINInit(kmem, sys->residual, u) != KIN_SUCCESS || KINSetUserData(kmem, sys->data) != KIN_SUCCESS ||
      KINSetLinearSolver(kmem, LS, NULL) != KIN_SUCCESS ||
      KINSetPreconditioner(kmem, sys->psetup, sys->psolve) != KIN_SUCCESS ||
      KINSetJacTimesVecFn(kmem, sys->jtimes) != KIN_SUCCESS || KINSetConstraints(kmem, cons) != KIN_SUCCESS ||
      KINSetFuncNormTol(kmem, 1e-13) != KIN_SUCCESS || KINSetScaledStepTol(kmem, 1e-15) != KIN_SUCCESS ||
      KINSetMaxSetupCalls(kmem, sys->max_setup_calls) != KIN_SUCCESS ||
      /* tight Krylov solves are cheap (a few iterations) and keep Newton's quadratic
       * convergence */
      KINSetEtaForm(kmem, KIN_ETACONSTANT) != KIN_SUCCESS || KINSetEtaConstValue(kmem, sys->eta) != KIN_SUCCESS ||
      KINSetNumMaxIters(kmem, 100) != KIN_SUCCESS)
    goto done;
  *flag = KINSol(kmem, u, KIN_LINESEARCH, scale, fscale);
  if (ic_kinsol_finish(kmem, *flag, stats)) {
    memcpy(uio, ud, n * sizeof(double));
    result = IC_OK;
  } else {
    if (last) memcpy(last, ud, n * sizeof(double));
    result = IC_ENOCONV;
  }
done:
  if (kmem) KINFree(&kmem);
  if (LS) SUNLinSolFree(LS);
  if (u) N_VDestroy(u);
  if (scale) N_VDestroy(scale);
  if (fscale) N_VDestroy(fscale);
  if (cons) N_VDestroy(cons);
  return result;
}
