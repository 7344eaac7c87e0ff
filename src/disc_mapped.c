/* src/disc_mapped.c — collocation in a mapped angle (MATH.md §6): the spectral scheme's
 * basis sin((2k+1) th) taken in a variable t that crowds the nodes toward both edges.
 *
 * Why: at large beta0 p* leaves its square-root edge law within 1 - s ~ 1/(2 beta0), an
 * edge layer about beta0^(-1/2) wide in th = acos s; a basis uniform in th needs n of
 * several hundred to resolve it (the spectral scheme lands on n = 473-710 at beta0 =
 * 1e3-1e4).  With
 *
 *   th = g(t) = t - (a/2) sin 2t,    g'(0) = g'(pi) = 1 - a,
 *
 * and p*(cos g(t)) = sum_{k<K} d_k sin((2k+1) t) (odd modes: p* is even, the punch
 * symmetric, ic_disc_init refuses others), the same layer is about (3/(2 a))^(1/3)
 * beta0^(-1/6) wide in t, and K of 16-32 resolves it.  Collocation at the K positive
 * zeros t_i = (2i+1) pi/(4K), s_i = cos g(t_i) (i = 0..K-1):
 *
 *   sum_k d_k [cos((2k+1) t_i) + C_k(t_i) + beta0 G_k(s_i)] - lam f(s_i) = 0,
 *   sum_k d_k N_k = 1   (24),      p*(+-1) = 0 (25, built in).
 *
 * Cauchy part.  (1/pi) PV int p*(e)/(s-e) de at s = cos g(t) is, with e = cos g(tau)
 * and Q(tau) = p*(cos g(tau)) continued as an odd 2 pi-periodic function,
 * -(1/2pi) PV int_{-pi}^{pi} Q(tau) cot((g(t) - g(tau))/2) g'(tau) dtau.  With a = 0 that
 * is the conjugate function, cos((2k+1) t) for sin((2k+1) tau) (the spectral scheme);
 * otherwise the exact image is cos((2k+1) t) plus the smooth correction
 *
 *   C_k(t) = -(1/2pi) int_{-pi}^{pi} D(t, tau) sin((2k+1) tau) dtau,
 *   D(t, tau) = cot((g(t) - g(tau))/2) g'(tau) - cot((t - tau)/2),   D(t, t) = -g''/g',
 *
 * whose integrand is analytic and periodic: the trapezoidal rule converges
 * geometrically, at a rate set by the complex zeros of g' (Im tau = acosh(1/a)/2).  It
 * depends on a and K only: computed once per K and process (geom_get).
 *
 * Kernel part.  G_k(s) = int_0^pi sin((2k+1) tau) sin(g) g' sgn(s - e) exp(-|s - e|/alpha0)
 * dtau, e = cos g(tau): product integration by the spectral scheme's sweeps (its header
 * explains them), on panels between the collocation angles, graded in e on the scale
 * alpha0 toward the kernel's jump (in t that scale is alpha0 / (sin th_i g'(t_i))).
 *
 * Normalisation (24): int p* de = int_0^pi Q(tau) sin(g(tau)) g'(tau) dtau, so N_k is the
 * same quadrature without the kernel.
 *
 * Unknowns x[0..K-1] = d_k, x[K] = lam; n = K.
 */
#include "config.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>

#include <gsl/gsl_integration.h>

#include "discretisation.h"
#include "kernel_sweeps.h"
#include "impcontact.h"
#include "ladder.h"
#include "mapped_tables.h"

#define GL_POINTS 12  /* a multiple of 4: panel_add takes nodes four at a time */
#define PANEL_CUTS 64 /* graded cuts per panel end: alpha down to 2^-64 of the width */
#define MAX_NODES ((2 * PANEL_CUTS + 2) * GL_POINTS)

/* The map parameter, one for every scene.  Measured on (alpha0, beta0) = (0.01, 1e4),
 * (10, 1e3), (0.01, 1e2), (1e-4, 1e5) against K = 64: a = 0.98 leaves an algebraic tail
 * (the edge's (1-s) log(1-s) terms, scaled by g'(0) = 1 - a) of 1e-11 relative at K = 48
 * on (0.01, 1e4); a = 0.99 about 1e-12; a = 0.995 reaches 2e-12 at K = 28 there and 7e-12
 * at K = 40 on (1e-4, 1e5), with the moderate cells (0.5, 2), (2, 2), (0.05, 5) at
 * rounding level from K = 16 to 20, as with 0.98.  Larger a narrows the Cauchy
 * correction's strip of analyticity (acosh(1/a)/2), which only costs trapezoidal nodes. */
#define MAP_A 0.995

static double map_g(double a, double t) { return t - 0.5 * a * sin(2.0 * t); }
static double map_dg(double a, double t) { return 1.0 - a * cos(2.0 * t); }

/* A quadrature node: what the sweeps need that does not depend on alpha0. */
typedef struct {
  double w;      /* weight, with the Jacobian sin(g) g' of e = cos g(tau) */
  double e;      /* cos g(tau) */
  double c2, sn; /* 2 cos(2 tau), sin(tau): the mode recurrence */
} node;

#define INV_CELLS IC_MAPPED_INV_CELLS /* the table that starts map_inverse's Newton step */

/* What depends on K alone (a is fixed): the collocation, the panels' plain nodes, the
 * normalisation and the Cauchy block of M0.  Built once per K and process (geom_get),
 * shared read-only by every level of that K in every thread. */
typedef struct {
  size_t K;
  double *s, *t;       /* collocation points and their mapped angles */
  double *bp, *ebp;    /* panel breakpoints 0, t_0, ..., t_{K-1}, pi/2 and their e */
  node *cache;         /* the panels' nodes without the alpha grading */
  size_t *off, *cnt;
  double *norm;        /* N_k of (24) */
  const double *cauchy; /* cos((2k+1) t_i) + C_k(t_i), K x K, column k: tabulated or in block */
  void *block;         /* every array above in one allocation */
} map_geom;

typedef struct {
  size_t K;
  double a;
  const map_geom *g;   /* shared, or owned (K beyond the cache) */
  map_geom *own;
  double *row, *drow;  /* sweep accumulators (K) */
  double *tau, *w;      /* scratch for a panel graded on alpha0 (MAX_NODES each): made when
                         * a kernel first needs grading, which moderate alpha0 never does */
  /* every panel's nodes for the alpha0 of the last kernel assembly: both sweeps use them */
  node *graded;
  size_t graded_cap, *goff, *gcnt;
} map_state;

/* The Gauss-Legendre rule of the panels: the same for every K, made once (tables_once).
 * g and g' at t = j pi/(2 INV_CELLS) for map_inverse, and the Cauchy blocks of the K the
 * ladder starts from, are tabulated in mapped_tables.c (generated by
 * tests/test_mapped_tables --write from ic_mapped_inverse_tables and ic_mapped_cauchy_block
 * below, and checked against them by that test): a first solve in a fresh process then
 * neither computes them nor touches fresh pages for them (MAP_A must match the table's). */
static double gl_x[GL_POINTS], gl_w[GL_POINTS];
#define inv_th ic_mapped_inv_th
#define inv_dg ic_mapped_inv_dg

double ic_mapped_parameter(void) { return MAP_A; }

void ic_mapped_inverse_tables(double *th, double *dg) {
  for (size_t j = 0; j <= INV_CELLS; j++) {
    double t = 0.5 * M_PI * (double)j / INV_CELLS;
    th[j] = map_g(MAP_A, t);
    dg[j] = map_dg(MAP_A, t);
  }
  th[INV_CELLS] = 0.5 * M_PI;
}

/* t in [0, pi/2] with g(t) = th, th in [0, pi/2]: the cubic Hermite interpolant of the
 * inverse between table points (slopes 1/g'), then one Newton step.  Measured on 2e6
 * points against four steps: with 64 cells the interpolant is off by up to 5e-5 (near t
 * = 0, where g' = 1 - a), one step by 2e-8, two by 5e-15; with 1024 cells the
 * interpolant by 9e-10 and one step by 1.3e-15, the rounding level of t where g' is
 * small.  One sincos instead of two: p* is evaluated at 300-1000 points per level. */
static double map_inverse(const map_state *st, double th) {
  size_t lo = 0, hi = INV_CELLS;
  while (hi - lo > 1) {
    size_t mid = (lo + hi) / 2;
    if (inv_th[mid] <= th) lo = mid; else hi = mid;
  }
  double h = inv_th[hi] - inv_th[lo], u = (th - inv_th[lo]) / h, cell = 0.5 * M_PI / INV_CELLS;
  double m0 = h / inv_dg[lo], m1 = h / inv_dg[hi], u2 = u * u, u3 = u2 * u;
  double t = cell * (double)lo * (2 * u3 - 3 * u2 + 1) + m0 * (u3 - 2 * u2 + u) +
             cell * (double)hi * (-2 * u3 + 3 * u2) + m1 * (u3 - u2);
  t -= (map_g(st->a, t) - th) / map_dg(st->a, t);
  return fmin(fmax(t, 0.0), 0.5 * M_PI);
}

static void geom_free(map_geom *g) {
  if (!g) return;
  free(g->block), free(g);
}

static void map_free(map_state *st) {
  geom_free(st->own);
  free(st->row), free(st->drow), free(st->graded), free(st->goff), free(st->gcnt), free(st->tau), free(st);
}

/* Two sincos per node: the double angle from tau's, then th = g(tau). */
static void node_fill(const map_state *st, const double *tau, const double *w, size_t nq, node *nd) {
  for (size_t q = 0; q < nq; q++) {
    double sn = sin(tau[q]), cs = cos(tau[q]);
    double s2 = 2.0 * sn * cs, c2 = (cs - sn) * (cs + sn);
    double th = tau[q] - 0.5 * st->a * s2;
    nd[q].w = w[q] * sin(th) * (1.0 - st->a * c2);
    nd[q].e = cos(th);
    nd[q].sn = sn;
    nd[q].c2 = 2.0 * c2;
  }
}

/* The angle tau in [0, pi/2] where cos g(tau) = e, e in [0, 1]. */
static double tau_of_e(const map_state *st, double e) {
  double th = e > 0.5 ? 2.0 * asin(sqrt(0.5 * (1.0 - e))) : acos(e);
  return map_inverse(st, th);
}

/* Nodes and weights of the panel [lo, hi] (mapped angles), graded towards both ends in e
 * on the scale alpha: sub-panels of widths alpha, 2 alpha, 4 alpha, ... from each end, so
 * that the kernel varies by at most a factor e^(2^k) over a sub-panel where it is already
 * below e^(-2^k).  Only out to FAR alpha from the ends: the sweeps add a panel with the
 * kernel's jump at one of its ends, so beyond that distance from both the kernel is below
 * e^-FAR = 1.6e-28 (and no node is made there).  The weights exclude the Jacobian
 * (node_fill adds it). */
#define FAR 64.0
static size_t panel_nodes(const map_state *st, double lo, double hi, double alpha, double *tau,
                          double *w) {
  double ea = cos(map_g(st->a, lo)), eb = cos(map_g(st->a, hi)), width = ea - eb;
  double cuts[2 * PANEL_CUTS + 2];
  size_t nc = 0;
  cuts[nc++] = lo;
  size_t gap = SIZE_MAX; /* the sub-panel beyond FAR alpha from both ends, if any */
  if (width > 4.0 * alpha) {
    double cl[PANEL_CUTS], ch[PANEL_CUTS], dist = alpha;
    size_t nl = 0;
    for (; dist < 0.5 * width && dist <= FAR * alpha && nl < PANEL_CUTS; dist *= 2.0) {
      cl[nl] = tau_of_e(st, ea - dist);
      ch[nl] = tau_of_e(st, eb + dist);
      nl++;
    }
    if (dist < 0.5 * width && nl > 0 && nl < PANEL_CUTS) gap = nl;
    for (size_t k = 0; k < nl; k++) cuts[nc++] = cl[k];
    for (size_t k = nl; k-- > 0;) cuts[nc++] = ch[k];
  }
  cuts[nc++] = hi;
  size_t n = 0;
  for (size_t c = 0; c + 1 < nc; c++) {
    double half = 0.5 * (cuts[c + 1] - cuts[c]), mid = 0.5 * (cuts[c + 1] + cuts[c]);
    if (!(half > 0) || c == gap) continue;
    for (size_t q = 0; q < GL_POINTS; q++) {
      tau[n] = mid + half * gl_x[q];
      w[n] = half * gl_w[q];
      n++;
    }
  }
  return n;
}

/* The panels between consecutive collocation angles, the end panel [0, t_0] and the
 * half panel [t_{K-1}, pi/2] to e = 0 (the integrands are even in e: tau -> pi - tau
 * leaves sin((2k+1) tau), sin g and g' unchanged), each by plain Gauss–Legendre; and
 * from the same nodes the normalisation integrals N_k, twice the half [0, pi/2]. */
static void panels_build(const map_state *st, map_geom *g) {
  size_t K = g->K;
  double tau[GL_POINTS], w[GL_POINTS];
  g->bp[0] = 0.0;
  for (size_t j = 0; j < K; j++) g->bp[j + 1] = g->t[j];
  g->bp[K + 1] = 0.5 * M_PI;
  for (size_t j = 0; j <= K + 1; j++) g->ebp[j] = cos(map_g(st->a, g->bp[j]));
  g->ebp[K + 1] = 0.0;
  size_t total = 0;
  memset(g->norm, 0, K * sizeof(double));
  for (size_t j = 0; j <= K; j++) {
    size_t nq = panel_nodes(st, g->bp[j], g->bp[j + 1], HUGE_VAL, tau, w); /* one panel, GL_POINTS */
    node *nd = g->cache + total;
    node_fill(st, tau, w, nq, nd);
    for (size_t q = 0; q < nq; q++) {
      double sc = nd[q].sn, sp = -sc;
      for (size_t k = 0; k < K; k++) {
        g->norm[k] += 2.0 * nd[q].w * sc;
        double nx = nd[q].c2 * sc - sp;
        sp = sc, sc = nx;
      }
    }
    g->off[j] = total;
    g->cnt[j] = nq;
    total += nq;
  }
}

static int cauchy_compute(const map_geom *g, double *C);

static void collocation(size_t K, double *t, double *sc) {
  for (size_t i = 0; i < K; i++) {
    t[i] = (double)(2 * i + 1) * M_PI / (double)(4 * K);
    if (sc) sc[i] = cos(map_g(MAP_A, t[i]));
  }
}

/* The Cauchy block of K at the collocation angles t: the conjugate cos((2k+1) t_i), from a
 * table of cos(j pi/(4K)), j = (2k+1)(2i+1) mod 8K, plus the correction C_k(t_i). */
static int cauchy_block(size_t K, const double *t, double *C) {
  map_geom g = {.K = K, .t = (double *)t};
  double *ct = malloc(8 * K * sizeof(double));
  if (!ct || cauchy_compute(&g, C)) {
    free(ct);
    return IC_ENOMEM;
  }
  for (size_t j = 0; j < 8 * K; j++) ct[j] = cos((double)j * M_PI / (double)(4 * K));
  for (size_t k = 0; k < K; k++)
    for (size_t i = 0; i < K; i++) C[i + k * K] = ct[((2 * k + 1) * (2 * i + 1)) % (8 * K)] + C[i + k * K];
  free(ct);
  return IC_OK;
}

int ic_mapped_cauchy_block(size_t K, double *C) {
  double *t = malloc(K * sizeof(double));
  if (!t) return IC_ENOMEM;
  collocation(K, t, NULL);
  int st = cauchy_block(K, t, C);
  free(t);
  return st;
}

static const double *cauchy_tabulated(size_t K) {
  if (ic_mapped_table_a != MAP_A) return NULL;
  for (const ic_mapped_block *b = ic_mapped_blocks; b->K; b++)
    if (b->K == K) return b->block;
  return NULL;
}

/* The geometry of K: collocation, panels, normalisation and the Cauchy block, in one
 * allocation (the block only where it is not tabulated). */
static map_geom *geom_build(const map_state *st) {
  size_t K = st->K, P = K + 1; /* panels */
  const double *tab = cauchy_tabulated(K);
  size_t nd = 2 * K + 2 * (P + 1) + K + (tab ? 0 : K * K); /* s, t, bp, ebp, norm, cauchy */
  map_geom *g = calloc(1, sizeof *g);
  if (!g) return NULL;
  /* nodes first (their alignment), then the doubles, then the counts */
  g->block = malloc(P * GL_POINTS * sizeof(node) + nd * sizeof(double) + 2 * P * sizeof(size_t));
  if (!g->block) {
    free(g);
    return NULL;
  }
  g->K = K;
  g->cache = g->block;
  double *dp = (double *)(g->cache + P * GL_POINTS);
  g->s = dp, g->t = dp + K, g->bp = g->t + K, g->ebp = g->bp + P + 1, g->norm = g->ebp + P + 1;
  double *own = g->norm + K;
  g->off = (size_t *)(own + (tab ? 0 : K * K));
  g->cnt = g->off + P;
  collocation(K, g->t, g->s);
  panels_build(st, g);
  if (!tab && cauchy_block(K, g->t, own)) {
    geom_free(g);
    return NULL;
  }
  g->cauchy = tab ? tab : own;
  return g;
}

/* The geometries of K <= CACHE_K_MAX, made once per K and process under a mutex (at K =
 * 96 the Cauchy correction alone costs about as much as the rest of a level; the nodes
 * and the normalisation cost a level 10-110 us at K = 16-64); an entry, once made, never
 * changes, and lives until the process ends.  Larger K build their own per level. */
#define CACHE_K_MAX 128
static map_geom *geom_cache[CACHE_K_MAX + 1];
static mtx_t geom_lock;
static once_flag tables_once = ONCE_FLAG_INIT;
static int tables_ok;
static void tables_init(void) {
  gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc(GL_POINTS);
  if (!gl) return;
  for (size_t q = 0; q < GL_POINTS; q++) gsl_integration_glfixed_point(-1, 1, q, &gl_x[q], &gl_w[q], gl);
  gsl_integration_glfixed_table_free(gl);
  /* map_inverse starts from the tabulated inverse: it must be this map's */
  tables_ok = ic_mapped_table_a == MAP_A && mtx_init(&geom_lock, mtx_plain) == thrd_success;
}

static int geom_get(map_state *st) {
  size_t K = st->K;
  if (K <= CACHE_K_MAX) {
    mtx_lock(&geom_lock);
    if (!geom_cache[K]) geom_cache[K] = geom_build(st);
    st->g = geom_cache[K];
    mtx_unlock(&geom_lock);
  } else
    st->g = st->own = geom_build(st);
  return st->g ? IC_OK : IC_ENOMEM;
}

static int map_init(ic_disc *d) {
  size_t K = d->n, P = K + 1; /* panels */
  call_once(&tables_once, tables_init);
  if (!tables_ok) return IC_ENOMEM;
  map_state *st = malloc(sizeof *st);
  if (!st) return IC_ENOMEM;
  memset(st, 0, sizeof *st);
  st->K = K;
  st->a = MAP_A;
  st->row = malloc(K * sizeof(double));
  st->drow = malloc(K * sizeof(double));
  st->goff = malloc(P * sizeof(size_t));
  st->gcnt = malloc(P * sizeof(size_t));
  if (!st->row || !st->drow || !st->goff || !st->gcnt || geom_get(st)) {
    map_free(st);
    return IC_ENOMEM;
  }
  d->state = st;
  d->m = K + 1;
  return IC_OK;
}

static void map_release(ic_disc *d) { map_free(d->state); }

/* cot(x/2) from cos x and sin x, by whichever half-angle form is well conditioned. */
static double cot_half(double c, double s) { return c >= 0 ? (1.0 + c) / s : s / (1.0 - c); }

/* M0[i + k m] += C_k(t_i), the Cauchy correction above, by the trapezoidal rule on the
 * grid tau_j = 2 pi j / M.  The integrand is odd in tau and even about pi/2 (with D), so
 * only j = 1 .. M/4 enter, folded: (2pi/M) sum (E(tau_j) + E(pi - tau_j)) sin((2k+1) tau_j),
 * E(tau) = D(t, tau) - D(t, -tau).  M = 4 K L with L odd keeps the grid off the
 * collocation angles; L from the strip of analyticity, so that the rule's error
 * exp(-M acosh(1/a)/2) is below rounding for the highest mode (lam unchanged to 2e-15
 * from 30 to 160 in place of the 40 below, on (0.01, 1e4) and (0.5, 2), K = 16-48). */
static int cauchy_compute(const map_geom *g, double *C) {
  size_t K = g->K, L = (size_t)ceil((40.0 / acosh(1.0 / MAP_A) + 4.0 * (double)K) / (4.0 * (double)K));
  if (L % 2 == 0) L++;
  size_t M = 4 * K * L, J = M / 4; /* folded nodes j = 1..J */
  double a = MAP_A, h = 2.0 * M_PI / (double)M;
  /* node by node: E(t_i, tau_j) for every i and sin((2k+1) tau_j) for every k, then the
   * rank-one update of C; no table of E (J K) or of the sines (M), which made the first
   * solve touch 28 KB of fresh pages per K */
  double *buf = malloc(6 * K * sizeof(double));
  if (!buf) return IC_ENOMEM;
  double *cth = buf, *sth = cth + K, *c1 = sth + K, *s1 = c1 + K, *Ej = s1 + K, *Sj = Ej + K;
  for (size_t i = 0; i < K; i++) {
    double th = map_g(a, g->t[i]);
    cth[i] = cos(th), sth[i] = sin(th), c1[i] = cos(g->t[i]), s1[i] = sin(g->t[i]);
  }
  memset(C, 0, K * K * sizeof(double));
  for (size_t j = 1; j <= J; j++) {
    double tau = h * (double)j, th = map_g(a, tau);
    double dg = map_dg(a, tau), cgj = cos(th), sgj = sin(th), ctj = cos(tau), stj = sin(tau);
    double w = j == J ? 0.5 : 1.0; /* tau = pi/2 is its own reflection */
    for (size_t i = 0; i < K; i++) {
      /* D at tau, -tau, pi - tau, tau - pi (the last is -(pi - tau)):
       * g(-tau) = -g(tau), g(pi - tau) = pi - g(tau), g' even and pi-symmetric */
      /* cos/sin of g(t) -+ g(tau) and t -+ tau, then of the pi-reflected ones */
      double cm = cth[i] * cgj + sth[i] * sgj, sm = sth[i] * cgj - cth[i] * sgj; /* g(t) - g(tau) */
      double cp = cth[i] * cgj - sth[i] * sgj, sp = sth[i] * cgj + cth[i] * sgj; /* g(t) + g(tau) */
      double um = c1[i] * ctj + s1[i] * stj, vm = s1[i] * ctj - c1[i] * stj;     /* t - tau */
      double up = c1[i] * ctj - s1[i] * stj, vp = s1[i] * ctj + c1[i] * stj;     /* t + tau */
      double d_pos = dg * cot_half(cm, sm) - cot_half(um, vm);
      double d_neg = dg * cot_half(cp, sp) - cot_half(up, vp);
      /* g(t) - g(pi - tau) = (g(t) + g(tau)) - pi: cos, sin change sign; likewise t */
      double r_pos = dg * cot_half(-cp, -sp) - cot_half(-up, -vp);
      /* g(t) - g(tau - pi) = (g(t) - g(tau)) + pi */
      double r_neg = dg * cot_half(-cm, -sm) - cot_half(-um, -vm);
      Ej[i] = w * ((d_pos - d_neg) + (r_pos - r_neg));
    }
    /* sin((2k+1) tau) by the mode recurrence */
    double sc = stj, sprev = -stj, c2 = 2.0 * (ctj - stj) * (ctj + stj);
    for (size_t k = 0; k < K; k++) {
      Sj[k] = sc;
      double nx = c2 * sc - sprev;
      sprev = sc, sc = nx;
    }
    for (size_t k = 0; k < K; k++) {
      double sk = Sj[k];
      double *Ck = C + k * K;
      for (size_t i = 0; i < K; i++) Ck[i] += Ej[i] * sk;
    }
  }
  for (size_t q = 0; q < K * K; q++) C[q] *= -h / (2.0 * M_PI);
  free(buf);
  return IC_OK;
}

static int map_constant(const ic_disc *d, double *M0, double *b) {
  const map_state *st = d->state;
  const map_geom *g = st->g;
  size_t K = st->K, m = d->m;
  memset(M0, 0, m * m * sizeof(double));
  memset(b, 0, m * sizeof(double));
  for (size_t k = 0; k < K; k++) memcpy(M0 + k * m, g->cauchy + k * K, K * sizeof(double));
  for (size_t i = 0; i < K; i++) M0[i + K * m] = -ic_punch_rhs(&d->punch, g->s[i]);
  for (size_t k = 0; k < K; k++) M0[K + k * m] = g->norm[k];
  b[K] = 1.0;
  return IC_OK;
}

/* The nodes of every panel for the kernel scale alpha: the cached ones, unless the panel
 * is wider than 4 alpha in e and must be graded on alpha. */
static int panels_for_alpha(map_state *st, double alpha) {
  size_t total = 0;
  for (size_t j = 0; j <= st->K; j++) {
    if (st->g->ebp[j] - st->g->ebp[j + 1] <= 4.0 * alpha) {
      st->gcnt[j] = 0; /* the cached nodes */
      continue;
    }
    if (!st->tau) {
      if (!(st->tau = malloc(2 * MAX_NODES * sizeof(double)))) return IC_ENOMEM;
      st->w = st->tau + MAX_NODES;
    }
    size_t nq = panel_nodes(st, st->g->bp[j], st->g->bp[j + 1], alpha, st->tau, st->w);
    if (total + nq > st->graded_cap) {
      size_t cap = 2 * (total + nq);
      node *g = realloc(st->graded, cap * sizeof(node));
      if (!g) return IC_ENOMEM;
      st->graded = g, st->graded_cap = cap;
    }
    node_fill(st, st->tau, st->w, nq, st->graded + total);
    st->goff[j] = total, st->gcnt[j] = nq;
    total += nq;
  }
  return IC_OK;
}

static const node *panel_get(const map_state *st, size_t j, size_t *nq) {
  if (!st->gcnt[j]) {
    *nq = st->g->cnt[j];
    return st->g->cache + st->g->off[j];
  }
  *nq = st->gcnt[j];
  return st->graded + st->goff[j];
}

/* acc[k] (dacc[k]) += sum_q w_q exp(-z_q/alpha) sin((2k+1) tau_q) (times z_q), z_q =
 * sign (e_q - s) >= 0, over panel j, four nodes at a time (ic_sweep_modes4). */
static void panel_add(const map_state *st, size_t j, double s, double sign, double alpha, double *acc,
                      double *dacc) {
  size_t K = st->K, nq;
  const node *nd = panel_get(st, j, &nq);
  for (size_t q = 0; q < nq; q += 4) {
    const node *n4 = nd + q;
    double z[4], w[4], dz[4], c2[4], sn[4];
    for (size_t u = 0; u < 4; u++) z[u] = fmax(sign * (n4[u].e - s), 0.0);
    /* the panel's far end for this sweep: its kernel is below e^-50 (the graded nodes
     * out to FAR alpha from the other end) */
    if (fmin(fmin(z[0], z[1]), fmin(z[2], z[3])) > 50.0 * alpha) continue;
    for (size_t u = 0; u < 4; u++) {
      w[u] = n4[u].w * exp(-z[u] / alpha);
      dz[u] = w[u] * z[u];
      c2[u] = n4[u].c2, sn[u] = n4[u].sn;
    }
    ic_sweep_modes4(K, w, dz, c2, sn, acc, dacc);
  }
}

typedef struct {
  map_state *st;
  double alpha;
} map_sweep;
static void map_panel(void *ctx, size_t j, double s, double sign, double *acc, double *dacc) {
  map_sweep *sw = ctx;
  panel_add(sw->st, j, s, sign, sw->alpha, acc, dacc);
}

/* The two sweeps of kernel_sweeps.c (the spectral scheme's) over the mapped panels. */
static int map_kernel(const ic_disc *d, double alpha0, double *K, double *dK) {
  map_state *st = d->state;
  size_t N = st->K, m = d->m;
  memset(K, 0, m * m * sizeof(double));
  if (dK) memset(dK, 0, m * m * sizeof(double));
  if (!(alpha0 > 0)) return IC_OK; /* alpha0 = 0: the kernel term vanishes */
  if (panels_for_alpha(st, alpha0)) return IC_ENOMEM;
  map_sweep sw = {st, alpha0};
  ic_kernel_sweeps(N, m, st->g->s, st->g->ebp, alpha0, map_panel, &sw, st->row, dK ? st->drow : NULL, K, dK);
  return IC_OK;
}

/* sum_k x_k sin((2k+1) t) */
static double mode_sum(const double *x, size_t K, double t) {
  double sc = sin(t), sp = -sc, c2 = 2.0 - 4.0 * sc * sc, sum = 0.0;
  for (size_t k = 0; k < K; k++) {
    sum += x[k] * sc;
    double nx = c2 * sc - sp;
    sp = sc, sc = nx;
  }
  return sum;
}

/* p* is even: its value at |s|, th = acos|s| in [0, pi/2] */
static double angle_of(double s) {
  double v = fabs(s);
  return v > 0.5 ? 2.0 * asin(sqrt(0.5 * (1.0 - v))) : acos(v);
}

static double map_pressure(const ic_disc *d, const double *x, double s) {
  const map_state *st = d->state;
  if (fabs(s) >= 1) return 0.0;
  return mode_sum(x, st->K, map_inverse(st, angle_of(s)));
}

typedef struct {
  const double *x;
  size_t K;
} modes;
static double modes_at(double t, void *p) {
  const modes *md = p;
  return mode_sum(md->x, md->K, t);
}

/* max p* in the mapped angle, where p* is a sine series (no inverse map): 8 samples per
 * mode on [0, pi/2] (16 per period of the highest), the best polished by Brent (GSL) in
 * t to 1e-10.  Where p* peaks off the centre it does so at +-s; the one reported is on
 * the side s < 0, which the sampling of s from -1 up (solver.c) finds first. */
static double map_pressure_max(const ic_disc *d, const double *x, double *s_at) {
  const map_state *st = d->state;
  size_t K = st->K, J = 8 * K, jb = J;
  double h = 0.5 * M_PI / (double)J, best = -INFINITY, tb = 0.5 * M_PI;
  for (size_t j = 1; j <= J; j++) {
    double t = j == J ? 0.5 * M_PI : h * (double)j, v = mode_sum(x, K, t);
    if (v > best) best = v, tb = t, jb = j;
  }
  if (jb < J) {
    modes md = {x, K};
    best = ic_disc_polish_max(modes_at, &md, &tb, best, tb - h, tb + h, 1e-10);
  }
  if (s_at) *s_at = jb == J ? 0.0 : -cos(map_g(st->a, tb));
  return best;
}

/* K = 12, 16, 20, ..., 32 (+4), then +8 to 64, then +16: the error falls by a factor of
 * 10-100 per step of 4 from K = 16 on (MATH §6), so steps of 3/2 would jump past the K
 * that meets the tolerance; the partner is the sequence's previous member. */
static size_t mapped_step(size_t k) { return k + (k < 32 ? 4 : k < 64 ? 8 : 16); }
static size_t mapped_next(size_t n) { return ic_seq_next_in(8, mapped_step, n); }
static size_t mapped_coarse(size_t n) {
  size_t c = ic_seq_prev_in(8, mapped_step, n);
  return c ? c : n > 4 ? n - 4 : 0;
}

/* The basis has no functions nearly dependent on one another (rcond 1e-2 to 2e-1 for
 * lam of order 1 over K = 8-64; about 1/lam for lam >> 1, whose relative rounding stays
 * at 1e-15 K): the ladder's 1e-15 m floor of a difference suffices. */
static double mapped_rounding(size_t n, double beta0) {
  (void)beta0;
  return 1e-15 * (double)n;
}

/* The same at many points: the mode sums four at a time (independent recurrences). */
static void map_pressure_many(const ic_disc *d, const double *x, const double *s, double *p, size_t count) {
  const map_state *st = d->state;
  size_t i = 0, K = st->K;
  for (; i + 4 <= count; i += 4) {
    double sc[4], sp[4], c2[4], sum[4] = {0, 0, 0, 0};
    for (size_t u = 0; u < 4; u++) {
      double v = fabs(s[i + u]) < 1 ? s[i + u] : 1.0; /* sin(g^-1(0)) = 0: p* = 0 at |s| >= 1 */
      sc[u] = sin(map_inverse(st, angle_of(v)));
      sp[u] = -sc[u];
      c2[u] = 2.0 - 4.0 * sc[u] * sc[u];
    }
    for (size_t k = 0; k < K; k++) {
      double xk = x[k];
      double n0 = c2[0] * sc[0] - sp[0], n1 = c2[1] * sc[1] - sp[1];
      double n2 = c2[2] * sc[2] - sp[2], n3 = c2[3] * sc[3] - sp[3];
      sum[0] += xk * sc[0], sum[1] += xk * sc[1], sum[2] += xk * sc[2], sum[3] += xk * sc[3];
      sp[0] = sc[0], sp[1] = sc[1], sp[2] = sc[2], sp[3] = sc[3];
      sc[0] = n0, sc[1] = n1, sc[2] = n2, sc[3] = n3;
    }
    for (size_t u = 0; u < 4; u++) p[i + u] = fabs(s[i + u]) < 1 ? sum[u] : 0.0;
  }
  for (; i < count; i++) p[i] = map_pressure(d, x, s[i]);
}

/* The estimate of one quantity from the pair nb < nc and the level na just below it
 * (relative differences d2 = |q_c - q_b|, d1 = |q_b - q_a|, each at least the rounding
 * level 1e-15 m):
 *  - d2 >= d1: the levels do not converge yet, d1 + d2 (d2 where both are at rounding);
 *  - else d2, but not less than the d2 that convergence of order P_FAST would leave from
 *    d1.  The scheme converges geometrically, with plateaus and crossings at small K (at
 *    (alpha0, beta0) = (1.1e-4, 0.38) lam is 6.6e-11 and 6.5e-11 off at K = 12 and 16,
 *    1e-13 apart; at (1e-3, 1e5) p_max is 5.2e-9 and 3.9e-9 off at K = 24 and 28): an
 *    agreement closer than that order predicts is an accident of the plateau, and no
 *    difference of the pair reveals it.
 * Times est_factor, and divided by `tail`: 1 where the estimate is of the partner's error
 * (a difference of the pair bounds the coarser level's error, not the finer's), or
 * (nc/nb)^P_FAST - 1 where it is of the finer level's (clean_regime).
 * This replaces the enriched scheme's pair rule (ic_estimate_pair), whose crossing guard
 * at order 4 (the predicted d2 at an algebraic rate, 0.27 d1 for K = 24, 32, 40) and a
 * p_max rule of d1 + d2 made the estimate 1e3-1e5 times the true error on the stiff
 * cells at tol 1e-8 (the partner is one step of 4 or 8 behind, where the error is 10-100
 * times larger).  Simulated on the level sequences (K = 4..128, the truth K = 192) of 488
 * cells (the stress matrix, the 24-scene grid, the seeded grid of tests/test_mapped.c,
 * 400 log-uniform cells of alpha0 in 1e-4..1e3, beta0 in 1e-3..1e5) with the ladder from
 * the floor up at tol 1e-6..1e-12: est_factor 2.5 never fell below the true error of lam
 * or p_max (above their rounding levels, 1e-13 and 1e-11), 2 did once. */
#define P_FAST 12.0
static double rel_diff(double a, double b, size_t m) {
  double d = fabs(a - b) / fabs(a), floor_ = 1e-15 * (double)m;
  return d > floor_ ? d : floor_;
}
static double geometric_diff(double qc, double qb, double qa, size_t na, size_t nb, size_t nc, double f,
                             double tail, size_t m) {
  double d2 = rel_diff(qc, qb, m);
  if (na >= nb) return f * d2; /* no level below the pair */
  double d1 = rel_diff(qb, qa, m), floor_ = 1e-15 * (double)m;
  if (d2 >= d1) return d1 > floor_ ? f * (d1 + d2) : f * d2; /* both at rounding: d2 */
  double a = (double)na, b = (double)nb, c = (double)nc;
  double fastest = (pow(b, -P_FAST) - pow(c, -P_FAST)) / (pow(a, -P_FAST) - pow(b, -P_FAST));
  return fmax(f * fmax(d2, fastest * d1) / tail, f * floor_);
}

/* Where the levels converge cleanly enough for the pair to speak of the finer level: the
 * cylinder on the two-parameter layer with alpha0 >= 0.01 and beta0 <= 100 (at a0 for the
 * full problem).  There, in the simulation above, the error of K fell from K = 12 on at
 * least as fast as order P_FAST from one level to the next (geometrically, by 10-100 per
 * step of 4, until rounding), crossings aside, which the rules above catch; so the error
 * of q_c is at most about max(d2, fastest d1) / ((nc/nb)^P_FAST - 1), which the estimate
 * takes times est_factor.  Over the 24-scene grid at tol 1e-10 that stops 15 of the 24
 * ladders at K = 16 instead of 20, and on those 488 cells (tol 1e-6..1e-10) it never fell
 * below the true error.  Outside it (beta0 > 100: the edge layer; alpha0 < 0.01: the
 * kernel's shelf) the simulation found plateaus where two levels agree to 1e-8 with both
 * 2.5e-7 off ((0.95, 1518) at K = 16, 20), and the division applied on every cell fell below
 * the truth on 56, 16 and 6 of the 488 at tol 1e-6, 1e-8, 1e-10; there the estimate stays the
 * partner's.  The replay is bench/estimate-sim/sim-mapped.py. */
#define CLEAN_ALPHA_MIN 0.01
#define CLEAN_BETA_MAX 100.0
static int clean_regime(const ic_ladder *ld, double rho) {
  const ic_plan *p = ld->r->plan;
  if (p->model != IC_MODEL_TWO_PARAMETER || !ic_punch_is_cylinder(&p->punch)) return 0;
  double alpha, beta;
  ic_ladder_layer(ld, rho, &alpha, &beta);
  return alpha >= CLEAN_ALPHA_MIN && beta <= CLEAN_BETA_MAX;
}

static int mapped_estimate(ic_ladder *ld, size_t n, size_t nc, size_t ncc, ic_level_values *reported) {
  ic_level_values a, b, c;
  int st;
  /* the level just below the pair (ncc), solved if the ladder skipped it: a guard further
   * down would measure a difference the pair has long left behind */
  if ((ncc < nc && (st = ic_ladder_level(ld, ncc, &a, 0))) || (st = ic_ladder_level(ld, nc, &b, 0)) ||
      (st = ic_ladder_level(ld, n, &c, 1)))
    return st;
  if (ncc >= nc) a = b;
  ic_result *r = ld->r;
  double f = ld->t->est_factor, floor_n = mapped_rounding(n, 0.0);
  double tail = clean_regime(ld, c.rho) ? pow((double)n / (double)nc, P_FAST) - 1.0 : 1.0;
  size_t m = r->level.m;
  r->est_lam = fmax(geometric_diff(c.lam, b.lam, a.lam, ncc, nc, n, f, tail, m), floor_n);
  r->est_a0 = fmax(geometric_diff(c.rho, b.rho, a.rho, ncc, nc, n, f, tail, m), floor_n);
  r->est_pmax =
      fmax(geometric_diff(c.pmax / c.rho, b.pmax / b.rho, a.pmax / a.rho, ncc, nc, n, f, tail, m), floor_n);
  *reported = c;
  return IC_OK;
}

/* At beta0 >= 3e3 the levels below K = 24 can agree with one another on a plateau of
 * p_max's error: (alpha0, beta0) = (0.084, 1.05e4) has p_max within 5e-8 at K = 12, 16,
 * 20, all 2.5e-7 off, the next level 2e-7 away.  Below alpha0 = 1e-3 lam has plateaus
 * at K = 12-16 (the shelf of width alpha0 at the edges is not yet resolved): (1.1e-4,
 * 0.38) above, (3.5e-4, 1.8) 1.9e-10 off at K = 16 with the pair 6e-11 apart, in the
 * simulation of mapped_estimate's comment 8 of the 300 random cells. */
static size_t mapped_floor(double alpha0, double beta0) {
  return beta0 >= 3e3 || alpha0 < 1e-3 ? 24 : 0;
}

/* Where its estimate has been checked (tests/test_mapped.c, the stress matrix of
 * tests/test_stress.c, 400 random cells of alpha0 in 1e-4..1e3, beta0 in 1e-3..1e5 at tol
 * 1e-6..1e-10): beyond alpha0 = 1e-4 or beta0 = 1e5 tol 1e-10 needs K of 200 and more,
 * and the estimate fell below the true error there in 3 of 60 solves. */
#define MAPPED_ALPHA_MIN 1e-4
#define MAPPED_BETA_MAX 1e5
static int mapped_applicable(const ic_disc_regime *g, char *why, size_t len) {
  if (!ic_disc_smooth_only(g, "mapped", why, len)) return 0;
  if (!g->kernel || (g->alpha_lo >= MAPPED_ALPHA_MIN && g->beta_hi <= MAPPED_BETA_MAX)) return 1;
  snprintf(why, len,
           "alpha0 = %.3g, beta0 = %.3g is outside the mapped scheme's range (alpha0 >= %g, "
           "beta0 <= %g), where its estimate has been checked; use solver.method = auto",
           g->alpha0, g->beta0, MAPPED_ALPHA_MIN, MAPPED_BETA_MAX);
  return 0;
}

/* Warm medians over the 24-scene grid as for the enriched scheme (disc_spectral.c), ms,
 * two runs side by side with it: 0.128, 0.128, 0.127 at tol 1e-6, 1e-7, 1e-8 against the
 * enriched scheme's 0.116, 0.130, 0.143, and 0.127, 0.129 at 1e-9, 1e-10 against 0.248,
 * 0.305 (its ladder stops at K = 16-20 throughout, where the enriched n climbs from 15
 * to 31).  Above tol 1e-9 it is not offered before the enriched scheme all the same: its
 * first pair (K = 12, 16) is then already at rounding on moderate scenes, and its estimate
 * up to 1e5 times the true error ((0.05, 5) at tol 1e-8: 8.4e-10 against 9e-15), beyond
 * the 100 times the test suite holds the schemes to (tests/test_schemes.c), where the
 * enriched scheme's is 4.6-12 times; there its cost is not measured (INFINITY: after the
 * enriched scheme, before the spectral one, the table's order). */
static const double mapped_cost_rows[][2] = {{1e-9, 0.127}, {1e-10, 0.129}, {1e-12, 0.195}, {1e-14, 1.0}, {0, 0}};
static double mapped_cost(const ic_disc_regime *g) {
  return g->tol > mapped_cost_rows[0][0] ? INFINITY : ic_disc_cost_from(mapped_cost_rows, g->tol);
}

/* the convergence study's rows: its ladder up to where the stiff cells converge */
static const size_t mapped_study[] = {8, 12, 16, 20, 24, 28, 32, 40, 48, 64, 80, 0};

const ic_disc_type ic_disc_mapped = {
    .name = "mapped",
    .init = map_init,
    .release = map_release,
    .constant_part = map_constant,
    .kernel_part = map_kernel,
    .pressure = map_pressure,
    .pressure_many = map_pressure_many,
    .even = 1, /* odd modes in the mapped angle, evaluated at |s| */
    .pressure_max = map_pressure_max,
    .models = IC_DISC_KERNEL,
    .winkler_form = &ic_disc_winkler,
    .automatic = 1, /* after the enriched scheme, before the spectral one (ic_schemes) */
    .n_min = 4,
    .n_max = 256,
    .n_first = 16, /* the pair 12, 16 */
    .next_n = mapped_next,
    .coarse_n = mapped_coarse,
    .ratio = ic_seq_ratio,
    .levels = 2,
    .estimate = mapped_estimate,
    .order = 4.0,
    .est_factor = 2.5,
    .rounding = mapped_rounding,
    .resolve = 0.0, /* the map resolves the edge layers (no floor in th) */
    .n_trust = 16,
    .n_floor = mapped_floor,
    .rate = 8.0,
    .margin = 1.0,
    .cap = 1.5,
    .one_step = 1,
    .applicable = mapped_applicable,
    .cost = mapped_cost,
    .study_n = mapped_study,
};
