/* src/linalg/linsolve.c — LU factorisation of the dense system blocks by UMFPACK. */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Debian (SuiteSparse 5 and 7) has it under suitesparse/; UMFPACK.pc elsewhere points at it. */
#ifdef HAVE_SUITESPARSE_UMFPACK_H
#include <suitesparse/umfpack.h>
#else
#include <umfpack.h>
#endif

#include "impcontact.h"
#include "linalg/linsolve.h"

struct ic_lu {
  size_t m;
  int *Ap, *Ai;
  const double *Ax; /* the caller's matrix of the last factorisation (refinement reads it) */
  /* umfpack_di_wsolve's work arrays (m ints, 5m doubles: enough with iterative
   * refinement), allocated once with the level: umfpack_di_solve would allocate and
   * free them in every call, and Newton's preconditioner solves many times per level. */
  int *Wi;
  double *W;
  void *symbolic, *numeric;
  double control[UMFPACK_CONTROL], control_plain[UMFPACK_CONTROL]; /* the latter: no refinement */
};

int ic_lu_new(ic_lu **out, size_t m) {
  ic_lu *lu = calloc(1, sizeof *lu);
  if (!lu) return IC_ENOMEM;
  lu->m = m;
  lu->Ap = malloc((m + 1) * sizeof(int));
  lu->Ai = malloc(m * m * sizeof(int));
  lu->Wi = malloc(m * sizeof(int));
  lu->W = malloc(5 * m * sizeof(double));
  if (!lu->Ap || !lu->Ai || !lu->Wi || !lu->W) {
    ic_lu_free(lu);
    return IC_ENOMEM;
  }
  /* Full pattern, explicit zeros kept: the structure is the same for every
   * value set, which is what lets the symbolic object be reused. */
  for (size_t j = 0; j <= m; j++) lu->Ap[j] = (int)(j * m);
  for (size_t j = 0; j < m; j++)
    for (size_t i = 0; i < m; i++) lu->Ai[j * m + i] = (int)i;
  umfpack_di_defaults(lu->control);
  /* The pattern is full and symmetric, so UMFPACK's automatic choice would be
   * its symmetric strategy, which prefers diagonal pivots accepted down to
   * 0.001 of the column's largest entry: too weak for the ill-conditioned
   * Cauchy-plus-kernel systems.  Unsymmetric strategy, strict partial
   * pivoting: the dense LU of LAPACK's dgesv, with UMFPACK's row scaling
   * and iterative refinement on top. */
  lu->control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_UNSYMMETRIC;
  lu->control[UMFPACK_PIVOT_TOLERANCE] = 1.0;
  /* A dense matrix has one frontal matrix of the full size, and fills UMFPACK's
   * upper-bound estimate of the memory: allocate both in full at once.  The
   * defaults (0.7 and 0.5) make it grow the front and reallocate the numeric
   * object on every factorisation, which near m = 40 doubled its time
   * (a fresh mmap, page faults and a garbage collection each time). */
  lu->control[UMFPACK_ALLOC_INIT] = 1.0;
  lu->control[UMFPACK_FRONT_ALLOC_INIT] = 1.0;
  memcpy(lu->control_plain, lu->control, sizeof lu->control);
  lu->control_plain[UMFPACK_IRSTEP] = 0;
  *out = lu;
  return IC_OK;
}

void ic_lu_free(ic_lu *lu) {
  if (!lu) return;
  if (lu->numeric) umfpack_di_free_numeric(&lu->numeric);
  if (lu->symbolic) umfpack_di_free_symbolic(&lu->symbolic);
  free(lu->Ap), free(lu->Ai), free(lu->Wi), free(lu->W), free(lu);
}


int ic_lu_factor(ic_lu *lu, const double *A, double *rcond) {
  size_t m = lu->m;
  double info[UMFPACK_INFO];
  for (size_t k = 0; k < m * m; k++)
    if (!isfinite(A[k])) return IC_ENONFINITE;
  lu->Ax = A; /* no copy: the caller keeps A unchanged until it factors again */
  if (!lu->symbolic) {
    int st = umfpack_di_symbolic((int)m, (int)m, lu->Ap, lu->Ai, lu->Ax, &lu->symbolic,
                                 lu->control, info);
    if (st != UMFPACK_OK) return st == UMFPACK_ERROR_out_of_memory ? IC_ENOMEM : IC_ESING;
  }
  if (lu->numeric) umfpack_di_free_numeric(&lu->numeric);
  int blas = ic_blas_enter();
  int st = umfpack_di_numeric(lu->Ap, lu->Ai, lu->Ax, lu->symbolic, &lu->numeric, lu->control,
                              info);
  ic_blas_leave(blas);
  if (rcond) *rcond = info[UMFPACK_RCOND];
  if (st == UMFPACK_WARNING_singular_matrix) return IC_ESING;
  if (st != UMFPACK_OK) return st == UMFPACK_ERROR_out_of_memory ? IC_ENOMEM : IC_ESING;
  return IC_OK;
}

int ic_lu_solve(ic_lu *lu, const double *b, double *x) {
  double info[UMFPACK_INFO];
  int blas = ic_blas_enter();
  int st = umfpack_di_wsolve(UMFPACK_A, lu->Ap, lu->Ai, lu->Ax, x, b, lu->numeric, lu->control,
                             info, lu->Wi, lu->W);
  ic_blas_leave(blas);
  if (st == UMFPACK_WARNING_singular_matrix) return IC_ESING;
  return st == UMFPACK_OK ? IC_OK : IC_ESING;
}

int ic_lu_solve_unrefined(ic_lu *lu, const double *b, double *x) {
  double info[UMFPACK_INFO];
  int blas = ic_blas_enter();
  int st = umfpack_di_wsolve(UMFPACK_A, lu->Ap, lu->Ai, lu->Ax, x, b, lu->numeric,
                             lu->control_plain, info, lu->Wi, lu->W);
  ic_blas_leave(blas);
  if (st == UMFPACK_WARNING_singular_matrix) return IC_ESING;
  return st == UMFPACK_OK ? IC_OK : IC_ESING;
}
