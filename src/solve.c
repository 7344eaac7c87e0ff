/* src/solve.c — executes a plan: micro-geometry, parameters, Hertz or adaptive solves, checks.
 *
 * Error estimate (every discretised solve).  Each quantity q (lam, a0, p_max)
 * is computed on the chosen level n and on the previous, coarser level n_c.
 * For a method of order p the error of the fine value is about
 * |q_n - q_nc| / (r^p - 1), r = n/n_c.  We use the guaranteed part of the
 * order, 0.75 p, which makes the estimate pessimistic by a small factor
 * (about 1.7 for the spectral scheme, 1.6 for the paper's) instead of
 * optimistic when the sequence is not yet in its asymptotic regime; and when
 * three levels show that the differences do not yet fall at that rate, the
 * plain difference is used.  n grows until the estimate meets solver.tol.
 *
 * Methods whose error expansion is clean (the spectral scheme: lam_n = lam +
 * c n^-4 + smaller, ratios 15.5-15.7 per doubling over n = 8..256) report the
 * Richardson-extrapolated value E_n = q_n + (q_n - q_nc)/(r^4 - 1) from the
 * last two levels, and as its estimate the full difference |E_n - E_nc| to the
 * extrapolation one level down, times 3: E converges about like n^-6, so this
 * overestimates by about 3 r^6 / ... ~ 20x at r = 1.5.  The pressure curve is
 * the finest level's, not extrapolated.
 *
 * The enriched scheme (no clean expansion: its edge functions absorb the
 * leading terms, and what is left converges like n^-7 to n^-9 with
 * pre-asymptotic steps at small alpha0) solves pairs n_c = n - 4 < n and
 * reports q_n with 3 |q_n - q_nc|, checked against the level before
 * (diff_estimate) and floored at its rounding level.
 *
 * solver.method = auto (ic_solve_hinted): the enriched scheme inside its
 * verified range, else, or when it fails, the spectral one.
 */
#include "config.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <threads.h>

#include <gsl/gsl_errno.h>

#include "result.h"
#include "util.h"

/* GSL's error handler is one process-global pointer: switch it off once, not on every call
 * (an unsynchronised write that races with the solves of other threads). */
static once_flag ic_gsl_once = ONCE_FLAG_INIT;
static void ic_gsl_off(void) { gsl_set_error_handler_off(); }

void ic_result_warn(ic_result *r, const char *fmt, ...) {
  if (r->nwarnings >= IC_MAX_WARNINGS) return;
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  char *w = ic_strdup(buf);
  if (w) r->warnings[r->nwarnings++] = w;
}

/* Resolutions.  The paper's scheme doubles (n -> 2n+1, its nodes nest); the
 * spectral schemes grow by 3/2 along 2, 3, 5, 8, 12, 18, 27, 41, 62, 93, 140,
 * 210, ..., so that a triple's coarse levels are the sequence's previous
 * members and are reused when the ladder moves up by one.  The enriched
 * scheme converges fast enough (about n^-7) that steps of 3/2 would make the
 * difference estimate needlessly pessimistic: 8, 11, 15, 19, 23, ... (+4). */
static size_t seq_next(const ic_disc_type *t, size_t k) {
  if (t == &ic_disc_enriched) return k + (k < 11 ? 3 : 4);
  return (3 * k + 1) / 2;
}

static size_t seq_start(const ic_disc_type *t) { return t == &ic_disc_enriched ? 8 : 2; }

static size_t next_n(const ic_disc_type *t, size_t n) {
  if (t == &ic_disc_paper) return 2 * n + 1;
  size_t k = seq_start(t);
  while (k <= n) k = seq_next(t, k);
  return k;
}

static size_t first_n(const ic_disc_type *t) {
  if (t == &ic_disc_paper) return 31;
  if (t == &ic_disc_enriched) return 15; /* the pair 11, 15 */
  return t == &ic_disc_winkler ? 12 : 8;
}

/* The coarser partner of n: its predecessor in the sequence, or 2n/3 (n - 4). */
static size_t coarse_n(const ic_disc_type *t, size_t n) {
  size_t c;
  if (t == &ic_disc_paper)
    c = (n - 1) / 2;
  else {
    size_t k = seq_start(t), prev = k;
    while (k < n) prev = k, k = seq_next(t, k);
    if (k == n && prev < n)
      c = prev;
    else
      c = t == &ic_disc_enriched ? (n > 4 ? n - 4 : 0) : (2 * n) / 3;
  }
  return c < t->n_min ? t->n_min : c;
}

static double ratio(const ic_disc_type *t, size_t n, size_t nc) {
  return t == &ic_disc_paper ? (double)(n + 1) / (double)(nc + 1) : (double)n / (double)nc;
}

typedef struct {
  double lam, rho, pmax, smax;
} level_values;

/* Relative estimate of the fine value's error from two (or three) levels
 * n_cc < n_c < n.  If the differences do not yet fall as a method of the
 * guaranteed order predicts, the sequence is pre-asymptotic and the plain
 * difference is the estimate. */
static double estimate(double fine, double coarse, double coarser, int have3, double r,
                       double r_prev, double p, size_t m) {
  double ps = 0.75 * p;
  double d = fabs(fine - coarse) / fabs(fine);
  double dp = have3 ? fabs(coarse - coarser) / fabs(fine) : 0.0;
  double est = d / (pow(r, ps) - 1.0);
  if (have3 && dp > 0) {
    /* e(n) = C n^-ps gives d/dp = r_prev^-ps (1 - r^-ps)/(1 - r_prev^-ps) */
    double predicted = pow(r_prev, -ps) * (1.0 - pow(r, -ps)) / (1.0 - pow(r_prev, -ps));
    if (d / dp > predicted) est = d;
  }
  double floor_ = 1e-15 * (double)m; /* rounding in assembly and LU */
  return est > floor_ ? est : floor_;
}

static double richardson(double fine, double coarse, double r, double p) {
  return fine + (fine - coarse) / (pow(r, p) - 1.0);
}

static double rel_diff(double a, double b, size_t m) {
  double d = fabs(a - b) / fabs(a), floor_ = 1e-15 * (double)m;
  return d > floor_ ? d : floor_;
}

/* The difference estimate of a pair (levels nb < nc), with the level na < nb
 * before it as a guard (na = 0: none).  d2 = |q_c - q_b| and d1 = |q_b - q_a|.
 *  - d2 of the other sign than d1 is a crossing (large alpha0 beta0 before
 *    the asymptotic regime), which can make d2 small by accident: then not
 *    less than the d2 that order p predicts from d1.
 *  - d2/d1 above that prediction means convergence slower than order p:
 *    the effective order from the three levels, and the tail it implies;
 *    if the differences do not fall at any positive order, d1 + d2.
 * Times the safety factor f, which covers the rest of the pre-asymptotic
 * steps (tests/test_stress.c, tests/test_schemes.c). */
#define P_FAST 12.0 /* well above the enriched scheme's fastest observed rate, about n^-9 */
static double diff_estimate(double qc, double qb, double qa, size_t na, size_t nb, size_t nc,
                            double p, double f, size_t m) {
  double d2 = rel_diff(qc, qb, m);
  if (!na) return f * d2;
  double d1 = rel_diff(qb, qa, m), a = (double)na, b = (double)nb, c = (double)nc;
  double predicted = (pow(b, -p) - pow(c, -p)) / (pow(a, -p) - pow(b, -p));
  if ((qc - qb) * (qb - qa) < 0) return f * fmax(d2, predicted * d1);
  double ratio = d2 / d1;
  /* Agreement closer than even order P_FAST predicts is an accident: two levels on a
   * plateau of the error (alpha0 = 0.3, beta0 = 10: errors 9.6e-9 at n = 15 and 1.3e-8
   * at n = 19, a pair difference of 3.1e-9).  Not less than that order's d2, then. */
  double fastest = (pow(b, -P_FAST) - pow(c, -P_FAST)) / (pow(a, -P_FAST) - pow(b, -P_FAST));
  if (ratio < fastest) return f * fastest * d1;
  if (ratio <= predicted) return f * d2;
  if (ratio >= log(c / b) / log(b / a)) return f * (d1 + d2); /* the p -> 0 limit */
  double lo = 0.0, hi = p; /* the ratio falls as the order rises: bisect */
  for (int it = 0; it < 60; it++) {
    double mid = 0.5 * (lo + hi);
    double r = (pow(b, -mid) - pow(c, -mid)) / (pow(a, -mid) - pow(b, -mid));
    if (r > ratio) lo = mid; else hi = mid;
  }
  return f * d2 / (pow(c / b, 0.5 * (lo + hi)) - 1.0);
}

static int solve_level(ic_result *r, ic_level *L, level_values *v) {
  const ic_plan *p = &r->plan;
  int st;
  if (p->problem == IC_PROBLEM_SIMPLIFIED) {
    double coef = p->model == IC_MODEL_WINKLER ? p->kappa : p->beta0;
    st = ic_level_solve_linear(L, coef, p->alpha0);
    if (st) return st;
    v->lam = L->x[L->m - 1];
    v->rho = 1.0;
  } else {
    double rho = v->rho > 0 ? v->rho : 1.0; /* start from the Hertz width */
    st = ic_level_solve_full(L, &p->scaling, p->bracket, &rho, &r->nl, r->msg, sizeof r->msg);
    r->have_nonlinear = 1;
    if (st) return st;
    v->rho = rho;
    v->lam = ic_punch_lam(&L->d.punch, rho);
  }
  v->pmax = ic_level_pressure_max(L, &v->smax);
  if (!isfinite(v->lam) || !isfinite(v->pmax) || !isfinite(v->rho)) return IC_ENONFINITE;
  if (L->rcond < 1e-14) return IC_ESING;
  return IC_OK;
}

static const char *regime(const ic_plan *p) {
  if (p->model == IC_MODEL_WINKLER) return "Winkler layer";
  if (p->alpha0 > 0 && p->alpha0 <= 1e-2) return "small alpha0 (kernel boundary layer)";
  if (p->beta0 >= 1e2) return "large beta0 (edge layer, linear edge behaviour)";
  return "moderate parameters";
}

typedef struct {
  size_t n;
  level_values v;
  double rcond;
} level_record;

typedef struct {
  ic_result *r;
  level_record rec[24];
  size_t nrec;
  double rho_guess; /* warm start for the full problem: the last level's rho */
} ladder;

/* Values at resolution n, solved once; the level solved last stays in
 * r->level.  keep: n must end up in r->level (re-solved if only cached). */
static int ladder_level(ladder *ld, size_t n, level_values *out, int keep) {
  ic_result *r = ld->r;
  int cached = 0;
  for (size_t i = 0; i < ld->nrec; i++)
    if (ld->rec[i].n == n) {
      *out = ld->rec[i].v;
      cached = 1;
    }
  if (cached && (!keep || (r->have_level && r->level.d.n == n))) return IC_OK;
  const ic_plan *p = &r->plan;
  ic_level L;
  int st = ic_level_init(&L, p->disc, n, ic_punch_cylinder());
  if (st) return st;
  level_values v = {.rho = ld->rho_guess};
  st = solve_level(r, &L, &v);
  double rcond = L.rcond;
  if (st) {
    r->rcond = rcond;
    if (st == IC_ESING && !r->msg[0])
      snprintf(r->msg, sizeof r->msg,
               "the %s system at n = %zu is singular or too ill-conditioned (rcond = %.3g); "
               "regime: %s",
               p->disc->name, n, L.rcond, regime(p));
    ic_level_free(&L);
    return st;
  }
  if (keep || !r->have_level) { /* a partner's matrices are not kept over the answer's */
    if (r->have_level) ic_level_free(&r->level);
    r->level = L;
    r->have_level = 1;
    r->rcond = rcond;
  } else
    ic_level_free(&L);
  if (!cached && ld->nrec < sizeof ld->rec / sizeof *ld->rec)
    ld->rec[ld->nrec++] = (level_record){n, v, rcond};
  /* the next level starts from this one's a0, unless it is a partner solved after a
   * finer level (the guard of a pair) */
  if (r->level.d.n <= n) ld->rho_guess = v.rho;
  *out = v;
  return IC_OK;
}

/* The enriched scheme's estimate of the pair nc < n: the difference to the next coarser
 * level, checked against the level before it where the ladder has one (diff_estimate),
 * never below the rounding level.  Returns whether it had that level. */
static int pair_estimate(ladder *ld, size_t n, size_t nc, const level_values *b, const level_values *c) {
  ic_result *r = ld->r;
  const ic_plan *p = &r->plan;
  const ic_disc_type *t = p->disc;
  size_t m = r->level.m;
  const level_record *prev = NULL;
  for (size_t i = 0; i < ld->nrec; i++)
    if (ld->rec[i].n < nc && (!prev || ld->rec[i].n > prev->n)) prev = &ld->rec[i];
  double f = t->est_factor, q = t->order;
  size_t na = prev ? prev->n : 0;
  level_values pv = prev ? prev->v : *b;
  r->est_lam = diff_estimate(c->lam, b->lam, pv.lam, na, nc, n, q, f, m);
  r->est_a0 = diff_estimate(c->rho, b->rho, pv.rho, na, nc, n, q, f, m);
  r->est_pmax = diff_estimate(c->pmax / c->rho, b->pmax / b->rho, pv.pmax / pv.rho, na, nc, n, q, f, m);
  /* The edge functions are nearly dependent on the polynomial modes, more
   * so as n grows: rounding moves lam by up to ~1e-14 n^2 (measured over the
   * accuracy grid at n <= 47: 1.6e-11 at n = 43), which no difference of
   * levels reveals; more at large beta0 (3.6e-11 at beta0 = 10, n = 47, where
   * 1e-14 n^2 is 2.2e-11), the edge coefficients being larger. */
  double beta = p->problem == IC_PROBLEM_FULL ? p->scaling.Chat * c->rho : p->beta0;
  double floor_n = 1e-14 * (double)n * (double)n * (1.0 + beta / 2.0);
  r->est_lam = fmax(r->est_lam, floor_n);
  r->est_a0 = fmax(r->est_a0, floor_n);
  r->est_pmax = fmax(r->est_pmax, floor_n);
  return prev != NULL;
}

/* Solve the triple n_cc < n_c < n (ratios 1.5 for the spectral schemes, 2 for the
 * paper's; the enriched scheme's pair n_c < n) and set the result's values and
 * estimates from it. */
static int ladder_triple(ladder *ld, size_t n) {
  ic_result *r = ld->r;
  const ic_plan *p = &r->plan;
  const ic_disc_type *t = p->disc;
  size_t nc = coarse_n(t, n), ncc = coarse_n(t, nc);
  level_values a = {0}, b, c;
  int st;
  int pair = t->est_factor > 0; /* the difference estimate needs no third level */
  if ((ncc >= nc && !pair) || nc >= n) { /* too coarse for partners: a value without an estimate */
    if ((st = ladder_level(ld, n, &c, 1))) return st;
    r->have_estimate = 0;
    r->n = n;
    r->lam = c.lam, r->rho = c.rho, r->pstar_max = c.pmax, r->s_max = c.smax;
    return IC_OK;
  }
  /* A pair's estimate is checked against the level before it (diff_estimate): that
   * level is solved too where the ladder has none (the first pair, a fixed n, a warm
   * start) and the pair would be accepted; without it a pre-asymptotic pair can agree by
   * accident (alpha0 = 0.01, beta0 = 9.7 at n = 15: the pair alone gave 3.0e-6 against
   * a true error of 1.2e-5). */
  /* the finest level is the one kept for the pressure curve */
  if ((!pair && (st = ladder_level(ld, ncc, &a, 0))) || (st = ladder_level(ld, nc, &b, 0)) ||
      (st = ladder_level(ld, n, &c, 1)))
    return st;
  double rr = ratio(t, n, nc), rp = ratio(t, nc, ncc), q = t->order;
  size_t m = r->level.m;
  level_values ex = c;
  if (t->extrapolate) {
    ex.lam = richardson(c.lam, b.lam, rr, q);
    ex.rho = richardson(c.rho, b.rho, rr, q);
    ex.pmax = richardson(c.pmax, b.pmax, rr, q);
    double lam2 = richardson(b.lam, a.lam, rp, q), rho2 = richardson(b.rho, a.rho, rp, q);
    double pmax2 = richardson(b.pmax, a.pmax, rp, q);
    /* |E_n - E_nc| is in effect the error of E_nc; E_n is better by about
     * r^6 asymptotically, but before the asymptotic regime (small alpha0,
     * large beta0) by less: the factor 3 keeps the estimate above the true
     * error there (tests/test_stress.c) at the price of ~20x pessimism in
     * the asymptotic regime (tests/test_schemes.c checks <= 100x). */
    r->est_lam = 3.0 * rel_diff(ex.lam, lam2, m);
    r->est_a0 = 3.0 * rel_diff(ex.rho, rho2, m);
    r->est_pmax = 3.0 * rel_diff(ex.pmax / ex.rho, pmax2 / rho2, m);
  } else if (pair) {
    int guarded = pair_estimate(ld, n, nc, &b, &c);
    if (!guarded && ncc < nc && ncc >= t->n_min &&
        (p->n_fixed || fmax(r->est_lam, fmax(r->est_a0, r->est_pmax)) <= p->tol)) {
      /* about to be accepted: check it against the level before after all */
      if ((st = ladder_level(ld, ncc, &a, 0))) return st;
      pair_estimate(ld, n, nc, &b, &c);
    }
  } else {
    r->est_lam = estimate(c.lam, b.lam, a.lam, 1, rr, rp, q, m);
    r->est_a0 = estimate(c.rho, b.rho, a.rho, 1, rr, rp, q, m);
    r->est_pmax = estimate(c.pmax / c.rho, b.pmax / b.rho, a.pmax / a.rho, 1, rr, rp, q, m);
  }
  if (p->problem == IC_PROBLEM_SIMPLIFIED) r->est_a0 = 0.0;
  r->have_estimate = 1;
  r->n = n;
  r->n_prev = nc;
  r->lam = ex.lam;
  r->rho = ex.rho;
  r->pstar_max = ex.pmax;
  r->s_max = c.smax;
  return IC_OK;
}

/* The edge layers' angular width (s = cos theta): p* leaves its square-root edge law
 * within 1 - s ~ 1/(2 beta0) (the layer's stiffness) and, for alpha0 < 1, has a shelf
 * out to 1 - s ~ alpha0 (the kernel's range), that is within theta ~ 1/sqrt(beta0) and
 * sqrt(2 alpha0) of the ends.  Levels that do not resolve it agree with one another
 * and with Hertz, and the differences of levels say nothing of the error. */
/* alpha0 and beta0 of the scene at rho = a0/a_H (the full problem's follow a0). */
static void layer_at(const ic_plan *p, double rho, double *alpha, double *beta) {
  *alpha = p->alpha0, *beta = p->beta0;
  if (p->problem == IC_PROBLEM_FULL) *alpha = p->scaling.Ahat / rho, *beta = p->scaling.Chat * rho;
}

static double edge_width(double alpha0, double beta0) {
  double w = 1.0;
  if (alpha0 > 0 && alpha0 < 0.5) w = sqrt(2.0 * alpha0);
  if (beta0 > 1.0 && 1.0 / sqrt(beta0) < w) w = 1.0 / sqrt(beta0);
  return w;
}

/* The smallest n whose levels the estimate may rest on at rho = a0/a_H: n theta_edge >=
 * t->resolve (the finest level of a triple or pair; measured on 150 random cells,
 * alpha0 in 1e-3..1e2, beta0 in 1e-2..1e3, fixed n from 8 to 210: the spectral estimate
 * was below the true error up to n theta_edge = 4.0, and at least 15x above it from 5.3
 * on; the enriched one, with its guard level, was honest from n theta_edge = 1 on inside
 * its range), not below t->n_trust, and for a scheme that only samples the kernel, a
 * node spacing (about pi/n at the centre) below alpha0. */
static size_t resolve_n(const ic_plan *p, const ic_disc_type *t, double rho) {
  if (p->model != IC_MODEL_TWO_PARAMETER) return 0;
  double alpha, beta;
  layer_at(p, rho, &alpha, &beta);
  double need = t->resolve > 0 ? t->resolve / edge_width(alpha, beta) : 0.0;
  if (t->samples_kernel && M_PI / alpha > need) need = M_PI / alpha;
  if ((double)t->n_trust > need) need = (double)t->n_trust;
  return need > 1e9 ? (size_t)1e9 : (size_t)ceil(need);
}

/* No level up to n_max resolves the scene's layers: refuse, naming the regime. */
static int unresolved(ic_result *r, size_t n_res, size_t n_max, double rho) {
  const ic_plan *p = &r->plan;
  double alpha, beta;
  layer_at(p, rho, &alpha, &beta);
  snprintf(r->msg, sizeof r->msg,
           "the %s scheme needs n >= %zu to resolve %s at alpha0 = %.3g, beta0 = %.3g, beyond its "
           "largest n = %zu; regime: %s; %s",
           p->disc->name, n_res,
           p->disc->samples_kernel && M_PI / alpha >= (double)n_res - 1
               ? "the kernel exp(-|s-e|/alpha0), which it samples at its nodes,"
               : "the edge layers of the pressure",
           alpha, beta, n_max, regime(p),
           n_max < p->n_max ? "use solver.method = auto or spectral" : "try a larger solver.n_max");
  return IC_ETOL;
}

/* A fixed solver.n: the triple (or pair) at n, as in the ladder.  Where n does not
 * resolve the layers (resolve_n), the differences of levels below n say nothing, and
 * below n = 4 or so there are no partners at all: the estimate is then the distance
 * to a resolved solve plus that solve's own estimate, which bounds the error of the
 * fixed-n answer whatever n is. */
static int run_fixed(ladder *ld, size_t n_resolve, size_t n_max) {
  ic_result *r = ld->r;
  const ic_plan *p = &r->plan;
  const ic_disc_type *t = p->disc;
  size_t n = p->n_fixed;
  double alpha, beta;
  layer_at(p, ld->rho_guess, &alpha, &beta);
  if (t->samples_kernel && p->model == IC_MODEL_TWO_PARAMETER && (double)n < M_PI / alpha)
    ic_result_warn(r, "the %s scheme samples the kernel exp(-|s-e|/alpha0) at its nodes: at n = %zu "
                      "they do not resolve alpha0 = %.3g (n >= %.0f needed); the answer is not "
                      "trustworthy — use solver.method = auto",
                   t->name, n, alpha, ceil(M_PI / alpha));
  int st;
  if (n >= n_resolve || n_resolve > n_max) {
    /* a resolved n has its own estimate, unless too coarse for partners (n = 2, 3) */
    if ((st = ladder_triple(ld, n)) || r->have_estimate) return st;
  }
  size_t nr = first_n(t);
  while (nr < n_resolve || nr <= n) nr = next_n(t, nr);
  if (nr > n_max) return ladder_triple(ld, n);
  st = ladder_triple(ld, nr);
  if (st) return st;
  double lam = r->lam, rho = r->rho, pm = r->pstar_max / r->rho;
  double e_lam = r->est_lam, e_a0 = r->est_a0, e_pm = r->est_pmax;
  int have = r->have_estimate;
  if ((st = ladder_triple(ld, n))) return st;
  if (!have) return IC_OK;
  size_t m = r->level.m;
  double d_lam = rel_diff(lam, r->lam, m) + e_lam, d_a0 = rel_diff(rho, r->rho, m) + e_a0;
  double d_pm = rel_diff(pm, r->pstar_max / r->rho, m) + e_pm;
  if (!r->have_estimate) r->est_lam = r->est_a0 = r->est_pmax = 0.0;
  r->est_lam = fmax(r->est_lam, d_lam);
  r->est_pmax = fmax(r->est_pmax, d_pm);
  r->est_a0 = p->problem == IC_PROBLEM_SIMPLIFIED ? 0.0 : fmax(r->est_a0, d_a0);
  r->have_estimate = 1;
  if (n < n_resolve)
    ic_result_warn(r, "solver.n = %zu does not resolve the edge layers of this scene (n >= %zu for the "
                      "%s scheme): the error estimate is the difference to the solve at n = %zu plus "
                      "that solve's estimate",
                   n, n_resolve, t->name, nr);
  return IC_OK;
}

/* Automatic n: solve a triple, predict from its estimate the n at which the
 * estimate would meet solver.tol (at a rate below the observed one: 5 for
 * the extrapolated spectral values, which converge like n^-6, 0.75 p
 * otherwise), and solve the triple there; repeat until it does. */
static int run_discrete(ic_result *r) {
  const ic_plan *p = &r->plan;
  const ic_disc_type *t = p->disc;
  size_t n_max = p->n_max < t->n_max ? p->n_max : t->n_max;
  /* the full problem starts from the Hertz width, or from the neighbour's */
  ladder ld = {.r = r, .rho_guess = r->hint.rho > 0 ? r->hint.rho : 1.0};
  r->stages |= IC_STAGE_DISCRETISATION | IC_STAGE_LINEAR;
  if (p->problem == IC_PROBLEM_FULL) r->stages |= p->bracket ? IC_STAGE_BRACKET : IC_STAGE_NEWTON;
  size_t n_resolve = resolve_n(p, t, ld.rho_guess);
  if (p->n_fixed) return run_fixed(&ld, n_resolve, n_max);
  size_t n = first_n(t);
  if (r->hint.n > n && (!r->hint.disc || r->hint.disc == t)) n = r->hint.n;
  if (n_resolve > n_max) return unresolved(r, n_resolve, n_max, ld.rho_guess);
  while (n < n_resolve) n = next_n(t, n);
  if (n > n_max) n = n_max;
  for (;;) {
    int st = ladder_triple(&ld, n);
    if (st) return st;
    double e = r->have_estimate ? fmax(r->est_lam, fmax(r->est_a0, r->est_pmax)) : INFINITY;
    /* the full problem's alpha0 and beta0 follow a0: its floor, judged again at the a0 found */
    size_t n_res = p->problem == IC_PROBLEM_FULL ? resolve_n(p, t, r->rho) : n_resolve;
    if (n < n_res) {
      if (n_res > n_max) return unresolved(r, n_res, n_max, r->rho);
      while (n < n_res) n = next_n(t, n);
      if (n > n_max) n = n_max;
      continue;
    }
    if (e <= p->tol) return IC_OK;
    if (n >= n_max) {
      if (n_max < p->n_max) /* the scheme's own limit, not the user's */
        snprintf(r->msg, sizeof r->msg,
                 "solver.tol = %g not met: error estimate %.3g at n = %zu, the %s scheme's largest n; "
                 "regime: %s; try solver.method = auto or spectral, or a looser solver.tol",
                 p->tol, e, n, t->name, regime(p));
      else
        snprintf(r->msg, sizeof r->msg,
                 "solver.tol = %g not met: error estimate %.3g at n = %zu of the %s scheme "
                 "(solver.n_max = %zu); regime: %s; try a larger solver.n_max or a looser solver.tol",
                 p->tol, e, n, t->name, n_max, regime(p));
      return IC_ETOL;
    }
    /* The enriched estimate carries its safety factor 3, and the scheme
     * converges faster than its nominal order between n = 15 and 47 (about
     * n^-8): aim at that, without a margin.  A short aim costs one more
     * level (the pair reuses the finer one), a long aim two expensive ones. */
    double rate = t->extrapolate ? 5.0 : t->est_factor > 0 ? t->order + 1.0 : 0.75 * t->order;
    double margin = t->est_factor > 0 ? 1.0 : 1.1;
    double target = margin * (double)n * pow(e / p->tol, 1.0 / rate);
    double cap = t->est_factor > 0 ? 2.0 : 4.0;
    if (target > cap * (double)n) target = cap * (double)n;
    size_t nn = next_n(t, n);
    while ((double)nn < target) nn = next_n(t, nn);
    /* A pair's partner is the level below it: a target two steps up costs
     * two new levels either way, so take one step and look again (the new
     * pair's estimate also rests on closer levels). */
    if (t->est_factor > 0 && nn <= next_n(t, next_n(t, n))) nn = next_n(t, n);
    n = nn > n_max ? n_max : nn;
  }
}

static void finish_values(ic_result *r) {
  const ic_plan *p = &r->plan;
  if (p->problem == IC_PROBLEM_FULL) {
    r->alpha0 = p->scaling.Ahat / r->rho;
    if (p->model == IC_MODEL_WINKLER)
      r->kappa = p->scaling.Chat / r->rho;
    else if (p->model == IC_MODEL_TWO_PARAMETER)
      r->beta0 = p->scaling.Chat * r->rho;
  } else {
    r->alpha0 = p->alpha0;
    r->beta0 = p->beta0;
    r->kappa = p->kappa;
  }
  if (p->physical) {
    r->a_H = p->a_H;
    r->a0 = r->rho * p->a_H;
    if (p->problem == IC_PROBLEM_FULL) {
      r->P = p->P;
      r->P_H = p->P; /* a_H is the Hertz width of the same load */
    } else {
      /* a_H^2 = 2 P_H R (1-nu)/(pi mu) gives the Hertz load of the prescribed width */
      r->P_H = M_PI * p->mu * p->a_H * p->a_H / (2.0 * p->R * (1.0 - p->nu));
      r->P = r->P_H / r->lam;
    }
    r->p_max = r->pstar_max * r->P / r->a0;
    /* Hertz for the same load P (its width is a_H only in the full problem) */
    r->aH_load = sqrt(2.0 * r->P * p->R * (1.0 - p->nu) / (M_PI * p->mu));
    r->p_H_max = 2.0 * r->P / (M_PI * r->aH_load);
  }
}

/* Where the enriched scheme's estimate has been checked (tests/test_stress.c,
 * tests/test_schemes.c): below alpha0 = 0.01 its n <= 47 cannot resolve the
 * kernel's boundary layer at the edges, and above beta0 = 10 the edge layer
 * of large beta0 needs more edge terms than it has (errors stall at 1e-9 to
 * 1e-7, and rounding, amplified by the large edge coefficients, takes over).
 * For the full problem alpha0 = Ahat/rho and beta0 = Chat rho with rho =
 * a0/a_H in about [1, 1.3]. */
#define ENRICHED_ALPHA_MIN 0.01
#define ENRICHED_BETA_MAX 10.0
static int enriched_in_range(const ic_plan *p) {
  if (p->model != IC_MODEL_TWO_PARAMETER) return 1;
  double a = p->alpha0, b = p->beta0;
  if (p->problem == IC_PROBLEM_FULL) a = p->scaling.Ahat / 1.3, b = p->scaling.Chat * 1.3;
  return a >= ENRICHED_ALPHA_MIN && b <= ENRICHED_BETA_MAX;
}

int ic_solve(const ic_scene *sc, ic_result **out) { return ic_solve_hinted(sc, NULL, out); }

int ic_solve_hinted(const ic_scene *sc, const ic_hint *hint, ic_result **out) {
  ic_result *r = calloc(1, sizeof *r);
  *out = r;
  if (!r) return IC_ENOMEM;
  if (hint) r->hint = *hint;
  call_once(&ic_gsl_once, ic_gsl_off); /* library errors come back as codes, never abort() */
  double t0 = ic_clock();
  ic_plan *p = &r->plan;
  int st = ic_plan_make(sc, p, r->msg, sizeof r->msg);
  r->stages |= IC_STAGE_SCENE | IC_STAGE_PARAMETERS;
  if (st) goto fail;
  ic_plan_warn_unused(sc, p, r);
  if (p->averaging) {
    double ta = ic_clock();
    char why[700] = "";
    st = mg_averages_compute(&p->surface, &r->avg, why, sizeof why);
    if (st == IC_OK) st = mg_parameters(&r->avg, p->mu, p->lambda, &p->t, &p->k, why, sizeof why);
    r->time_microgeometry_s = ic_clock() - ta;
    r->stages |= IC_STAGE_MICROGEOMETRY;
    if (st) {
      snprintf(r->msg, sizeof r->msg, "micro-geometry: %s", why);
      goto fail;
    }
  }
  if (p->physical && p->model != IC_MODEL_HERTZ) {
    if (p->model == IC_MODEL_TWO_PARAMETER) {
      if (!(p->t > 0)) {
        p->model = IC_MODEL_WINKLER;
      }
    }
    if (p->model == IC_MODEL_TWO_PARAMETER) {
      r->ell = sqrt(2.0 * p->t / p->k);
      double c = p->mu / (4.0 * p->t * (1.0 - p->nu));
      p->alpha0 = r->ell / p->a_H;
      p->beta0 = p->a_H * c;
      p->scaling = (ic_scaling){.Ahat = r->ell / p->a_H, .Chat = p->a_H * c, .cpow = 1.0};
    } else {
      double c = p->mu / (2.0 * p->k * (1.0 - p->nu));
      p->kappa = c / p->a_H;
      p->scaling = (ic_scaling){.Ahat = 0.0, .Chat = c / p->a_H, .cpow = -1.0};
      p->disc = &ic_disc_winkler;
    }
  }
  if (p->model == IC_MODEL_HERTZ) {
    /* Plane boundary: closed form, no matrix, no Newton. */
    r->stages |= IC_STAGE_HERTZ;
    r->lam = 1.0;
    r->rho = 1.0;
    r->pstar_max = 2.0 / M_PI;
    r->s_max = 0.0;
    r->have_estimate = 1;
    r->est_lam = r->est_a0 = r->est_pmax = 0.0;
  } else {
    if (p->disc == &ic_disc_enriched && !enriched_in_range(p)) {
      if (p->method == IC_METHOD_AUTO)
        p->disc = &ic_disc_spectral;
      else
        ic_result_warn(r, "alpha0 = %.3g, beta0 = %.3g is outside the enriched scheme's range "
                          "(alpha0 >= %g, beta0 <= %g): its edge functions do not carry the kernel's "
                          "boundary layer or the large-beta0 edge layer, and its estimate may be "
                          "too small; use solver.method = auto",
                       p->problem == IC_PROBLEM_FULL ? p->scaling.Ahat : p->alpha0,
                       p->problem == IC_PROBLEM_FULL ? p->scaling.Chat : p->beta0, ENRICHED_ALPHA_MIN,
                       ENRICHED_BETA_MAX);
    }
    st = run_discrete(r);
    if (st && p->method == IC_METHOD_AUTO && p->disc == &ic_disc_enriched && !p->n_fixed &&
        !ic_status_is_input_error(st) && st != IC_ENOMEM) {
      /* Beyond the enriched scheme's range of n (extreme parameters, or a
       * tolerance near rounding): start again with the plain spectral one. */
      char first[sizeof r->msg];
      snprintf(first, sizeof first, "%s", r->msg);
      int st1 = st;
      if (r->have_level) ic_level_free(&r->level);
      r->have_level = 0;
      r->have_estimate = 0;
      r->msg[0] = '\0';
      p->disc = &ic_disc_spectral;
      st = run_discrete(r);
      if (st && st1 == IC_ETOL && first[0]) {
        /* both failed: the enriched scheme's account, which came closer */
        char second[sizeof r->msg];
        snprintf(second, sizeof second, "%s", r->msg);
        if (st == IC_ETOL && r->have_estimate)
          snprintf(r->msg, sizeof r->msg, "%.900s (the spectral fallback: estimate %.3g at n = %zu)", first,
                   fmax(r->est_lam, fmax(r->est_a0, r->est_pmax)), r->n);
        else
          snprintf(r->msg, sizeof r->msg, "%.600s (the spectral fallback: %.300s)", first, second);
      }
    }
    if (st) goto fail;
  }
  finish_values(r);
  ic_checks_run(r);
  r->time_s = ic_clock() - t0;
  double vals[] = {r->lam, r->rho, r->pstar_max, r->alpha0, r->beta0, r->kappa};
  for (size_t i = 0; i < sizeof vals / sizeof *vals; i++)
    if (!isfinite(vals[i])) {
      st = IC_ENONFINITE;
      snprintf(r->msg, sizeof r->msg, "a computed value is not finite (NaN or Inf)");
      goto fail;
    }
  r->stages |= IC_STAGE_REPORT;
  return IC_OK;
fail:
  if (!r->msg[0]) snprintf(r->msg, sizeof r->msg, "%s", ic_strerror(st));
  r->status = st;
  r->time_s = ic_clock() - t0;
  return st;
}

void ic_result_free(ic_result *r) {
  if (!r) return;
  if (r->have_level) ic_level_free(&r->level);
  ic_plan_release(&r->plan);
  for (size_t i = 0; i < r->nwarnings; i++) free(r->warnings[i]);
  free(r);
}

const char *ic_result_message(const ic_result *r) { return r ? r->msg : "out of memory"; }

const char *ic_result_method(const ic_result *r) {
  if (!r || !r->plan.disc) return "";
  return r->plan.model == IC_MODEL_HERTZ ? "closed-form" : r->plan.disc->name;
}

size_t ic_result_warning_count(const ic_result *r) { return r->nwarnings; }

const char *ic_result_warning(const ic_result *r, size_t i) {
  return i < r->nwarnings ? r->warnings[i] : NULL;
}

int ic_result_pressure(const ic_result *r, double s, double *p) {
  if (r->status) return r->status;
  if (fabs(s) >= 1.0) {
    *p = 0.0;
    return IC_OK;
  }
  *p = r->have_level ? ic_level_pressure(&r->level, s) : (2.0 / M_PI) * sqrt(1.0 - s * s);
  return IC_OK;
}

const char *ic_strerror(int status) {
  switch (status) {
  case IC_OK: return "success";
  case IC_EINVAL: return "invalid input";
  case IC_ENOMEM: return "out of memory";
  case IC_EIO: return "input/output error";
  case IC_ENOCONV: return "iteration did not converge";
  case IC_ESING: return "singular or too ill-conditioned system";
  case IC_ETOL: return "requested tolerance not met";
  case IC_ENONFINITE: return "non-finite value (NaN or Inf) computed";
  case IC_EUNSUP: return "unsupported combination of options";
  case IC_ENOTFOUND: return "no such value";
  default: return "unknown error";
  }
}

int ic_status_is_input_error(int status) {
  return status == IC_EINVAL || status == IC_EIO || status == IC_EUNSUP;
}

const char *ic_version(void) { return PACKAGE_VERSION; }
