/* src/level/newton.c — the full problem (load given, a0 unknown) at one resolution level.
 *
 * Unknowns u = (x_0 .. x_{m-2}, rho), rho = a0/a_H; lam = lam(rho), the punch's
 * (L->d.punch, src/punch/punch.h; doc/theory.md §3).
 * The layer parameters follow rho: alpha0 = Ahat/rho and coef = Chat rho^cpow
 * (beta0 = Bhat rho, or kappa = Khat/rho for Winkler), so
 *
 *   F(u) = (M0 + coef(rho) K(alpha0(rho))) x(u) - b,   x(u) = (u_0 .. u_{m-2}, lam(rho)),
 *
 * is the discretised equation, condition (24) and — built into every basis —
 * condition (25), as one nonlinear system of size m.
 *
 * KINSOL solves it by Newton–Krylov (SPGMR, line search).  The Jacobian is
 *
 *   J = [ A(:, 0..m-2) | lam'(rho) A(:, m-1) + (dcoef/drho K + coef dK/dalpha dalpha/drho) x ],
 *
 * plus lam(rho) dcol in the last column for a punch that is not scale-free, whose lam column
 * follows rho (dcol its derivative: ic_level_follow_rho, solver.c).
 *
 * applied exactly by jtimes (the matrices are assembled anyway).  The
 * preconditioner is J without the alpha0/beta0 coupling of the last column,
 * i.e. the dense block A(rho) with its lam column scaled by lam'(rho), applied through
 * UMFPACK's factors of A(rho) itself (symbolic analysis once per level): those of the
 * linear solve that gives Newton its start, so a level that starts from the level
 * before factors once (full_psetup).  It differs from J by a rank-one term, so SPGMR
 * converges in about two iterations where it is current; KINSOL renews it every 10
 * Newton iterations, and a few more Krylov iterations cost far less than a
 * factorisation.
 *
 * The independent second path (solver.nonlinear = bracket) solves the scalar
 * equation lam(rho) = Lambda(Ahat/rho, Chat rho^cpow) by Brent's method (GSL)
 * over linear solves.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include "impcontact.h"
#include "nonlinear/kinsol_driver.h"
#include "level/solver.h"


typedef struct {
  ic_level *L;
  ic_scaling sc;
  double *pcol; /* m: the last column of the preconditioner's E (full_psetup) */
  char *msg;
  size_t msglen;
  char kinsol_msg[IC_KINSOL_MSG_LEN];
} full_data;

static double coef_of(const ic_scaling *sc, double rho) { return sc->Chat * pow(rho, sc->cpow); }
static double alpha_of(const ic_scaling *sc, double rho) { return sc->Ahat / rho; }

static double lam_of(const ic_level *L, double rho) { return ic_punch_lam(&L->d.punch, rho); }
static double dlam_of(const ic_level *L, double rho) { return ic_punch_dlam(&L->d.punch, rho); }

/* x(u) into L->work. */
static void expand(const ic_level *L, const double *u, double *x) {
  memcpy(x, u, (L->m - 1) * sizeof(double));
  x[L->m - 1] = lam_of(L, u[L->m - 1]);
}

static int assemble_at(full_data *fd, double rho, int want_dK) {
  ic_level *L = fd->L;
  if (!(rho > 0) || !isfinite(rho)) return 1; /* recoverable: KINSOL backtracks */
  int st = ic_level_follow_rho(L, rho);
  if (st) return st == IC_ENOCONV ? 1 : -1;
  return ic_level_kernel(L, alpha_of(&fd->sc, rho), want_dK) ? -1 : 0;
}

static int full_residual(N_Vector uu, N_Vector ff, void *data) {
  full_data *fd = data;
  ic_level *L = fd->L;
  size_t m = L->m;
  double *u = N_VGetArrayPointer(uu), *f = N_VGetArrayPointer(ff), *x = L->work;
  double rho = u[m - 1];
  /* With dK: KINSOL asks for J v at every point whose residual it accepts, unless that
   * point is its last, and assembling K and dK together costs far less than twice.  A point
   * within 1e-7 of the last assembly (Newton's last step, where the residual meets the
   * tolerance: the step after it would be some 1e-14) gets K alone; should KINSOL go on
   * from it, J v assembles K and dK there (ic_level_kernel). */
  double alpha = alpha_of(&fd->sc, rho);
  int last = L->have_K && fabs(alpha - L->alpha_K) <= 1e-7 * alpha;
  int st = assemble_at(fd, rho, !last);
  if (st) return st;
  double coef = coef_of(&fd->sc, rho);
  expand(L, u, x);
  for (size_t i = 0; i < m; i++) f[i] = -L->b[i];
  for (size_t j = 0; j < m; j++) {
    const double *c0 = L->M0 + j * m, *ck = L->K + j * m;
    double xj = x[j];
    if (xj == 0.0) continue;
    for (size_t i = 0; i < m; i++) f[i] += (c0[i] + coef * ck[i]) * xj;
  }
  for (size_t i = 0; i < m; i++)
    if (!isfinite(f[i])) return 1;
  return 0;
}

static int full_jtimes(N_Vector vv, N_Vector Jv, N_Vector uu, ic_sunbool *new_u, void *data) {
  full_data *fd = data;
  ic_level *L = fd->L;
  size_t m = L->m;
  (void)new_u;
  double *u = N_VGetArrayPointer(uu), *v = N_VGetArrayPointer(vv), *jv = N_VGetArrayPointer(Jv);
  double rho = u[m - 1];
  int st = assemble_at(fd, rho, 1);
  if (st) return st;
  double coef = coef_of(&fd->sc, rho), alpha = alpha_of(&fd->sc, rho);
  double dcoef = fd->sc.cpow * coef / rho, dalpha = -alpha / rho, dlam = dlam_of(L, rho);
  double *x = L->work;
  expand(L, u, x);
  memset(jv, 0, m * sizeof(double));
  for (size_t j = 0; j < m; j++) {
    const double *c0 = L->M0 + j * m, *ck = L->K + j * m, *cd = L->dK + j * m;
    double vj = j == m - 1 ? dlam * v[j] : v[j];
    double xr = x[j] * v[m - 1]; /* coupling through alpha0 and coef */
    for (size_t i = 0; i < m; i++)
      jv[i] += (c0[i] + coef * ck[i]) * vj + (dcoef * ck[i] + coef * dalpha * cd[i]) * xr;
  }
  if (L->dcol) {
    double w = lam_of(L, rho) * v[m - 1];
    for (size_t i = 0; i < m; i++) jv[i] += L->dcol[i] * w;
  }
  return 0;
}

/* The preconditioner P = J without the coupling through alpha0 and coef: A(rho) with its
 * lam column times lam'(rho), plus lam(rho) dcol there for a punch that is not scale-free.
 * It is factored as P = A E, with E the identity but for its last column
 * c = lam' e_{m-1} + A^{-1} (lam dcol): the factors of A are those of the linear solve, so
 * the first setup of a level, at the start width, factors nothing (ic_level_factor). */
static int full_psetup(N_Vector uu, N_Vector us, N_Vector ff, N_Vector fs, void *data) {
  full_data *fd = data;
  ic_level *L = fd->L;
  size_t m = L->m;
  (void)us, (void)ff, (void)fs;
  double rho = N_VGetArrayPointer(uu)[m - 1], *c = fd->pcol;
  int st = assemble_at(fd, rho, 0);
  if (st) return st;
  st = ic_level_factor(L, coef_of(&fd->sc, rho), alpha_of(&fd->sc, rho));
  if (st) return st == IC_ESING ? 1 : -1;
  memset(c, 0, m * sizeof(double));
  if (L->dcol) {
    double lam = lam_of(L, rho), *w = L->work;
    for (size_t i = 0; i < m; i++) w[i] = lam * L->dcol[i];
    if (ic_lu_solve_unrefined(L->lu, w, c)) return 1;
  }
  c[m - 1] += dlam_of(L, rho);
  return c[m - 1] != 0.0 && isfinite(c[m - 1]) ? 0 : 1; /* P singular: E is */
}

/* P^{-1} v = E^{-1} A^{-1} v: y = A^{-1} v, then t_{m-1} = y_{m-1} / c_{m-1} and
 * t_j = y_j - c_j t_{m-1}. */
static int full_psolve(N_Vector uu, N_Vector us, N_Vector ff, N_Vector fs, N_Vector vv,
                       void *data) {
  full_data *fd = data;
  ic_level *L = fd->L;
  size_t m = L->m;
  (void)uu, (void)us, (void)ff, (void)fs;
  double *v = N_VGetArrayPointer(vv), *y = L->work + m, *c = fd->pcol;
  if (ic_lu_solve_unrefined(L->lu, v, y)) return 1;
  double t = y[m - 1] / c[m - 1];
  for (size_t j = 0; j + 1 < m; j++) v[j] = y[j] - c[j] * t;
  v[m - 1] = t;
  return 0;
}

/* One KINSOL run from u (in L->x form: x[m-1] = rho on entry and exit). */
static int kinsol_run(full_data *fd, SUNContext ctx, double *rho_io, ic_nonlinear_stats *stats) {
  ic_level *L = fd->L;
  size_t m = L->m;
  double *u = malloc(3 * m * sizeof(double)), *fs = u ? u + m : NULL, *last = u ? u + 2 * m : NULL;
  if (!u) return IC_ENOMEM;
  memcpy(u, L->x, m * sizeof(double));
  u[m - 1] = *rho_io;
  /* each equation scaled by the size of its terms at the start (row sums of |M0| + coef |K|
   * against |x|) */
  double rho0 = *rho_io, coef = coef_of(&fd->sc, rho0), lam0 = lam_of(L, rho0);
  if (assemble_at(fd, rho0, 1) != 0) { /* dK too: the first J v is at rho0 */
    free(u);
    return IC_ENOMEM;
  }
  for (size_t i = 0; i < m; i++) {
    double t = fabs(L->b[i]);
    for (size_t j = 0; j < m; j++) {
      double xj = j == m - 1 ? lam0 : L->x[j];
      t += fabs((L->M0[i + j * m] + coef * L->K[i + j * m]) * xj);
    }
    fs[i] = 1.0 / (t > 1e-300 ? t : 1.0);
  }
  /* Krylov space of 5, restarted up to 3 times: the preconditioner (full_psetup) is renewed
   * every 10 Newton iterations (KINSOL's default), and SPGMR needs 1 to 5 iterations per step
   * (2 where the preconditioner is current: J P^{-1} is then the identity plus rank one);
   * Newton's steps are exact all the same (jtimes is), and a level that starts from the
   * level before converges in one or two steps, so it factors once, at its start. */
  ic_newton_system sys = {.n = m, .residual = full_residual, .psetup = full_psetup, .psolve = full_psolve,
                          .jtimes = full_jtimes, .data = fd, .fscale = fs, .positive = m - 1,
                          .krylov_dim = 5, .krylov_restarts = 3, .max_setup_calls = 10, .eta = 1e-8,
                          .kinsol_msg = fd->kinsol_msg};
  int flag, st = ic_newton_solve(&sys, ctx, u, last, stats, &flag);
  if (st == IC_EUNSUP) {
    snprintf(fd->msg, fd->msglen, "KINSOL could not be set up");
    st = IC_ENOCONV;
  } else if (st == IC_ENOCONV) {
    snprintf(fd->msg, fd->msglen, "Newton–Krylov failed (KINSOL flag %d): %s%s%s%s", flag,
             ic_kinsol_sentence(flag), fd->kinsol_msg[0] ? " [KINSOL: " : "", fd->kinsol_msg,
             fd->kinsol_msg[0] ? "]" : "");
    *rho_io = last[m - 1]; /* the last iterate, for a polish */
  } else if (st == IC_OK) {
    memcpy(L->x, u, m * sizeof(double));
    *rho_io = u[m - 1];
    L->x[m - 1] = lam_of(L, u[m - 1]);
  }
  free(u);
  return st;
}

static int solve_bracket_from(ic_level *L, const ic_scaling *sc, double rho0, double d,
                              double *rho_io, ic_nonlinear_stats *stats, char *msg,
                              size_t msglen);

/* The linear solve at rho that gives Newton its initial pressure.  K is assembled with dK
 * here: kinsol_run's first residual and J v are at the same rho and need dK, and
 * assembling K alone first would assemble K twice at every level. */
static int start_linear(ic_level *L, const ic_scaling *sc, double rho) {
  int st = ic_level_follow_rho(L, rho);
  if (st == IC_OK) st = ic_level_kernel(L, alpha_of(sc, rho), 1);
  if (st == IC_OK) st = ic_level_solve_linear(L, coef_of(sc, rho), alpha_of(sc, rho));
  return st;
}

/* One step of the continuation in load: the scene's scaling at sigma = 10^t. */
typedef struct {
  full_data *fd;
  ic_level *L;
  const ic_scaling *sc;
  SUNContext ctx;
  ic_nonlinear_stats *stats;
  double rho; /* the last solved step's */
} load_step;

static int load_solve(double t, int first, void *data) {
  load_step *ls = data;
  double sigma = pow(10.0, t), r = ls->rho;
  ic_scaling s2 = *ls->sc;
  s2.Ahat = ls->sc->Ahat / sigma;
  s2.Chat = ls->sc->Chat * pow(sigma, ls->sc->cpow);
  ls->fd->sc = s2;
  int st = first ? start_linear(ls->L, &s2, r) : IC_OK;
  if (st == IC_OK) st = kinsol_run(ls->fd, ls->ctx, &r, ls->stats);
  if (st == IC_OK) ls->rho = r;
  return st;
}

static int solve_kinsol(ic_level *L, const ic_scaling *sc, double *rho_io,
                        ic_nonlinear_stats *stats, char *msg, size_t msglen) {
  full_data fd = {.L = L, .sc = *sc, .msg = msg, .msglen = msglen};
  SUNContext ctx = NULL;
  if (!(fd.pcol = malloc(L->m * sizeof(double)))) return IC_ENOMEM;
  if (SUNContext_Create(IC_SUN_COMM_NULL, &ctx) != 0) {
    free(fd.pcol);
    return IC_ENOMEM;
  }
  /* Initial pressure: the linear solve at the start width. */
  double rho = *rho_io;
  int st = start_linear(L, sc, rho);
  if (st == IC_OK) st = kinsol_run(&fd, ctx, &rho, stats);
  if (st == IC_ENOCONV && stats->fnorm < 1e-6 && rho > 0) {
    /* Stalled at the residual's rounding floor (stiff scenes: the kernel terms
     * cancel to many digits): finish the scalar equation in rho by Brent from
     * Newton's last iterate. */
    double r2 = rho;
    int b = solve_bracket_from(L, sc, rho, 1e-6, &r2, stats, msg, msglen);
    if (b == IC_OK) {
      st = IC_OK;
      rho = r2;
      stats->polished = 1;
    } else
      rho = *rho_io;
  }
  if (st == IC_ENOCONV) {
    /* Continuation in load from a Hertz-like state: a_H -> sigma a_H scales Ahat by 1/sigma
     * and Chat by sigma^cpow; sigma -> 0 (two-parameter) or sigma -> inf (Winkler) makes the
     * layer term vanish and rho -> 1.  t = log10 sigma from -+4 to 0 in steps of 1/2. */
    char first[512];
    snprintf(first, sizeof first, "%s", msg);
    load_step ls = {.fd = &fd, .L = L, .sc = sc, .ctx = ctx, .stats = stats, .rho = 1.0};
    double from = sc->cpow > 0 ? -4.0 : 4.0;
    ic_continuation c = {.from = from, .to = 0.0, .step = -from / 8.0, .grow = 1.0, .max_halvings = 20};
    int steps;
    st = ic_continue(&c, load_solve, &ls, &steps);
    if (st == IC_OK) rho = ls.rho;
    else snprintf(msg, msglen, "%s; continuation in load also failed", first);
    stats->continuation_steps = steps;
  }
  if (st == IC_OK) *rho_io = rho;
  SUNContext_Free(&ctx);
  free(fd.pcol);
  return st;
}

typedef struct {
  ic_level *L;
  const ic_scaling *sc;
  int status;
} bracket_data;

static double bracket_f(double rho, void *p) {
  bracket_data *bd = p;
  if (bd->status) return NAN;
  bd->status = ic_level_follow_rho(bd->L, rho);
  if (!bd->status)
    bd->status = ic_level_solve_linear(bd->L, coef_of(bd->sc, rho), alpha_of(bd->sc, rho));
  if (bd->status) return NAN;
  return bd->L->x[bd->L->m - 1] - lam_of(bd->L, rho);
}

/* Brent's method on f(rho) = Lambda(rho) - lam(rho) from rho0, expanding the
 * bracket by the relative step d (times 4 each time) until f changes sign. */
static int solve_bracket_from(ic_level *L, const ic_scaling *sc, double rho0, double d,
                              double *rho_io, ic_nonlinear_stats *stats, char *msg,
                              size_t msglen) {
  bracket_data bd = {L, sc, 0};
  double lo = rho0, hi = rho0, f0 = bracket_f(rho0, &bd);
  if (bd.status) return bd.status;
  if (f0 == 0.0) {
    *rho_io = rho0;
    return IC_OK;
  }
  for (int k = 0;; k++, d *= 4.0) {
    double t = f0 > 0 ? rho0 * (1.0 + d) : rho0 / (1.0 + d); /* the root lies above / below */
    double ft = bracket_f(t, &bd);
    if (bd.status) return bd.status;
    int changed = (ft <= 0) == (f0 > 0);
    /* t is the far end; without a sign change it is the near end of the next try */
    if (f0 > 0) hi = t, lo = changed ? lo : t;
    else lo = t, hi = changed ? hi : t;
    if (changed) break;
    if (k > 40 || t > 1e8 || t < 1e-8) {
      snprintf(msg, msglen, "no bracket for a0/a_H found between 1e-8 and 1e8");
      return IC_ENOCONV;
    }
  }
  gsl_function F = {bracket_f, &bd};
  gsl_root_fsolver *rs = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!rs) return IC_ENOMEM;
  int st = gsl_root_fsolver_set(rs, &F, lo, hi);
  int it = 0, result = IC_ENOCONV;
  while (st == GSL_SUCCESS && it < 200) {
    it++;
    st = gsl_root_fsolver_iterate(rs);
    if (bd.status) break;
    double a = gsl_root_fsolver_x_lower(rs), b = gsl_root_fsolver_x_upper(rs);
    if (gsl_root_test_interval(a, b, 0.0, 1e-14) == GSL_SUCCESS) {
      result = IC_OK;
      break;
    }
  }
  double root = gsl_root_fsolver_root(rs);
  gsl_root_fsolver_free(rs);
  stats->bracket_iterations = it;
  if (bd.status) return bd.status;
  if (result != IC_OK) {
    snprintf(msg, msglen, "Brent's method did not converge in %d iterations", it);
    return result;
  }
  /* Leave the level holding the solution at the root. */
  bd.status = 0;
  bracket_f(root, &bd);
  if (bd.status) return bd.status;
  *rho_io = root;
  return IC_OK;
}

/* The independent path: lam >= 1 whenever the layer adds compliance and lam -> 1
 * as rho -> 0 or inf (doc/theory.md §2), so a bracket grows from rho = 1. */
static int solve_bracket(ic_level *L, const ic_scaling *sc, double *rho_io,
                         ic_nonlinear_stats *stats, char *msg, size_t msglen) {
  return solve_bracket_from(L, sc, 1.0, 1.0, rho_io, stats, msg, msglen);
}

int ic_level_solve_full(ic_level *L, const ic_scaling *sc, int use_bracket, double *rho_io,
                        ic_nonlinear_stats *stats, char *msg, size_t msglen) {
  int st = use_bracket ? solve_bracket(L, sc, rho_io, stats, msg, msglen)
                       : solve_kinsol(L, sc, rho_io, stats, msg, msglen);
  /* the level's punch and lam column at the answer, for the pressure and the gap check */
  if (st == IC_OK && L->dcol && (st = ic_level_follow_rho(L, *rho_io)) != IC_OK)
    snprintf(msg, msglen, "the contact half-width left the range the punch allows");
  return st;
}
