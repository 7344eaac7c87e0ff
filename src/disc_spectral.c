/* src/disc_spectral.c — Chebyshev-U collocation with the Cauchy part exact and the
 * exponential kernel integrated against the basis (product integration),
 * reduced by the problem's symmetry.
 *
 * The punch is symmetric, so p* is even: p*(s) = sqrt(1-s^2) sum_{k<K} c_k U_{2k}(s)
 * (the odd coefficients, and the paper's regularising gamma0n, vanish; MATH.md §4).
 * With s = cos(th), p*(cos th) = sum_k c_k sin((2k+1) th), and
 *
 *   (1/pi) PV int sqrt(1-e^2) U_j(e)/(s-e) de = T_{j+1}(s)      (exact),
 *   int p* = (pi/2) c_0                                           (24),
 *   p*(+-1) = 0                                                   (25, built in),
 *
 *   G_k(s) = int_0^pi sin(ph) sin((2k+1) ph) sgn(s - cos ph) exp(-|s - cos ph|/alpha0) dph.
 *
 * Both sides of the equation are odd in s, so it is collocated at the K
 * positive zeros of T_{2K}, s_i = cos((2i+1) pi/(4K)) — the points of the
 * unreduced scheme of degree 2K-1, at which the Cauchy images T_1, T_3, ...
 * are discretely orthogonal (a well-conditioned Hertz block):
 *
 *   sum_k c_k [T_{2k+1}(s_i) + beta0 G_k(s_i)] - (2/pi) lam s_i = 0,   (pi/2) c_0 = 1.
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
 * and likewise the part from below, swept the other way.  The panels between
 * consecutive points (angles (2j+1) pi/(4K), half a wavelength of the highest
 * basis function) are integrated by 12-point Gauss–Legendre
 * (gsl_integration_glfixed), graded geometrically towards both ends when
 * alpha0 is below the panel's width (the kernel is then a boundary layer of
 * width alpha0, MATH.md §4).  Every factor is at most 1, so the sweeps are
 * stable for any alpha0, and the assembly costs O(K^2) nodes-times-modes
 * instead of O(K^3) for integrating every row separately.  Every panel's
 * integrand is analytic, so the quadrature error is at rounding level; what
 * limits the convergence is the solution itself: phi = p* / sqrt(1-s^2)
 * carries (1-s) log(1-s) terms at the edges (MATH.md §4), so lam converges
 * like K^-4 (tests/test_schemes.c).
 *
 * Resolution n = K (number of coefficients); unknowns x[0..K-1] = c_k, x[K] = lam.
 */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>

#include <gsl/gsl_integration.h>

#include "discretisation.h"
#include "impcontact.h"

#define GL_POINTS 12 /* a multiple of 4: panel_add takes nodes four at a time */
#define PANEL_CUTS 64 /* graded cuts per panel end: alpha down to 2^-64 of the width */
#define END_CUTS 10   /* geometric cuts (ratio 4) towards th = 0, pi for the log terms */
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
  double *bp, *ebp;    /* panel breakpoints 0, th_0, ..., th_{2n-1}, pi and their cosines */
  node *cache;         /* every panel's nodes without the alpha grading, */
  size_t *off, *cnt;   /* computed once per level: only exp() depends on alpha0 */
  double ph[MAX_NODES], w[MAX_NODES]; /* scratch for a panel graded on alpha0 */
  node scratch[MAX_NODES];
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
                          int end_b, double *ph, double *w);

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
    size_t nq = panel_nodes(&st, a, b, HUGE_VAL, p == 0, 0, st.ph, st.w);
    for (size_t q = 0; q < nq; q++) {
      double E[N_ENRICH];
      enrich_values(cos(st.ph[q]), sin(st.ph[q]), E);
      for (size_t j = 0; j < N_ENRICH; j++) enrich_integral[j] += 2.0 * st.w[q] * E[j];
    }
  }
}

static void spec_free(spec_state *st) {
  free(st->s), free(st->th), free(st->row), free(st->drow), free(st->bp), free(st->ebp);
  free(st->cache), free(st->off), free(st->cnt), free(st);
}

static int spec_init(ic_disc *d) {
  size_t N = d->n, P = 2 * N + 1; /* panels */
  spec_state *st = calloc(1, sizeof *st);
  if (!st) return IC_ENOMEM;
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
  st->cache = malloc((P * GL_POINTS + 2 * END_CUTS * GL_POINTS) * sizeof(node));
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
  /* Panels between consecutive zeros of T_2n (of which the first n are the
   * collocation points), and the end panels to th = 0 and pi. */
  st->bp[0] = 0.0;
  for (size_t j = 0; j < 2 * N; j++) st->bp[j + 1] = (double)(2 * j + 1) * M_PI / (double)(4 * N);
  st->bp[P] = M_PI;
  for (size_t j = 0; j <= P; j++) st->ebp[j] = cos(st->bp[j]);
  size_t total = 0;
  double half = M_PI / (double)(4 * N), cq[GL_POINTS], sq[GL_POINTS];
  for (size_t q = 0; q < GL_POINTS; q++) cq[q] = cos(half * st->gx[q]), sq[q] = sin(half * st->gx[q]);
  for (size_t j = 0; j < P; j++) {
    size_t nq = GL_POINTS;
    if (j == 0 || j + 1 == P) {
      int ends = st->E > 0; /* only the singular functions need the end grading */
      nq = panel_nodes(st, st->bp[j], st->bp[j + 1], HUGE_VAL, ends && j == 0, ends && j + 1 == P,
                       st->ph, st->w);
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
  for (size_t k = 0; k < K0; k++)
    for (size_t i = 0; i < N; i++) M0[i + k * m] = cos((double)(2 * k + 1) * st->th[i]);
  for (size_t i = 0; i < N && st->E; i++) {
    double I[N_ENRICH];
    enrich_images(st->th[i], I);
    for (size_t j = 0; j < st->E; j++) M0[i + (K0 + j) * m] = I[j];
  }
  for (size_t i = 0; i < N; i++) M0[i + N * m] = -2.0 / M_PI * st->s[i];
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
 * e^(2^k) over a sub-panel where it is already below e^(-2^k).  end_a/end_b:
 * that end is th = 0 or pi, where the edge-singular functions carry
 * th^4 log th; geometric cuts at ratio 4 towards it keep every sub-panel's
 * integrand analytic on a neighbourhood.  The weight includes the Jacobian and
 * the sin(angle) of sqrt(1-e^2). */
static size_t panel_nodes(const spec_state *st, double a, double b, double alpha, int end_a,
                          int end_b, double *ph, double *w) {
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
  if (end_a || end_b) {
    double f = 0.25;
    for (size_t k = 0; k < END_CUTS; k++, f *= 0.25)
      cuts[nc++] = end_a ? a + f * (b - a) : b - f * (b - a);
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
  int ends = st->E > 0;
  size_t P = 2 * (st->K0 + st->E) + 1;
  *nq = panel_nodes(st, st->bp[j], st->bp[j + 1], alpha, ends && j == 0, ends && j + 1 == P,
                    st->ph, st->w);
  node_fill(st, st->ph, st->w, *nq, st->scratch);
  return st->scratch;
}

/* Add to acc (and dacc) panel j's contribution sum_q w_q exp(-z_q/alpha) f_k(ph_q),
 * z_q = sign (cos ph_q - s) >= 0, for the K0 modes f_k = sin((2k+1) ph) and the
 * E edge-singular functions. */
static void panel_add(spec_state *st, size_t j, double s, double sign, double alpha, double *acc,
                      double *dacc) {
  size_t K0 = st->K0, E = st->E, nq;
  const node *nd = panel_get(st, j, alpha, &nq);
  /* Four nodes at a time: the mode recurrences of different nodes are
   * independent, which hides the latency of each one's chain (nq is a
   * multiple of GL_POINTS). */
  for (size_t q = 0; q < nq; q += 4) {
    double wk[4], dwk[4], c2[4], sc[4], sp[4];
    for (size_t u = 0; u < 4; u++) {
      double z = sign * (nd[q + u].e - s);
      if (z < 0) z = 0; /* rounding at the panel's own end */
      wk[u] = nd[q + u].w * exp(-z / alpha);
      dwk[u] = wk[u] * z;
      c2[u] = nd[q + u].c2;
      sc[u] = nd[q + u].sn;
      sp[u] = -sc[u];
    }
    /* sin((2k+3) ph) = 2 cos(2 ph) sin((2k+1) ph) - sin((2k-1) ph) */
    for (size_t k = 0; k < K0; k++) {
      acc[k] += wk[0] * sc[0] + wk[1] * sc[1] + wk[2] * sc[2] + wk[3] * sc[3];
      if (dacc) dacc[k] += dwk[0] * sc[0] + dwk[1] * sc[1] + dwk[2] * sc[2] + dwk[3] * sc[3];
      for (size_t u = 0; u < 4; u++) {
        double nx = c2[u] * sc[u] - sp[u];
        sp[u] = sc[u];
        sc[u] = nx;
      }
    }
    for (size_t i = 0; i < E; i++)
      for (size_t u = 0; u < 4; u++) {
        acc[K0 + i] += wk[u] * nd[q + u].E[i];
        if (dacc) dacc[K0 + i] += dwk[u] * nd[q + u].E[i];
      }
  }
}

/* The sweeps over the panels j = 0..2n: [0, th_0], [th_0, th_1], ..., [th_{2n-1}, pi]. */
static int spec_kernel(const ic_disc *d, double alpha0, double *K, double *dK) {
  spec_state *st = d->state;
  size_t N = d->n, m = d->m;
  memset(K, 0, m * m * sizeof(double));
  if (dK) memset(dK, 0, m * m * sizeof(double));
  if (!(alpha0 > 0)) return IC_OK; /* alpha0 = 0: the kernel term vanishes */
  double *U = st->row, *U1 = dK ? st->drow : NULL;
  double a2 = alpha0 * alpha0;
  /* from above (e > s, sgn(s - e) = -1), sweeping down in e: panel i ends at s_i */
  memset(U, 0, N * sizeof(double));
  if (U1) memset(U1, 0, N * sizeof(double));
  for (size_t i = 0; i < N; i++) {
    if (i > 0) {
      double delta = st->s[i - 1] - st->s[i], rho = exp(-delta / alpha0);
      for (size_t k = 0; k < N; k++) {
        if (U1) U1[k] = rho * (U1[k] + delta * U[k]);
        U[k] *= rho;
      }
    }
    panel_add(st, i, st->s[i], +1.0, alpha0, U, U1);
    for (size_t k = 0; k < N; k++) {
      K[i + k * m] = -U[k];
      if (dK) dK[i + k * m] = -U1[k] / a2;
    }
  }
  /* from below (e < s, sgn = +1), sweeping up in e from e = -1: panel j+1 starts
   * at the breakpoint th_j, whose cosine is s_j for j < n */
  memset(U, 0, N * sizeof(double));
  if (U1) memset(U1, 0, N * sizeof(double));
  for (size_t j = 2 * N; j-- > 0;) {
    double sj = st->ebp[j + 1];
    if (j + 1 < 2 * N) {
      double delta = sj - st->ebp[j + 2], rho = exp(-delta / alpha0);
      for (size_t k = 0; k < N; k++) {
        if (U1) U1[k] = rho * (U1[k] + delta * U[k]);
        U[k] *= rho;
      }
    }
    panel_add(st, j + 1, sj, -1.0, alpha0, U, U1);
    if (j < N)
      for (size_t k = 0; k < N; k++) {
        K[j + k * m] += U[k];
        if (dK) dK[j + k * m] += U1[k] / a2;
      }
  }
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

const ic_disc_type ic_disc_spectral = {
    .name = "spectral",
    .order = 4.0,
    .extrapolate = 1,
    .n_min = 2,
    .n_max = 4096,
    .init = spec_init,
    .release = spec_release,
    .constant_part = spec_constant,
    .kernel_part = spec_kernel,
    .pressure = spec_pressure,
};

const ic_disc_type ic_disc_enriched = {
    .name = "enriched",
    .order = 7.0,
    .extrapolate = 0,
    .est_factor = 3.0,
    .n_min = N_ENRICH + 3,
    .n_max = 47,
    .init = spec_init,
    .release = spec_release,
    .constant_part = spec_constant,
    .kernel_part = spec_kernel,
    .pressure = spec_pressure,
};
