/* src/level/solver.c — one resolution level: assembly, UMFPACK factorisation, linear solve. */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "impcontact.h"
#include "level/solver.h"

int ic_level_init(ic_level *L, const ic_disc_type *type, size_t n, const ic_punch *punch) {
  memset(L, 0, sizeof *L);
  int st = ic_disc_init(&L->d, type, n, punch);
  if (st) return st;
  size_t m = L->m = L->d.m;
  /* M0, K, A, b, x and work in one block: one allocation per level instead of six, and
   * the level's arrays side by side.  dK (the full problem's) comes with the first
   * assembly that asks for it (ic_level_kernel): a simplified solve never needs it. */
  L->block = malloc((3 * m * m + 4 * m) * sizeof(double));
  if (!L->block) {
    ic_level_free(L);
    return IC_ENOMEM;
  }
  L->x = L->block; /* first: ic_level_keep_solution shrinks the block to it */
  L->work = L->x + m;
  L->b = L->work + 2 * m;
  L->M0 = L->b + m;
  L->K = L->M0 + m * m;
  L->A = L->K + m * m;
  memset(L->x, 0, m * sizeof(double));
  if ((st = type->constant_part(&L->d, L->M0, L->b)) != IC_OK ||
      (st = ic_lu_new(&L->lu, m)) != IC_OK) {
    ic_level_free(L);
    return st;
  }
  L->rho_col = L->d.punch.rho;
  if (!ic_punch_scale_free(punch)) {
    L->dcol = malloc((m * m + 2 * m) * sizeof(double));
    if (!L->dcol) {
      ic_level_free(L);
      return IC_ENOMEM;
    }
    L->scratch = L->dcol + m;
    L->rho_col = NAN; /* dcol is not filled yet */
  }
  return IC_OK;
}

/* The lam column of the scheme's M0 for the punch pu (into col). */
static int lam_column(ic_level *L, const ic_punch *pu, double *col) {
  ic_disc d = L->d; /* the scheme's state is shared: constant_part only reads it */
  d.punch = *pu;
  size_t m = L->m;
  int st = d.type->constant_part(&d, L->scratch, L->scratch + m * m);
  if (st) return st;
  memcpy(col, L->scratch + (m - 1) * m, m * sizeof(double));
  return IC_OK;
}

int ic_level_follow_rho(ic_level *L, double rho) {
  if (!L->dcol) return IC_OK;
  if (!ic_punch_rho_ok(&L->d.punch, rho) || !isfinite(rho)) return IC_ENOCONV;
  if (rho == L->rho_col) return IC_OK;
  ic_punch at = ic_punch_at(&L->d.punch, rho), drho = ic_punch_at_drho(&L->d.punch, rho);
  int st = lam_column(L, &at, L->M0 + (L->m - 1) * L->m);
  if (!st) st = lam_column(L, &drho, L->dcol);
  if (st) {
    L->rho_col = NAN;
    L->have_lu = 0;
    return st;
  }
  L->d.punch = at;
  L->rho_col = rho;
  L->have_lu = 0; /* M0 changed */
  return IC_OK;
}

void ic_level_free(ic_level *L) {
  ic_disc_release(&L->d);
  free(L->block), free(L->dK), free(L->dcol); /* scratch lies in dcol's block */
  ic_lu_free(L->lu);
  memset(L, 0, sizeof *L);
}

void ic_level_keep_solution(ic_level *L) {
  ic_lu_free(L->lu);
  free(L->dK), free(L->dcol);
  L->lu = NULL;
  L->dK = L->dcol = L->scratch = NULL;
  /* a shrinking realloc keeps x (the block's head) in place in practice; if it moves, x
   * moves with it, and if it fails the block stays as it was */
  double *x = realloc(L->block, L->m * sizeof(double));
  if (x) L->block = L->x = x;
  L->work = L->b = L->M0 = L->K = L->A = NULL;
  L->have_K = L->have_dK = L->have_lu = 0;
}

int ic_level_kernel(ic_level *L, double alpha, int want_dK) {
  if (L->have_K && L->alpha_K == alpha && (!want_dK || L->have_dK)) return IC_OK;
  if (want_dK && !L->dK && !(L->dK = malloc(L->m * L->m * sizeof(double)))) {
    L->have_K = 0;
    return IC_ENOMEM;
  }
  L->kernels++;
  int st = L->d.type->kernel_part(&L->d, alpha, L->K, want_dK ? L->dK : NULL);
  if (st) {
    L->have_K = 0;
    return st;
  }
  L->have_K = 1;
  L->have_dK = want_dK;
  L->alpha_K = alpha;
  return IC_OK;
}

int ic_level_factor(ic_level *L, double coef, double alpha) {
  if (L->have_lu && L->lu_coef == coef && L->lu_alpha == alpha) return IC_OK;
  size_t m = L->m;
  int st = ic_level_kernel(L, alpha, 0);
  if (st) return st;
  L->have_lu = 0;
  for (size_t k = 0; k < m * m; k++) L->A[k] = L->M0[k] + coef * L->K[k];
  L->factors++;
  st = ic_lu_factor(L->lu, L->A, &L->rcond);
  if (st) return st;
  L->have_lu = 1;
  L->lu_coef = coef;
  L->lu_alpha = alpha;
  return IC_OK;
}

int ic_level_solve_linear(ic_level *L, double coef, double alpha) {
  size_t m = L->m;
  int st = ic_level_factor(L, coef, alpha);
  if (st) return st;
  st = ic_lu_solve(L->lu, L->b, L->x);
  if (st) return st;
  for (size_t k = 0; k < m; k++)
    if (!isfinite(L->x[k])) return IC_ENONFINITE;
  return IC_OK;
}

double ic_level_pressure(const ic_level *L, double s) {
  return L->d.type->pressure(&L->d, L->x, s);
}

void ic_level_pressure_many(const ic_level *L, const double *s, double *p, size_t count) {
  if (L->d.type->pressure_many)
    L->d.type->pressure_many(&L->d, L->x, s, p, count);
  else
    for (size_t i = 0; i < count; i++) p[i] = L->d.type->pressure(&L->d, L->x, s[i]);
}

static double pressure_at(double s, void *p) { return ic_level_pressure(p, s); }
static void pressure_at_many(const double *s, double *p, size_t count, void *L) {
  ic_level_pressure_many(L, s, p, count);
}

double ic_level_pressure_max(const ic_level *L, double *s_at) {
  if (L->d.type->pressure_max) return L->d.type->pressure_max(&L->d, L->x, s_at);
  return ic_disc_sampled_max(pressure_at_many, pressure_at, (void *)L, s_at);
}
