/* src/adapt/ladder.c — the adaptive solve of one scheme: levels, error estimates, the choice of n.
 *
 * Error estimate (every discretised solve).  Each quantity q (lam, a0, p_max)
 * is computed on the chosen level n and on the previous, coarser level n_c.
 * For a method of order p the error of the fine value is about
 * |q_n - q_nc| / (r^p - 1), r = n/n_c.  We use the guaranteed part of the
 * order, 0.75 p, which makes the estimate pessimistic by a small factor
 * (about 1.7 for the spectral scheme, 1.6 for the paper's) instead of
 * optimistic when the sequence is not yet in its asymptotic regime; and when
 * three levels show that the differences do not yet fall at that rate, the
 * plain difference is used (ic_estimate_order).  n grows until the estimate
 * meets solver.tol.
 *
 * Methods whose error expansion is clean (the spectral scheme: lam_n = lam +
 * c n^-4 + smaller, ratios 15.5-15.7 per doubling over n = 8..256) report the
 * Richardson-extrapolated value E_n = q_n + (q_n - q_nc)/(r^4 - 1) from the
 * last two levels, and as its estimate the full difference |E_n - E_nc| to the
 * extrapolation one level down, times 3: E converges about like n^-6, so this
 * overestimates by about 3 r^6 / ... ~ 20x at r = 1.5 (ic_estimate_richardson).
 * The pressure curve is the finest level's, not extrapolated.
 *
 * The enriched scheme (no clean expansion: its edge functions absorb the
 * leading terms, and what is left converges like n^-7 to n^-9 with
 * pre-asymptotic steps at small alpha0) solves pairs n_c = n - 4 < n and
 * reports q_n with 3 |q_n - q_nc|, checked against the level before
 * (diff_estimate) and floored at its rounding level (ic_estimate_pair).
 *
 * Which estimator, which n, and where the estimate holds is each scheme's policy
 * (its table, discretisation.h); this file knows no scheme by name.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "adapt/estimate.h"
#include "adapt/ladder.h"
#include "util/util.h"

/* The partner below n, never below the scheme's smallest n. */
static size_t coarse_of(const ic_disc_type *t, size_t n) {
  size_t c = t->coarse_n(n);
  return c < t->n_min ? t->n_min : c;
}

/* Relative estimate of the fine value's error from three levels
 * n_cc < n_c < n.  If the differences do not yet fall as a method of the
 * guaranteed order predicts, the sequence is pre-asymptotic and the plain
 * difference is the estimate. */
static double estimate(double fine, double coarse, double coarser, double r, double r_prev,
                       double p, size_t m) {
  double ps = 0.75 * p;
  double d = fabs(fine - coarse) / fabs(fine);
  double dp = fabs(coarse - coarser) / fabs(fine);
  double est = d / (pow(r, ps) - 1.0);
  if (dp > 0) {
    /* e(n) = C n^-ps gives d/dp = r_prev^-ps (1 - r^-ps)/(1 - r_prev^-ps) */
    double predicted = pow(r_prev, -ps) * (1.0 - pow(r, -ps)) / (1.0 - pow(r_prev, -ps));
    if (d / dp > predicted) est = d;
  }
  double floor_ = ic_rounding_floor(m);
  return est > floor_ ? est : floor_;
}

static double richardson(double fine, double coarse, double r, double p) {
  return fine + (fine - coarse) / (pow(r, p) - 1.0);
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
                            double p, double f, double tail_p, size_t m) {
  double d2 = ic_rel_diff(qc, qb, m);
  if (!na) return f * d2;
  double d1 = ic_rel_diff(qb, qa, m), a = (double)na, b = (double)nb, c = (double)nc;
  double predicted = (pow(b, -p) - pow(c, -p)) / (pow(a, -p) - pow(b, -p));
  if ((qc - qb) * (qb - qa) < 0) return f * fmax(d2, predicted * d1);
  double ratio = d2 / d1;
  /* Agreement closer than even order P_FAST predicts is an accident: two levels on a
   * plateau of the error (alpha0 = 0.3, beta0 = 10: errors 9.6e-9 at n = 15 and 1.3e-8
   * at n = 19, a pair difference of 3.1e-9).  Not less than that order's d2, then. */
  double fastest = (pow(b, -P_FAST) - pow(c, -P_FAST)) / (pow(a, -P_FAST) - pow(b, -P_FAST));
  /* converging at order p or faster: the finer level's error is the tail that order
   * tail_p <= p leaves after it, where the scheme's table asks for it */
  double tail = tail_p > 0 ? fmax(1.0, pow(c / b, tail_p) - 1.0) : 1.0;
  if (ratio < fastest) return f * fastest * d1 / tail;
  if (ratio <= predicted) return f * d2 / tail;
  if (ratio >= log(c / b) / log(b / a)) return f * (d1 + d2); /* the p -> 0 limit */
  double lo = 0.0, hi = p; /* the ratio falls as the order rises: bisect */
  for (int it = 0; it < 60; it++) {
    double mid = 0.5 * (lo + hi);
    double r = (pow(b, -mid) - pow(c, -mid)) / (pow(a, -mid) - pow(b, -mid));
    if (r > ratio) lo = mid; else hi = mid;
  }
  return f * d2 / (pow(c / b, 0.5 * (lo + hi)) - 1.0);
}

static int solve_level(ic_result *r, ic_level *L, ic_level_values *v) {
  const ic_plan *p = r->plan;
  int st;
  if (p->problem == IC_PROBLEM_SIMPLIFIED) {
    double coef = p->model == IC_MODEL_WINKLER ? p->kappa : p->beta0;
    /* a plane boundary (a punch other than the cylinder): coef = 0, and alpha0 = 0 spares every
     * scheme the kernel's assembly (K = 0: the same A = M0 + 0 K) */
    st = ic_level_solve_linear(L, coef, p->model == IC_MODEL_HERTZ ? 0.0 : p->alpha0);
    if (st) return st;
    v->lam = L->x[L->m - 1];
    v->rho = 1.0;
  } else {
    double rho = v->rho > 0 ? v->rho : 1.0; /* start from the Hertz width */
    ic_scaling sc = p->scaling;
    if (p->model == IC_MODEL_HERTZ) sc.Ahat = 0.0; /* coef = 0: no kernel to assemble, as above */
    st = ic_level_solve_full(L, &sc, p->bracket, &rho, &r->nl, r->msg, sizeof r->msg);
    r->have_nonlinear = 1;
    if (st) return st;
    v->rho = rho;
    v->lam = ic_punch_lam(&p->punch, rho);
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

/* A level at n, solved.  A scheme whose basis sits on the punch's breakpoints, in the full
 * problem with a punch that is not scale-free (the flat's corners at b/a0), is rebuilt at the
 * rho it finds until the basis's rho and the solution's agree: each rebuild is cheap against
 * the levels (its Newton starts at the answer), and the answer's dependence on where the basis
 * puts the corners is weak, so a few rounds settle it to rounding. */
static int init_and_solve(ic_result *r, const ic_disc_type *t, size_t n, ic_level *L, ic_level_values *v) {
  const ic_plan *p = r->plan;
  int follow = t->meshes_breakpoints && p->problem == IC_PROBLEM_FULL && !ic_punch_scale_free(&p->punch);
  double rho_mesh = v->rho > 0 ? v->rho : 1.0;
  for (int round = 0;; round++) {
    ic_punch at = follow ? ic_punch_at(&p->punch, rho_mesh) : p->punch;
    int st = ic_level_init(L, t, n, &at);
    if (st) return st;
    st = solve_level(r, L, v);
    if (st || !follow || fabs(v->rho - rho_mesh) <= 1e-14 * v->rho || round == 8 ||
        !ic_punch_rho_ok(&p->punch, v->rho))
      return st;
    rho_mesh = v->rho;
    ic_level_free(L);
  }
}

int ic_ladder_level(ic_ladder *ld, size_t n, ic_level_values *out, int keep) {
  ic_result *r = ld->r;
  int cached = 0;
  for (size_t i = 0; i < ld->nrec; i++)
    if (ld->rec[i].n == n) {
      *out = ld->rec[i].v;
      cached = 1;
    }
  if (cached && (!keep || (r->have_level && r->level.d.n == n))) return IC_OK;
  const ic_plan *p = r->plan;
  ic_level L;
  ic_level_values v = {.rho = ld->rho_guess};
  int st = init_and_solve(r, ld->t, n, &L, &v);
  double rcond = L.rcond;
  if (st) {
    r->rcond = rcond;
    if (st == IC_ESING && !r->msg[0])
      snprintf(r->msg, sizeof r->msg,
               "the %s system at n = %zu is singular or too ill-conditioned (rcond = %.3g); "
               "regime: %s",
               ld->t->name, n, L.rcond, regime(p));
    ic_level_free(&L);
    return st;
  }
  if (keep || !r->have_level) { /* a partner's matrices are not kept over the answer's */
    if (r->have_level) ic_level_free(&r->level);
    ic_level_keep_solution(&L);
    r->level = L;
    r->have_level = 1;
    r->rcond = rcond;
  } else
    ic_level_free(&L);
  if (!cached && ld->nrec < sizeof ld->rec / sizeof *ld->rec)
    ld->rec[ld->nrec++] = (ic_level_record){n, v, rcond};
  /* the next level starts from this one's a0, unless it is a partner solved after a
   * finer level (the guard of a pair) */
  if (r->level.d.n <= n) ld->rho_guess = v.rho;
  *out = v;
  return IC_OK;
}

/* The three levels of a triple, the finest kept for the pressure curve. */
static int solve_triple(ic_ladder *ld, size_t n, size_t nc, size_t ncc, ic_level_values *a,
                        ic_level_values *b, ic_level_values *c) {
  int st;
  if ((st = ic_ladder_level(ld, ncc, a, 0)) || (st = ic_ladder_level(ld, nc, b, 0)) ||
      (st = ic_ladder_level(ld, n, c, 1)))
    return st;
  return IC_OK;
}

/* A punch whose f is not analytic (punch.h: smooth) breaks the schemes' error expansions:
 * the wedge's a0 converges like n^-2, a power law of exponent 1.5 like n^-2.5 (its p_max
 * like n^-0.5), the flat punch's a0 and p_max like n^-2 with oscillations.  The estimate
 * then rests on the order the three levels show (diff_estimate), times 3, and the finest
 * level is reported as it is (no extrapolation at an order it does not have). */
static int rough_estimate(ic_ladder *ld, size_t n, size_t nc, size_t ncc, const ic_level_values *a,
                          const ic_level_values *b, const ic_level_values *c) {
  ic_result *r = ld->r;
  if (ic_punch_smooth(&r->plan->punch)) return 0;
  /* order 2 at most (the wedge's and the flat punch's a0), factor 3: the flat punch's errors
   * change sign and size with where |s| = b/a0 falls between the nodes (a0 at n = 41, 62,
   * 93: -3.4e-5, +2.0e-6, +1.0e-5 against n = 4096) */
  double q = fmin(ld->t->order, 2.0), f = 3.0;
  size_t m = r->level.m;
  r->est_lam = diff_estimate(c->lam, b->lam, a->lam, ncc, nc, n, q, f, 0.0, m);
  r->est_a0 = diff_estimate(c->rho, b->rho, a->rho, ncc, nc, n, q, f, 0.0, m);
  r->est_pmax = diff_estimate(c->pmax / c->rho, b->pmax / b->rho, a->pmax / a->rho, ncc, nc, n, q, f, 0.0, m);
  /* The ladder's level before the triple as a guard: the flat punch's error changes sign
   * with where |s| = b/a0 falls between the nodes, so a triple of close n can agree by
   * accident (plane boundary, b/R = 0.02, n = 2048: a0 off by 1.9e-8 against the closed
   * form, the triple 910, 1365, 2048 estimates 2.5e-9; the level before, n = 710, is 1.5e-7
   * away).  The estimate is not less than f times what that difference says of the error
   * at order q, d / ((n/n_prev)^q - 1) (6e-8 there; a steady order, the wedge's, gives
   * about the triple's own estimate). */
  const ic_level_values *prev = NULL;
  size_t nprev = 0;
  for (size_t i = 0; i < ld->nrec; i++)
    if (ld->rec[i].n < ncc && ld->rec[i].n > nprev) nprev = ld->rec[i].n, prev = &ld->rec[i].v;
  if (prev) {
    double w = f / (pow((double)n / (double)nprev, q) - 1.0);
    r->est_lam = fmax(r->est_lam, w * ic_rel_diff(c->lam, prev->lam, m));
    r->est_a0 = fmax(r->est_a0, w * ic_rel_diff(c->rho, prev->rho, m));
    r->est_pmax = fmax(r->est_pmax, w * ic_rel_diff(c->pmax / c->rho, prev->pmax / prev->rho, m));
  }
  return 1;
}

/* The triple's levels, and a rough punch's estimate from them: IC_OK to go on with the
 * scheme's own estimate, -1 when rough_estimate has settled it (*reported = the finest
 * level), else the solve's failure. */
static int triple_or_rough(ic_ladder *ld, size_t n, size_t nc, size_t ncc, ic_level_values *a,
                           ic_level_values *b, ic_level_values *c, ic_level_values *reported) {
  int st = solve_triple(ld, n, nc, ncc, a, b, c);
  if (st) return st;
  if (!rough_estimate(ld, n, nc, ncc, a, b, c)) return IC_OK;
  *reported = *c;
  return -1;
}

int ic_estimate_order(ic_ladder *ld, size_t n, size_t nc, size_t ncc, ic_level_values *reported) {
  ic_result *r = ld->r;
  const ic_disc_type *t = ld->t;
  ic_level_values a, b, c;
  int st = triple_or_rough(ld, n, nc, ncc, &a, &b, &c, reported);
  if (st) return st < 0 ? IC_OK : st;
  double rr = t->ratio(n, nc), rp = t->ratio(nc, ncc), q = t->order;
  size_t m = r->level.m;
  r->est_lam = estimate(c.lam, b.lam, a.lam, rr, rp, q, m);
  r->est_a0 = estimate(c.rho, b.rho, a.rho, rr, rp, q, m);
  r->est_pmax = estimate(c.pmax / c.rho, b.pmax / b.rho, a.pmax / a.rho, rr, rp, q, m);
  *reported = c;
  return IC_OK;
}

int ic_estimate_richardson(ic_ladder *ld, size_t n, size_t nc, size_t ncc, ic_level_values *reported) {
  ic_result *r = ld->r;
  const ic_disc_type *t = ld->t;
  ic_level_values a, b, c;
  int st = triple_or_rough(ld, n, nc, ncc, &a, &b, &c, reported);
  if (st) return st < 0 ? IC_OK : st;
  double rr = t->ratio(n, nc), rp = t->ratio(nc, ncc), q = t->order;
  size_t m = r->level.m;
  ic_level_values ex = c;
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
  r->est_lam = 3.0 * ic_rel_diff(ex.lam, lam2, m);
  r->est_a0 = 3.0 * ic_rel_diff(ex.rho, rho2, m);
  r->est_pmax = 3.0 * ic_rel_diff(ex.pmax / ex.rho, pmax2 / rho2, m);
  *reported = ex;
  return IC_OK;
}

/* What solver.tol is judged by: every estimate, but p_max's only where the pressure is
 * bounded (the wedge's grows like log n at its apex: pipeline.c reports it as such). */
static double worst_estimate(const ic_result *r) {
  double e = fmax(r->est_lam, r->est_a0);
  return r->plan->peak_bounded ? fmax(e, r->est_pmax) : e;
}

/* The pair's difference estimate (levels nc < n), checked against the level before nc
 * where the ladder has one (diff_estimate), never below the rounding level.  Returns
 * whether it had that level. */
static int pair_estimate(ic_ladder *ld, size_t n, size_t nc, const ic_level_values *b,
                         const ic_level_values *c) {
  ic_result *r = ld->r;
  const ic_plan *p = r->plan;
  const ic_disc_type *t = ld->t;
  size_t m = r->level.m;
  const ic_level_record *prev = NULL;
  for (size_t i = 0; i < ld->nrec; i++)
    if (ld->rec[i].n < nc && (!prev || ld->rec[i].n > prev->n)) prev = &ld->rec[i];
  double f = t->est_factor, q = t->order;
  size_t na = prev ? prev->n : 0;
  ic_level_values pv = prev ? prev->v : *b;
  double tp = na && n >= t->n_trust ? t->tail_order : 0.0;
  r->est_lam = diff_estimate(c->lam, b->lam, pv.lam, na, nc, n, q, f, tp, m);
  r->est_a0 = diff_estimate(c->rho, b->rho, pv.rho, na, nc, n, q, f, tp, m);
  r->est_pmax = diff_estimate(c->pmax / c->rho, b->pmax / b->rho, pv.pmax / pv.rho, na, nc, n, q, f, tp, m);
  /* The edge functions are nearly dependent on the polynomial modes, more
   * so as n grows: rounding moves lam by up to ~1e-14 n^2 (measured over the
   * accuracy grid at n <= 47: 1.6e-11 at n = 43), which no difference of
   * levels reveals; more at large beta0 (3.6e-11 at beta0 = 10, n = 47, where
   * 1e-14 n^2 is 2.2e-11), the edge coefficients being larger. */
  double beta = p->problem == IC_PROBLEM_FULL ? p->scaling.Chat * c->rho : p->beta0;
  double floor_n = t->rounding ? t->rounding(n, beta) : 1e-14 * (double)n * (double)n * (1.0 + beta / 2.0);
  r->est_lam = fmax(r->est_lam, floor_n);
  r->est_a0 = fmax(r->est_a0, floor_n);
  r->est_pmax = fmax(r->est_pmax, floor_n);
  return prev != NULL;
}

int ic_estimate_pair(ic_ladder *ld, size_t n, size_t nc, size_t ncc, ic_level_values *reported) {
  ic_result *r = ld->r;
  const ic_plan *p = r->plan;
  ic_level_values a, b, c;
  int st;
  if ((st = ic_ladder_level(ld, nc, &b, 0)) || (st = ic_ladder_level(ld, n, &c, 1))) return st;
  /* A pair's estimate is checked against the level before it (diff_estimate): that
   * level is solved too where the ladder has none (the first pair, a fixed n, a warm
   * start) and the pair would be accepted; without it a pre-asymptotic pair can agree by
   * accident (alpha0 = 0.01, beta0 = 9.7 at n = 15: the pair alone gave 3.0e-6 against
   * a true error of 1.2e-5). */
  int guarded = pair_estimate(ld, n, nc, &b, &c);
  if (!guarded && ncc < nc && ncc >= ld->t->n_min &&
      (p->n_fixed || worst_estimate(r) <= p->tol)) {
    /* about to be accepted: check it against the level before after all */
    if ((st = ic_ladder_level(ld, ncc, &a, 0))) return st;
    pair_estimate(ld, n, nc, &b, &c);
  }
  *reported = c;
  return IC_OK;
}

/* Solve the levels of n's estimate (the scheme's triple or pair) and set the result's
 * values and estimates from them. */
static int ladder_step(ic_ladder *ld, size_t n) {
  ic_result *r = ld->r;
  const ic_disc_type *t = ld->t;
  size_t nc = coarse_of(t, n), ncc = coarse_of(t, nc);
  int st;
  if ((ncc >= nc && t->levels > 2) || nc >= n) { /* too coarse for partners: a value without an estimate */
    ic_level_values c;
    if ((st = ic_ladder_level(ld, n, &c, 1))) return st;
    r->have_estimate = 0;
    r->n = n;
    r->lam = c.lam, r->rho = c.rho, r->pstar_max = c.pmax, r->s_max = c.smax;
    return IC_OK;
  }
  ic_level_values ex;
  if ((st = t->estimate(ld, n, nc, ncc, &ex))) return st;
  if (r->plan->problem == IC_PROBLEM_SIMPLIFIED) r->est_a0 = 0.0;
  r->have_estimate = 1;
  r->n = n;
  r->n_prev = nc;
  r->lam = ex.lam;
  r->rho = ex.rho;
  r->pstar_max = ex.pmax;
  r->s_max = ex.smax;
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

void ic_ladder_layer(const ic_ladder *ld, double rho, double *alpha, double *beta) {
  layer_at(ld->r->plan, rho, alpha, beta);
}

static double edge_width(double alpha0, double beta0) {
  double w = 1.0;
  if (alpha0 > 0 && alpha0 < 0.5) w = sqrt(2.0 * alpha0);
  if (beta0 > 1.0 && 1.0 / sqrt(beta0) < w) w = 1.0 / sqrt(beta0);
  return w;
}

/* The smallest n whose levels the estimate may rest on at rho = a0/a_H: n theta_edge >=
 * t->resolve (the finest level of a triple or pair: doc/validation.md, "Resolving the edge
 * layer"), not below t->n_trust, and for a scheme that only samples the kernel, a node
 * spacing (about pi/n at the centre) below alpha0. */
static size_t resolve_n(const ic_plan *p, const ic_disc_type *t, double rho) {
  if (p->model != IC_MODEL_TWO_PARAMETER) return 0;
  double alpha, beta;
  layer_at(p, rho, &alpha, &beta);
  double need = t->resolve > 0 ? t->resolve / edge_width(alpha, beta) : 0.0;
  if (t->samples_kernel && M_PI / alpha > need) need = M_PI / alpha;
  if ((double)t->n_trust > need) need = (double)t->n_trust;
  if (t->n_floor && (double)t->n_floor(alpha, beta) > need) need = (double)t->n_floor(alpha, beta);
  return need > 1e9 ? (size_t)1e9 : (size_t)ceil(need);
}

/* No level up to n_max resolves the scene's layers: refuse, naming the regime. */
static int unresolved(ic_result *r, const ic_disc_type *t, size_t n_res, size_t n_max, double rho) {
  const ic_plan *p = r->plan;
  double alpha, beta;
  layer_at(p, rho, &alpha, &beta);
  snprintf(r->msg, sizeof r->msg,
           "the %s scheme needs n >= %zu to resolve %s at alpha0 = %.3g, beta0 = %.3g, beyond its "
           "largest n = %zu; regime: %s; %s",
           t->name, n_res,
           t->samples_kernel && M_PI / alpha >= (double)n_res - 1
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
static int run_fixed(ic_ladder *ld, size_t n_resolve, size_t n_max) {
  ic_result *r = ld->r;
  const ic_plan *p = r->plan;
  const ic_disc_type *t = ld->t;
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
    if ((st = ladder_step(ld, n)) || r->have_estimate) return st;
  }
  size_t nr = t->n_first;
  while (nr < n_resolve || nr <= n) nr = t->next_n(nr);
  if (nr > n_max) return ladder_step(ld, n);
  st = ladder_step(ld, nr);
  if (st) return st;
  double lam = r->lam, rho = r->rho, pm = r->pstar_max / r->rho;
  double e_lam = r->est_lam, e_a0 = r->est_a0, e_pm = r->est_pmax;
  int have = r->have_estimate;
  if ((st = ladder_step(ld, n))) return st;
  if (!have) return IC_OK;
  size_t m = r->level.m;
  double d_lam = ic_rel_diff(lam, r->lam, m) + e_lam, d_a0 = ic_rel_diff(rho, r->rho, m) + e_a0;
  double d_pm = ic_rel_diff(pm, r->pstar_max / r->rho, m) + e_pm;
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
int ic_ladder_run(ic_result *r, const ic_disc_type *t) {
  const ic_plan *p = r->plan;
  size_t n_max = p->n_max < t->n_max ? p->n_max : t->n_max;
  /* the full problem starts from the Hertz width, or from the neighbour's */
  ic_ladder ld = {.r = r, .t = t, .rho_guess = r->hint.rho > 0 ? r->hint.rho : 1.0};
  r->stages |= IC_STAGE_DISCRETISATION | IC_STAGE_LINEAR;
  if (p->problem == IC_PROBLEM_FULL) r->stages |= p->bracket ? IC_STAGE_BRACKET : IC_STAGE_NEWTON;
  size_t n_resolve = resolve_n(p, t, ld.rho_guess);
  if (p->n_fixed) return run_fixed(&ld, n_resolve, n_max);
  size_t n = t->n_first;
  if (r->hint.n > n && (!r->hint.disc || r->hint.disc == t)) n = r->hint.n;
  if (n_resolve > n_max) return unresolved(r, t, n_resolve, n_max, ld.rho_guess);
  while (n < n_resolve) n = t->next_n(n);
  if (n > n_max) n = n_max;
  for (;;) {
    int st = ladder_step(&ld, n);
    if (st) return st;
    double e = r->have_estimate ? worst_estimate(r) : INFINITY;
    /* the full problem's alpha0 and beta0 follow a0: its floor, judged again at the a0 found */
    size_t n_res = p->problem == IC_PROBLEM_FULL ? resolve_n(p, t, r->rho) : n_resolve;
    if (n < n_res) {
      if (n_res > n_max) return unresolved(r, t, n_res, n_max, r->rho);
      while (n < n_res) n = t->next_n(n);
      if (n > n_max) n = n_max;
      continue;
    }
    if (e <= p->tol) return IC_OK;
    if (n >= n_max) {
      if (n_max < p->n_max) /* the scheme's own limit, not the user's */
        snprintf(r->msg, sizeof r->msg,
                 "solver.tol = %g not met: error estimate %.3g at n = %zu, the %s scheme's largest n; "
                 "regime: %s; try solver.method = auto or spectral, or solver.tol = %g, which this n meets",
                 p->tol, e, n, t->name, regime(p), ic_tol_passing(e));
      else
        snprintf(r->msg, sizeof r->msg,
                 "solver.tol = %g not met: error estimate %.3g at n = %zu of the %s scheme "
                 "(solver.n_max = %zu); regime: %s; try a larger solver.n_max, or solver.tol = %g, which "
                 "this n meets",
                 p->tol, e, n, t->name, n_max, regime(p), ic_tol_passing(e));
      return IC_ETOL;
    }
    /* Aim at the n where the estimate would meet solver.tol, at the scheme's rate (below
     * the observed one) with its margin, at most cap times n ahead. */
    double target = t->margin * (double)n * pow(e / p->tol, 1.0 / t->rate);
    if (target > t->cap * (double)n) target = t->cap * (double)n;
    size_t nn = t->next_n(n);
    while ((double)nn < target) nn = t->next_n(nn);
    /* A pair's partner is the level below it: a target two steps up costs
     * two new levels either way, so take one step and look again (the new
     * pair's estimate also rests on closer levels). */
    if (t->one_step && nn <= t->next_n(t->next_n(n))) nn = t->next_n(n);
    n = nn > n_max ? n_max : nn;
  }
}
