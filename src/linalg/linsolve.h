/* src/linalg/linsolve.h — LU factorisation of the dense system blocks by UMFPACK.
 *
 * The pattern of every system is the full m*m square and never changes, so
 * the symbolic analysis is done once per size and reused for every numeric
 * refactorisation (new alpha0, beta0, Newton step).
 */
#ifndef IC_LINSOLVE_H
#define IC_LINSOLVE_H

#include <stddef.h>

typedef struct ic_lu ic_lu;

int ic_lu_new(ic_lu **out, size_t m);
void ic_lu_free(ic_lu *lu);
/* Factor the dense column-major m*m matrix A.  *rcond receives UMFPACK's
 * reciprocal condition estimate (min/max |diag U|).  IC_ESING if singular.
 * A is not copied: the solves' iterative refinement reads it, so it must stay
 * unchanged (and allocated) until the next ic_lu_factor or ic_lu_free. */
int ic_lu_factor(ic_lu *lu, const double *A, double *rcond);
/* Solve A x = b with the last factorisation (x and b may not alias). */
int ic_lu_solve(ic_lu *lu, const double *b, double *x);
/* The same without UMFPACK's iterative refinement: for preconditioning, where
 * the factorised matrix is itself only an approximation. */
int ic_lu_solve_unrefined(ic_lu *lu, const double *b, double *x);

/* UMFPACK's BLAS at ic_set_blas_threads' count for the call between (src/linalg/blas_threads.c):
 * int e = ic_blas_enter(); ...umfpack...; ic_blas_leave(e); */
int ic_blas_enter(void);
void ic_blas_leave(int entered);

#endif
