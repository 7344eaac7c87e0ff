/* src/scheme/spectral.c — Chebyshev-U collocation with the Cauchy part exact and the
 * exponential kernel integrated against the basis (product integration),
 * reduced by the problem's symmetry.
 *
 * The punch is symmetric (ic_disc_init refuses others), so p* is even:
 * p*(s) = sqrt(1-s^2) sum_{k<K} c_k U_{2k}(s)
 * (the odd coefficients, and the paper's regularising gamma0n, vanish; doc/theory.md §4).
 * With s = cos(th), p*(cos th) = sum_k c_k sin((2k+1) th), and
 *
 *   (1/pi) PV int sqrt(1-e^2) U_j(e)/(s-e) de = T_{j+1}(s)      (exact),
 *   int p* = (pi/2) c_0                                           (24),
 *   p*(+-1) = 0                                                   (25, built in),
 *
 *   G_k(s) = int_0^pi sin(ph) sin((2k+1) ph) sgn(s - cos ph) exp(-|s - cos ph|/alpha0) dph.
 *
 * Both sides of the equation are odd in s (the right-hand side lam f(s), f
 * the punch's, src/punch/punch.h, as the slope of an even punch), so it is
 * collocated at the K positive zeros of T_{2K}, s_i = cos((2i+1) pi/(4K)) —
 * the points of the unreduced scheme of degree 2K-1, at which the Cauchy images T_1, T_3, ...
 * are discretely orthogonal (a well-conditioned Hertz block):
 *
 *   sum_k c_k [T_{2k+1}(s_i) + beta0 G_k(s_i)] - lam f(s_i) = 0,   (pi/2) c_0 = 1.
 *
 * Against the unreduced scheme this quarters the assembly and cuts the LU
 * by eight, with the same solution.
 *
 * The kernel jumps at e = s_i but is separable on either side of the jump:
 * exp(-|s - e|/alpha0) = exp(-(e - s)/alpha0) for e > s, so the part of G_k
 * from above s_i obeys
 *
 *   U_k(s_i) = exp(-(s_{i-1} - s_i)/alpha0) U_k(s_{i-1}) + (integral over [s_i, s_{i-1}]),
 *
 * and likewise the part from below, swept the other way.  Both need only
 * e >= 0: the integrands are even, so the sum over e < 0, referred to e = 0,
 * is the sum over e > 0 that the sweep from above reaches at e = 0, and the
 * sweep from below starts from it.  The panels between consecutive points
 * (angles (2j+1) pi/(4K), half a wavelength of the highest basis function)
 * are integrated by 12-point Gauss–Legendre
 * (gsl_integration_glfixed), graded geometrically towards both ends when
 * alpha0 is below the panel's width (the kernel is then a boundary layer of
 * width alpha0, doc/theory.md §4).  Every factor is at most 1, so the sweeps are
 * stable for any alpha0, and the assembly costs O(K^2) nodes-times-modes
 * instead of O(K^3) for integrating every row separately.  Every panel's
 * integrand is analytic, so the quadrature error is at rounding level; what
 * limits the convergence is the solution itself: phi = p* / sqrt(1-s^2)
 * carries (1-s) log(1-s) terms at the edges (doc/theory.md §4), so lam converges
 * like K^-4 (tests/test_schemes.c).
 *
 * The enriched scheme (ic_disc_enriched) adds three edge-singular functions
 * to the basis (enrich_values below), which carry those terms; the rest is
 * the same.  lam then converges like n^-7 to n^-9 up to n = 47.
 *
 * Resolution n (number of coefficients) = K0 polynomial modes + E edge
 * functions (E = 0 for spectral, 3 for enriched); unknowns x[0..K0-1] = c_k,
 * x[K0..n-1] the edge functions' coefficients, x[n] = lam.
 */
#include "config.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>

#include <gsl/gsl_integration.h>

#include "disc/discretisation.h"
#include "basis/kernel_sweeps.h"
#include "impcontact.h"

#define GL_POINTS 12 /* a multiple of 4: panel_add takes nodes four at a time */
#define PANEL_CUTS 64 /* graded cuts per panel end: alpha down to 2^-64 of the width */
#define END_CUTS 10   /* geometric cuts (ratio 4) towards th = 0 for the log terms */
#define N_ENRICH 3    /* edge-singular functions of the enriched scheme */
#define MAX_NODES ((2 * PANEL_CUTS + END_CUTS + 2) * GL_POINTS)

/* A quadrature node with everything the sweeps need that does not depend on alpha0. */
typedef struct {
  double w;           /* weight, with the Jacobian and sin(ph) */
  double e, c2, sn;   /* cos(ph), 2 cos(2 ph), sin(ph) */
  double E[N_ENRICH]; /* the edge-singular functions (enriched scheme) */
} node;

typedef struct {
  size_t K0, E;        /* polynomial modes and edge-singular functions; n = K0 + E */
  double *s, *th;      /* collocation points and their angles */
  double gx[GL_POINTS], gw[GL_POINTS]; /* Gauss–Legendre on [-1, 1] */
  double *row, *drow;  /* sweep accumulators (n) */
  double *bp, *ebp;    /* panel breakpoints 0, th_0, ..., th_{n-1}, pi/2 and their cosines */
  node *cache;         /* every panel's nodes without the alpha grading, */
  size_t *off, *cnt;   /* computed once per level: only exp() depends on alpha0 */
  double ph[MAX_NODES], w[MAX_NODES]; /* scratch for a panel graded on alpha0 */
  node *scratch; /* MAX_NODES (94 KB), allocated by the first assembly that grades a panel */
} spec_state;

/* The enriched scheme's edge-singular functions E_j = sqrt(1-e^2) psi_j, at
 * e = cos(ph).  Each is defined by its Cauchy image (the bounded inverse of the
 * finite Hilbert transform, psi = -H[image / sqrt(1-e^2)]), so that the image
 * stays exact and only the kernel is integrated numerically.  With
 * L(e) = log((1+e)/(1-e)) and the closed forms of int (w(e')-w(e))/(e-e') de'
 * for the polynomial parts (H[L] = (L^2 - pi^2)/(2 pi)):
 *
 *   image sqrt(1-s^2) s (1-s^2):    psi_1 = -(2e^2 - 4/3 + e(1-e^2) L)/pi
 *   image sqrt(1-s^2) s (1-s^2)^2:  psi_2 = -(-2e^4 + 10e^2/3 - 16/15 + e(1-e^2)^2 L)/pi
 *   image sqrt(1-s^2) (1-s^2)^2 L:  psi_3 = -(8/3 - 2e^2)/pi - (1-e^2)^2 (L^2 - pi^2)/(2 pi)
 *
 * They carry the leading terms (1-e) log(1-e), (1-e)^2 log(1-e) and
 * (1-e)^2 log^2(1-e) of phi = p* / sqrt(1-e^2), which the exponential kernel
 * generates at the edges (p* ~ sqrt(1-e) makes the kernel term's edge
 * behaviour (1-e)^(3/2), whose inverse Hilbert image is (1-e) log(1-e), and
 * so on).  All are even in e, like p*. */
static void enrich_values(double c, double sn, double *E) {
  double s2 = sn * sn, c2 = c * c;
  /* tan(ph/2) without cancellation on either half */
  double L = -2.0 * log(c >= 0 ? sn / (1.0 + c) : (1.0 - c) / sn);
  E[0] = -sn * (2.0 * c2 - 4.0 / 3.0 + c * s2 * L) / M_PI;
  E[1] = -sn * (-2.0 * c2 * c2 + 10.0 / 3.0 * c2 - 16.0 / 15.0 + c * s2 * s2 * L) / M_PI;
  E[2] = -sn * ((8.0 / 3.0 - 2.0 * c2) / M_PI + s2 * s2 * (L * L - M_PI * M_PI) / (2.0 * M_PI));
}

static void enrich_images(double th, double *I) {
  double c = cos(th), sn = sin(th), s2 = sn * sn;
  I[0] = sn * c * s2;
  I[1] = sn * c * s2 * s2;
  I[2] = sn * s2 * s2 * (-2.0 * log(tan(0.5 * th)));
}

static size_t panel_nodes(const spec_state *st, double a, double b, double alpha, int end_a,
                          double *ph, double *w);

/* Fill nodes from the angles and weights of panel_nodes(). */
static void node_fill(const spec_state *st, const double *ph, const double *w, size_t nq,
                      node *nd) {
  for (size_t q = 0; q < nq; q++) {
    nd[q].w = w[q];
    nd[q].e = cos(ph[q]);
    nd[q].sn = sin(ph[q]);
    nd[q].c2 = 2.0 * cos(2.0 * ph[q]);
    if (st->E) enrich_values(nd[q].e, nd[q].sn, nd[q].E);
  }
}

/* The same for an interior panel [a, a + 2 half] without grading: the nodes are
 * rotations of one another's, cos/sin(mid + half x_q) from cos/sin(half x_q). */
static void node_fill_uniform(const spec_state *st, double a, double half, const double *cq,
                              const double *sq, node *nd) {
  double mid = a + half, cm = cos(mid), sm = sin(mid);
  for (size_t q = 0; q < GL_POINTS; q++) {
    double e = cm * cq[q] - sm * sq[q], sn = sm * cq[q] + cm * sq[q];
    nd[q].w = half * st->gw[q] * sn;
    nd[q].e = e;
    nd[q].sn = sn;
    nd[q].c2 = 4.0 * e * e - 2.0;
    if (st->E) enrich_values(e, sn, nd[q].E);
  }
}

/* int E_j de = int_0^pi E_j(cos ph) sin ph dph, for (24): constants, computed
 * once per process.  E_j is even in e, so twice the half [0, pi/2], in panels
 * graded towards the log terms at ph = 0. */
static double enrich_integral[N_ENRICH];
static once_flag enrich_once = ONCE_FLAG_INIT;
static void enrich_integrals(void) {
  enum { HALF_PANELS = 4 };
  static spec_state st; /* only its Gauss–Legendre table and scratch */
  gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc(GL_POINTS);
  if (!gl) return; /* leaves zeros: the normalisation row then fails loudly (singular) */
  for (size_t q = 0; q < GL_POINTS; q++) gsl_integration_glfixed_point(-1, 1, q, &st.gx[q], &st.gw[q], gl);
  gsl_integration_glfixed_table_free(gl);
  for (size_t p = 0; p < HALF_PANELS; p++) {
    double a = 0.5 * M_PI * (double)p / HALF_PANELS, b = 0.5 * M_PI * (double)(p + 1) / HALF_PANELS;
    size_t nq = panel_nodes(&st, a, b, HUGE_VAL, p == 0, st.ph, st.w);
    for (size_t q = 0; q < nq; q++) {
      double E[N_ENRICH];
      enrich_values(cos(st.ph[q]), sin(st.ph[q]), E);
      for (size_t j = 0; j < N_ENRICH; j++) enrich_integral[j] += 2.0 * st.w[q] * E[j];
    }
  }
}

static void spec_free(spec_state *st) {
  free(st->s), free(st->th), free(st->row), free(st->drow), free(st->bp), free(st->ebp);
  free(st->cache), free(st->off), free(st->cnt), free(st->scratch), free(st);
}

static int spec_init(ic_disc *d) {
  size_t N = d->n, P = N + 1; /* panels */
  /* malloc, not calloc: ph and w (27 KB) are scratch, written before they are read, and
   * calloc's clearing would touch every page, a page fault each in a fresh process.
   * Only the part before them, and the lazily allocated node scratch, are cleared. */
  spec_state *st = malloc(sizeof *st);
  if (!st) return IC_ENOMEM;
  memset(st, 0, offsetof(spec_state, ph));
  st->scratch = NULL;
  st->E = d->type == &ic_disc_enriched ? N_ENRICH : 0;
  st->K0 = N - st->E;
  st->s = malloc(N * sizeof(double));
  st->th = malloc(N * sizeof(double));
  st->row = malloc(N * sizeof(double));
  st->drow = malloc(N * sizeof(double));
  st->bp = malloc((P + 1) * sizeof(double));
  st->ebp = malloc((P + 1) * sizeof(double));
  st->off = malloc(P * sizeof(size_t));
  st->cnt = malloc(P * sizeof(size_t));
  st->cache = malloc((P + END_CUTS) * GL_POINTS * sizeof(node));
  gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc(GL_POINTS);
  if (!st->s || !st->th || !st->row || !st->drow || !st->bp || !st->ebp || !st->off || !st->cnt ||
      !st->cache || !gl) {
    spec_free(st);
    if (gl) gsl_integration_glfixed_table_free(gl);
    return IC_ENOMEM;
  }
  for (size_t q = 0; q < GL_POINTS; q++) gsl_integration_glfixed_point(-1, 1, q, &st->gx[q], &st->gw[q], gl);
  gsl_integration_glfixed_table_free(gl);
  for (size_t i = 0; i < N; i++) {
    st->th[i] = (double)(2 * i + 1) * M_PI / (double)(4 * N);
    st->s[i] = cos(st->th[i]);
  }
  /* Panels between consecutive collocation points, the end panel [0, th_0] and
   * the half panel [th_{n-1}, pi/2] to e = 0: the integrands are even in e, so
   * the sweeps never need the half e < 0 (spec_kernel). */
  st->bp[0] = 0.0;
  for (size_t j = 0; j < N; j++) st->bp[j + 1] = st->th[j];
  st->bp[N + 1] = 0.5 * M_PI;
  for (size_t j = 0; j <= N + 1; j++) st->ebp[j] = cos(st->bp[j]);
  st->ebp[N + 1] = 0.0;
  size_t total = 0;
  double half = M_PI / (double)(4 * N), cq[GL_POINTS], sq[GL_POINTS];
  for (size_t q = 0; q < GL_POINTS; q++) cq[q] = cos(half * st->gx[q]), sq[q] = sin(half * st->gx[q]);
  for (size_t j = 0; j <= N; j++) {
    size_t nq = GL_POINTS;
    if (j == 0 || j == N) {
      /* only the singular functions need the end grading */
      nq = panel_nodes(st, st->bp[j], st->bp[j + 1], HUGE_VAL, st->E > 0 && j == 0, st->ph, st->w);
      node_fill(st, st->ph, st->w, nq, st->cache + total);
    } else
      node_fill_uniform(st, st->bp[j], half, cq, sq, st->cache + total);
    st->off[j] = total;
    st->cnt[j] = nq;
    total += nq;
  }
  if (st->E) call_once(&enrich_once, enrich_integrals);
  d->state = st;
  d->m = N + 1;
  return IC_OK;
}

static void spec_release(ic_disc *d) { spec_free(d->state); }

static int spec_constant(const ic_disc *d, double *M0, double *b) {
  const spec_state *st = d->state;
  size_t N = d->n, m = d->m, K0 = st->K0;
  memset(M0, 0, m * m * sizeof(double));
  memset(b, 0, m * sizeof(double));
  /* cos((2k+1) th_i) = cos(j pi/(4N)) with j = (2k+1)(2i+1) mod 8N: a table of
   * 8N cosines instead of K0 N, each from an exactly reduced argument */
  double *ct = malloc(8 * N * sizeof(double));
  if (!ct) return IC_ENOMEM;
  for (size_t j = 0; j < 8 * N; j++) ct[j] = cos((double)j * M_PI / (double)(4 * N));
  for (size_t k = 0; k < K0; k++)
    for (size_t i = 0; i < N; i++) M0[i + k * m] = ct[((2 * k + 1) * (2 * i + 1)) % (8 * N)];
  free(ct);
  for (size_t i = 0; i < N && st->E; i++) {
    double I[N_ENRICH];
    enrich_images(st->th[i], I);
    for (size_t j = 0; j < st->E; j++) M0[i + (K0 + j) * m] = I[j];
  }
  for (size_t i = 0; i < N; i++) M0[i + N * m] = -ic_punch_rhs(&d->punch, st->s[i]);
  M0[N + 0 * m] = M_PI / 2.0;
  for (size_t j = 0; j < st->E; j++) M0[N + (K0 + j) * m] = enrich_integral[j];
  b[N] = 1.0;
  return IC_OK;
}

static void sort_doubles(double *v, size_t n) {
  for (size_t i = 1; i < n; i++) {
    double x = v[i];
    size_t j = i;
    for (; j > 0 && v[j - 1] > x; j--) v[j] = v[j - 1];
    v[j] = x;
  }
}

/* Nodes and weights of the panel [a, b] (angles), graded towards both ends
 * in e = cos(angle) on the scale alpha: sub-panels of widths alpha, 2 alpha,
 * 4 alpha, ... from each end, so that the kernel varies by at most a factor
 * e^(2^k) over a sub-panel where it is already below e^(-2^k).  end_a: a is
 * th = 0, where the edge-singular functions carry th^4 log th; geometric cuts
 * at ratio 4 towards it keep every sub-panel's integrand analytic on a
 * neighbourhood.  The weight includes the Jacobian and
 * the sin(angle) of sqrt(1-e^2). */
static size_t panel_nodes(const spec_state *st, double a, double b, double alpha, int end_a,
                          double *ph, double *w) {
  double ea = cos(a), eb = cos(b), width = ea - eb;
  double cuts[2 * PANEL_CUTS + END_CUTS + 2];
  size_t nc = 0;
  cuts[nc++] = a;
  if (width > 4.0 * alpha) {
    double lo[PANEL_CUTS], hi[PANEL_CUTS];
    size_t nl = 0;
    for (double dist = alpha; dist < 0.5 * width && nl < PANEL_CUTS; dist *= 2.0) {
      lo[nl] = acos(ea - dist);
      hi[nl] = acos(eb + dist);
      nl++;
    }
    for (size_t k = 0; k < nl; k++) cuts[nc++] = lo[k];
    for (size_t k = nl; k-- > 0;) cuts[nc++] = hi[k];
  }
  if (end_a) {
    double f = 0.25;
    for (size_t k = 0; k < END_CUTS; k++, f *= 0.25) cuts[nc++] = a + f * (b - a);
    sort_doubles(cuts + 1, nc - 1);
  }
  cuts[nc++] = b;
  size_t n = 0;
  for (size_t c = 0; c + 1 < nc; c++) {
    double half = 0.5 * (cuts[c + 1] - cuts[c]), mid = 0.5 * (cuts[c + 1] + cuts[c]);
    if (!(half > 0)) continue;
    for (size_t q = 0; q < GL_POINTS; q++) {
      ph[n] = mid + half * st->gx[q];
      w[n] = half * st->gw[q] * sin(ph[n]);
      n++;
    }
  }
  return n;
}

/* The nodes of panel j for the kernel scale alpha: the cached ones, unless the
 * panel is wider than 4 alpha in e and must be graded on alpha. */
static const node *panel_get(spec_state *st, size_t j, double alpha, size_t *nq) {
  if (st->ebp[j] - st->ebp[j + 1] <= 4.0 * alpha) {
    *nq = st->cnt[j];
    return st->cache + st->off[j];
  }
  *nq = panel_nodes(st, st->bp[j], st->bp[j + 1], alpha, st->E > 0 && j == 0, st->ph, st->w);
  node_fill(st, st->ph, st->w, *nq, st->scratch);
  return st->scratch;
}

/* Add to acc (and dacc) panel j's contribution sum_q w_q exp(-z_q/alpha) f_k(ph_q),
 * z_q = sign (cos ph_q - s) >= 0, for the K0 modes f_k = sin((2k+1) ph) and the
 * E edge-singular functions (nq is a multiple of GL_POINTS, of 4). */
static void panel_add(spec_state *st, size_t j, double s, double sign, double alpha, double *acc,
                      double *dacc) {
  size_t K0 = st->K0, E = st->E, nq;
  const node *nd = panel_get(st, j, alpha, &nq);
  for (size_t q = 0; q < nq; q += 4) {
    const node *n4 = nd + q;
    double w[4], dz[4], c2[4], sn[4];
    for (size_t u = 0; u < 4; u++) {
      double z = fmax(sign * (n4[u].e - s), 0.0); /* z >= 0 up to rounding at the panel's own end */
      w[u] = n4[u].w * exp(-z / alpha);
      dz[u] = w[u] * z;
      c2[u] = n4[u].c2, sn[u] = n4[u].sn;
    }
    ic_sweep_modes4(K0, w, dz, c2, sn, acc, dacc);
    for (size_t i = 0; i < E; i++) {
      acc[K0 + i] += (w[0] * n4[0].E[i] + w[1] * n4[1].E[i]) + (w[2] * n4[2].E[i] + w[3] * n4[3].E[i]);
      if (dacc)
        dacc[K0 + i] += (dz[0] * n4[0].E[i] + dz[1] * n4[1].E[i]) + (dz[2] * n4[2].E[i] + dz[3] * n4[3].E[i]);
    }
  }
}

typedef struct {
  spec_state *st;
  double alpha;
} spec_sweep;
static void spec_panel(void *ctx, size_t j, double s, double sign, double *acc, double *dacc) {
  spec_sweep *sw = ctx;
  panel_add(sw->st, j, s, sign, sw->alpha, acc, dacc);
}

/* The two sweeps of kernel_sweeps.c over this level's panels. */
static int spec_kernel(const ic_disc *d, double alpha0, double *K, double *dK) {
  spec_state *st = d->state;
  size_t N = d->n, m = d->m;
  memset(K, 0, m * m * sizeof(double));
  if (dK) memset(dK, 0, m * m * sizeof(double));
  if (!(alpha0 > 0)) return IC_OK; /* alpha0 = 0: the kernel term vanishes */
  /* the graded panels' node scratch, the first time an alpha0 needs one (panel_get):
   * moderate alpha0 never does, and a level then does without its 94 KB */
  for (size_t j = 0; j <= N && !st->scratch; j++)
    if (st->ebp[j] - st->ebp[j + 1] > 4.0 * alpha0 && !(st->scratch = malloc(MAX_NODES * sizeof(node))))
      return IC_ENOMEM;
  spec_sweep sw = {st, alpha0};
  ic_kernel_sweeps(N, m, st->s, st->ebp, alpha0, spec_panel, &sw, st->row, dK ? st->drow : NULL, K, dK);
  return IC_OK;
}

static double spec_pressure(const ic_disc *d, const double *x, double s) {
  const spec_state *st = d->state;
  if (fabs(s) >= 1) return 0.0;
  /* sin((2k+1) th) at s = cos th, without the angle: sin th = sqrt((1-s)(1+s)) */
  double sn = sqrt((1.0 - s) * (1.0 + s)), c2 = 4.0 * s * s - 2.0, sc = sn, sp = -sc, sum = 0.0;
  for (size_t k = 0; k < st->K0; k++) {
    sum += x[k] * sc;
    double nx = c2 * sc - sp;
    sp = sc;
    sc = nx;
  }
  if (st->E) {
    double E[N_ENRICH];
    enrich_values(s, sn, E);
    for (size_t j = 0; j < st->E; j++) sum += x[st->K0 + j] * E[j];
  }
  return sum;
}

/* The same at many points, four at a time (independent recurrences). */
static void spec_pressure_many(const ic_disc *d, const double *x, const double *s, double *p,
                               size_t count) {
  const spec_state *st = d->state;
  size_t i = 0;
  for (; i + 4 <= count; i += 4) {
    double sn[4], c2[4], sc[4], sp[4], sum[4] = {0, 0, 0, 0};
    for (size_t u = 0; u < 4; u++) {
      double v = fabs(s[i + u]) < 1 ? s[i + u] : 0.0;
      sn[u] = sqrt((1.0 - v) * (1.0 + v));
      c2[u] = 4.0 * v * v - 2.0;
      sc[u] = sn[u], sp[u] = -sn[u];
    }
    for (size_t k = 0; k < st->K0; k++) {
      double xk = x[k];
      double n0 = c2[0] * sc[0] - sp[0], n1 = c2[1] * sc[1] - sp[1];
      double n2 = c2[2] * sc[2] - sp[2], n3 = c2[3] * sc[3] - sp[3];
      sum[0] += xk * sc[0], sum[1] += xk * sc[1], sum[2] += xk * sc[2], sum[3] += xk * sc[3];
      sp[0] = sc[0], sp[1] = sc[1], sp[2] = sc[2], sp[3] = sc[3];
      sc[0] = n0, sc[1] = n1, sc[2] = n2, sc[3] = n3;
    }
    for (size_t u = 0; u < 4; u++) {
      if (st->E && fabs(s[i + u]) < 1) {
        double E[N_ENRICH];
        enrich_values(s[i + u], sn[u], E);
        for (size_t j = 0; j < st->E; j++) sum[u] += x[st->K0 + j] * E[j];
      }
      p[i + u] = fabs(s[i + u]) < 1 ? sum[u] : 0.0;
    }
  }
  for (; i < count; i++) p[i] = spec_pressure(d, x, s[i]);
}

static const size_t spectral_study[] = {8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256, 0};

const ic_disc_type ic_disc_spectral = {
    .name = "spectral",
    .init = spec_init,
    .release = spec_release,
    .constant_part = spec_constant,
    .kernel_part = spec_kernel,
    .pressure = spec_pressure,
    .pressure_many = spec_pressure_many,
    .even = 1, /* sin((2k+1) th) and the enrichment: even in s = cos th */
    .models = IC_DISC_KERNEL,
    .winkler_form = &ic_disc_winkler,
    .automatic = 1,
    .n_min = 2,
    .n_max = 4096,
    .n_first = 8,
    .next_n = ic_seq_growth_next,
    .coarse_n = ic_seq_growth_coarse,
    .ratio = ic_seq_ratio,
    .levels = 3,
    /* lam_n = lam + c n^-4 + smaller (ratios 15.5-15.7 per doubling over n = 8..256) */
    .estimate = ic_estimate_richardson,
    .order = 4.0,
    .resolve = 6.0,
    .n_trust = 8,
    .rate = 5.0, /* the extrapolated values converge like n^-6 */
    .margin = 1.1,
    .cap = 4.0,
    .study_n = spectral_study,
    .study_reference_n = 768, /* far beyond the rows' finest n */
};

/* The enriched scheme converges fast enough (about n^-7) that steps of 3/2 would make the
 * difference estimate needlessly pessimistic: 8, 11, 15, 19, 23, ... (+4), the partner
 * the sequence's previous member (n - 4 off the sequence). */
static size_t enriched_step(size_t k) { return k + (k < 11 ? 3 : 4); }
static size_t enriched_next(size_t n) { return ic_seq_next_in(8, enriched_step, n); }
static size_t enriched_coarse(size_t n) {
  size_t c = ic_seq_prev_in(8, enriched_step, n);
  return c ? c : n > 4 ? n - 4 : 0;
}

/* Where the enriched scheme's estimate has been checked (tests/test_stress.c,
 * tests/test_schemes.c): below alpha0 = 0.01 its n <= 47 cannot resolve the
 * kernel's boundary layer at the edges, and above beta0 = 10 the edge layer
 * of large beta0 needs more edge terms than it has (errors stall at 1e-9 to
 * 1e-7, and rounding, amplified by the large edge coefficients, takes over).
 * For the full problem alpha0 = Ahat/rho and beta0 = Chat rho with rho =
 * a0/a_H in about [1, 1.3] (the pipeline passes the extremes). */
#define ENRICHED_ALPHA_MIN 0.01
#define ENRICHED_BETA_MAX 10.0
static int enriched_applicable(const ic_disc_regime *g, char *why, size_t len) {
  if (!ic_disc_smooth_only(g, "enriched", why, len)) return 0;
  if (!g->kernel || (g->alpha_lo >= ENRICHED_ALPHA_MIN && g->beta_hi <= ENRICHED_BETA_MAX)) return 1;
  snprintf(why, len,
           "alpha0 = %.3g, beta0 = %.3g is outside the enriched scheme's range "
           "(alpha0 >= %g, beta0 <= %g): its edge functions do not carry the kernel's "
           "boundary layer or the large-beta0 edge layer, and its estimate may be "
           "too small; use solver.method = auto",
           g->alpha0, g->beta0, ENRICHED_ALPHA_MIN, ENRICHED_BETA_MAX);
  return 0;
}

/* Warm medians over the 24-scene grid (alpha0 0.05..2, beta0 0.5..5) in make bench's build:
 * tol 1e-11 and below it fails on every scene (its error stalls), so auto does not try it. */
static const double enriched_cost_rows[][2] = {{1e-6, 0.116}, {1e-7, 0.130}, {1e-8, 0.143}, {1e-9, 0.248},
                                               {1e-10, 0.305}, {0, 0}};
static double enriched_cost(const ic_disc_regime *g) { return ic_disc_cost_from(enriched_cost_rows, g->tol); }

static const size_t enriched_study[] = {11, 15, 19, 23, 27, 31, 35, 39, 43, 47, 0}; /* its whole range */

const ic_disc_type ic_disc_enriched = {
    .name = "enriched",
    .init = spec_init,
    .release = spec_release,
    .constant_part = spec_constant,
    .kernel_part = spec_kernel,
    .pressure = spec_pressure,
    .pressure_many = spec_pressure_many,
    .even = 1, /* sin((2k+1) th) and the enrichment: even in s = cos th */
    .models = IC_DISC_KERNEL,
    .winkler_form = &ic_disc_winkler,
    .automatic = 1, /* first: it reaches 1e-10 at n ~ 20-45 */
    .n_min = N_ENRICH + 3,
    .n_max = 47, /* beyond, the edge functions become numerically dependent on the modes */
    .n_first = 15, /* the pair 11, 15 */
    .next_n = enriched_next,
    .coarse_n = enriched_coarse,
    .ratio = ic_seq_ratio,
    .levels = 2,
    .estimate = ic_estimate_pair,
    .order = 7.0,
    .est_factor = 3.0,
    /* Order 5, below the 7 it converges at: the order a simulation on 455 cells never found
     * the estimate below the true error with (doc/validation.md, "The enriched scheme's
     * estimate"). */
    .tail_order = 5.0,
    .resolve = 3.0,
    .n_trust = 15,
    /* The estimate carries its safety factor 3, and the scheme converges faster than its
     * nominal order between n = 15 and 47 (about n^-8): aim at that, without a margin.
     * A short aim costs one more level (the pair reuses the finer one), a long aim two
     * expensive ones. */
    .rate = 8.0,
    .margin = 1.0,
    .cap = 2.0,
    .one_step = 1,
    .applicable = enriched_applicable,
    .cost = enriched_cost,
    .study_n = enriched_study,
};
