/* src/disc_panel.c — graded panels in the angle for punches whose f is not analytic at known
 * points (issue #28): the flat punch's corners |s| = b/a0, a power law's apex s = 0.
 *
 * The global schemes (disc_spectral.c, disc_mapped.c) converge only algebraically where f has
 * a kink (the pressure's (s - c) log|s - c| terms) or an apex (|s|^(k-1)): every basis function
 * spans the singular point.  Here the basis sees the points (the punch's breakpoints(), punch.h):
 *
 * Variable.  With s = cos u and F(u) = p*(cos u), u in [0, pi/2] (p* is even: F(pi - u) = F(u),
 * F(-u) = -F(u) for the edge law p*(+-1) = 0), the Cauchy term of (23) is, by
 * cot A + cot B = 2 sin(u)/(cos th - cos u) and the two reflections,
 *
 *   (1/pi) PV int_{-1}^{1} p*(e)/(s - e) de = (1/pi) int_0^{pi/2} F(u) [1/sin(u - th) + 1/sin(u + th)] du,
 *
 * (s = cos th).  In u the square-root edge is regular (F ~ u) and the unbounded homogeneous
 * solution 1/sqrt(1 - s^2) is 1/sin u, which no basis vanishing at u = 0 approximates.
 *
 * Panels.  [0, pi/2] is cut at the singular angles (u = 0, the edge, always: the layer puts
 * (1-s) log(1-s) terms there; acos(c) for each breakpoint 0 < c < 1; pi/2 for c = 0), and each
 * piece is graded geometrically towards its singular ends (ratio SIGMA, `levels` panels), the
 * degree falling towards the point (hp grading: Schwab; the local error of a log or power
 * singularity on a panel at distance d is about d times the panel's, so a low degree does
 * there).  On each panel F is the interpolant at its Gauss-Legendre nodes (the unknowns are
 * F at the nodes); on the panel at u = 0 it is u/u_j times that (F(0) = 0 built in).
 * Collocation at the same nodes.
 *
 * Product integration.  1/sin x = 1/x + r1(x) (r1 analytic for |x| < pi) and
 * 1/sin y = 1/y + 1/(pi - y) + r2(y) (analytic on [0, pi]): the three poles u = th, -th,
 * pi - th are integrated exactly against the interpolant (cauchy_weights: singularity
 * subtraction, exact for polynomials, near the panel; an upsampled Gauss-Legendre rule away
 * from it), r1 and r2 by the panel's own rule.  The exponential kernel, reduced to u >= 0,
 *
 *   int_{-1}^{1} p*(e) sgn(s-e) e^{-|s-e|/alpha0} de = int_0^{pi/2} F(u) sin u
 *       [sgn(s - cos u) e^{-|s - cos u|/alpha0} + e^{-(s + cos u)/alpha0}] du,
 *
 * by Gauss-Legendre pieces split at u = th and no wider than KPIECE alpha0 in e, skipped where
 * the kernel is below e^-KCUT (kernel_row).  int p* = 2 int_0^{pi/2} F(u) sin u du (24).
 *
 * Resolution n: the grading depth; the degree of the outermost panels is DEG_MIN + n/2 ...
 * (mesh_degree).  The unknowns are F at N nodes and lam, m = N + 1.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_integration.h>

#include "discretisation.h"
#include "impcontact.h"

#define MAX_DEG 32
#define UP_POINTS 48  /* the upsampled rule for poles near a panel */
#define KQ 32         /* Gauss-Legendre points of a kernel piece: degree 31 + 32 of e^(-z) over 4 alpha0 */
#define KPIECE 4.0    /* a kernel piece spans at most this many alpha0 in e */
#define KCUT 40.0     /* e^-40: a kernel contribution below rounding */
#define MAX_BREAK 8   /* more breakpoints (a fine table's knots): not this scheme's */
#define MAX_PANELS 512

typedef struct {
  double t[MAX_DEG], g[MAX_DEG], bw[MAX_DEG]; /* nodes, weights, barycentric weights on [-1, 1] */
  double D[MAX_DEG * MAX_DEG];                /* D[k p + j] = L_j'(t_k) */
  double U[UP_POINTS * MAX_DEG];              /* U[r p + j] = L_j(T_r) at the upsampled nodes */
} gl_rule;

/* A panel: u in anchor + [dm - half, dm + half], the offsets from the singular point it was
 * graded towards, so that panels of width 1e-30 next to u = 0 or pi/2 keep their nodes apart
 * (u itself resolves only 1e-16 there). */
typedef struct {
  double P, dm, half; /* anchor, signed offset of the midpoint, half-width */
  int p, first;       /* degree (nodes); first: the panel at u = 0 (basis u/u_j L_j) */
  size_t off;         /* its nodes' index */
} panel;

typedef struct {
  size_t np, N;
  panel pn[MAX_PANELS];
  double *P, *du, *u, *s, *sn; /* nodes: anchor, offset, angle, cos, sin */
  gl_rule *rule[MAX_DEG + 1];
  double T[UP_POINTS], G[UP_POINTS]; /* the upsampled rule */
  double kx[KQ], kw[KQ];             /* the kernel pieces' rule */
} panel_state;

/* (Pa + da) - (Pb + db) without losing the offsets to the anchors' size */
static double gap(double Pa, double da, double Pb, double db) { return Pa == Pb ? da - db : (Pa - Pb) + (da - db); }

/* cos and sin of P + d, exact near the anchors 0 and pi/2 */
static void cos_sin(double P, double d, double *c, double *sn) {
  if (P == 0.5 * M_PI) *c = -sin(d), *sn = cos(d);
  else *c = cos(P + d), *sn = sin(P + d);
}

/* ---- Gauss-Legendre rules and interpolation */

static void gl_points(size_t n, double *x, double *w) {
  gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc(n);
  for (size_t q = 0; q < n && gl; q++) gsl_integration_glfixed_point(-1, 1, q, &x[q], &w[q], gl);
  if (gl) gsl_integration_glfixed_table_free(gl);
}

/* L_j(x) for the rule's p nodes (barycentric, second form); exact at a node. */
static void lagrange(const gl_rule *R, int p, double x, double *L) {
  double sum = 0.0;
  for (int j = 0; j < p; j++) {
    if (x == R->t[j]) {
      for (int k = 0; k < p; k++) L[k] = k == j;
      return;
    }
    L[j] = R->bw[j] / (x - R->t[j]);
    sum += L[j];
  }
  for (int j = 0; j < p; j++) L[j] /= sum;
}

static gl_rule *rule_new(int p, const double *T) {
  gl_rule *R = calloc(1, sizeof *R);
  if (!R) return NULL;
  gl_points((size_t)p, R->t, R->g);
  for (int j = 0; j < p; j++) {
    double w = 1.0;
    for (int k = 0; k < p; k++)
      if (k != j) w /= R->t[j] - R->t[k];
    R->bw[j] = w;
  }
  for (int k = 0; k < p; k++) {
    double dkk = 0.0;
    for (int j = 0; j < p; j++)
      if (j != k) dkk -= R->D[k * p + j] = (R->bw[j] / R->bw[k]) / (R->t[k] - R->t[j]);
    R->D[k * p + k] = dkk;
  }
  for (int r = 0; r < UP_POINTS; r++) lagrange(R, p, T[r], R->U + r * p);
  return R;
}

/* w_j = int_{-1}^{1} L_j(t)/(t - x) dt (PV inside).  node: x is node k of the rule (else -1).
 * Near the panel (|x| <= 1.1): singularity subtraction, sum_q g_q (L_j(t_q) - L_j(x))/(t_q - x)
 * (exact: a polynomial of degree p - 2) plus L_j(x) log|(1-x)/(1+x)|; beyond, the rule
 * upsampled to UP_POINTS (error rho^-96 at rho = 1.56), or the panel's own rule where it
 * suffices (rho^-2p below 1e-17). */
static void cauchy_weights(const panel_state *st, const gl_rule *R, int p, double x, int node, double *w) {
  if (node >= 0) {
    int k = node;
    double sum = 0.0;
    for (int j = 0; j < p; j++)
      if (j != k) {
        w[j] = R->g[j] / (R->t[j] - R->t[k]) + R->g[k] * R->D[k * p + j];
        sum += R->g[j] / (R->t[j] - R->t[k]);
      }
    w[k] = -sum + R->g[k] * R->D[k * p + k] + log(fabs((1.0 - R->t[k]) / (1.0 + R->t[k])));
    return;
  }
  double ax = fabs(x);
  if (ax <= 1.1) {
    double L[MAX_DEG], S = 0.0;
    lagrange(R, p, x, L);
    for (int q = 0; q < p; q++) S += R->g[q] / (R->t[q] - x);
    double c = log(fabs((1.0 - x) / (1.0 + x))) - S;
    for (int j = 0; j < p; j++) w[j] = R->g[j] / (R->t[j] - x) + L[j] * c;
    return;
  }
  double rho = ax + sqrt(ax * ax - 1.0);
  if (2.0 * p * log(rho) >= 40.0) {
    for (int j = 0; j < p; j++) w[j] = R->g[j] / (R->t[j] - x);
    return;
  }
  for (int j = 0; j < p; j++) w[j] = 0.0;
  for (int r = 0; r < UP_POINTS; r++) {
    double f = st->G[r] / (st->T[r] - x);
    const double *Ur = R->U + r * p;
    for (int j = 0; j < p; j++) w[j] += f * Ur[j];
  }
}

/* ---- the mesh */

static double env_or(const char *name, double dflt) {
  const char *v = getenv(name);
  return v && *v ? atof(v) : dflt;
}

typedef struct {
  double sigma, mu;
  int levels, p_out, p_min;
} mesh_params;

static mesh_params params_of(size_t n) {
  mesh_params m = {.sigma = env_or("IC_PANEL_SIGMA", 0.3), .mu = env_or("IC_PANEL_MU", 1.8)};
  m.levels = (int)n + (int)env_or("IC_PANEL_DEEP", 14.0);
  m.p_out = (int)env_or("IC_PANEL_POUT", 6.0 + (double)n);
  m.p_min = (int)env_or("IC_PANEL_PMIN", 3.0);
  if (m.p_out > MAX_DEG) m.p_out = MAX_DEG;
  return m;
}

/* The narrowest panel at an anchor: offsets resolve any width at u = 0 and pi/2 (s = 1 and 0
 * are represented to full relative precision), an interior breakpoint's s only to 1e-16. */
static double narrowest(double P) { return P == 0.0 || P == 0.5 * M_PI ? 1e-200 : 1e-13; }

static int add_panel(panel_state *st, double P, int dir, double lo, double hi, int p) {
  if (!(hi > lo)) return IC_OK;
  if (st->np >= MAX_PANELS) return IC_ENOMEM;
  if (p > MAX_DEG) p = MAX_DEG;
  st->pn[st->np++] = (panel){.P = P, .dm = 0.5 * dir * (lo + hi), .half = 0.5 * (hi - lo), .p = p,
                             .first = P == 0.0 && lo == 0.0};
  return IC_OK;
}

/* Panels on the offsets [0, D] from the anchor P, on the side dir, graded geometrically
 * towards it: the panel at depth j (0: outermost) spans D sigma^(j+1)..D sigma^j, its degree
 * falling by mu a level (hp grading), the innermost [0, D sigma^levels]. */
static int grade(panel_state *st, double P, int dir, double D, const mesh_params *mp) {
  int levels = mp->levels, s = IC_OK;
  while (levels > 0 && D * pow(mp->sigma, levels) < narrowest(P)) levels--;
  for (int j = levels; j >= 0 && !s; j--) {
    double inner = j == levels ? 0.0 : D * pow(mp->sigma, j + 1), outer = D * pow(mp->sigma, j);
    int p = (int)lround(mp->p_out - mp->mu * j);
    s = add_panel(st, P, dir, inner, outer, p < mp->p_min ? mp->p_min : p);
  }
  return s;
}

/* The singular angles: 0 (the edge), acos(c) for the punch's breakpoints 0 < c < 1, ascending,
 * then pi/2; *apex: c = 0 (a power law's apex at pi/2) is one.  Returns the segments' count. */
static size_t singular_angles(const ic_punch *pu, double *th, int *apex) {
  double c[2 * MAX_BREAK + 2];
  size_t nb = ic_punch_breakpoints(pu, c, sizeof c / sizeof *c), k = 0;
  *apex = 0;
  th[k++] = 0.0;
  for (size_t i = 0; i < nb && i < sizeof c / sizeof *c; i++) {
    if (fabs(c[i]) < 1e-14) *apex = 1;
    else if (c[i] > 0 && c[i] < 1 && k < MAX_BREAK + 1) th[k++] = acos(c[i]);
  }
  for (size_t i = 1; i < k; i++)
    for (size_t j = i; j > 0 && th[j - 1] > th[j]; j--) {
      double x = th[j];
      th[j] = th[j - 1], th[j - 1] = x;
    }
  th[k] = 0.5 * M_PI;
  return k;
}

static int mesh_build(panel_state *st, const ic_punch *pu, size_t n) {
  mesh_params mp = params_of(n);
  double th[MAX_BREAK + 2];
  int apex, s = IC_OK;
  size_t k = singular_angles(pu, th, &apex);
  mesh_params me = mp; /* the edge u = 0: its terms (th^3 log th) are milder */
  me.levels = (int)env_or("IC_PANEL_ELEV", (double)(n / 2));
  me.sigma = env_or("IC_PANEL_ESIGMA", mp.sigma);
  me.mu = env_or("IC_PANEL_EMU", 3.5);
  for (size_t i = 0; i < k && !s; i++) {
    int right = i + 1 < k || apex; /* a breakpoint, or the apex at pi/2 */
    const mesh_params *ml = i == 0 ? &me : &mp;
    double D = th[i + 1] - th[i];
    if (right) {
      s = grade(st, th[i], +1, 0.5 * D, ml);
      if (!s) s = grade(st, th[i + 1], -1, 0.5 * D, &mp);
    } else
      s = grade(st, th[i], +1, D, ml);
  }
  if (s) return s;
  size_t N = 0;
  for (size_t j = 0; j < st->np; j++) st->pn[j].off = N, N += (size_t)st->pn[j].p;
  st->N = N;
  return IC_OK;
}

/* ---- the scheme's state */

static void panel_free(panel_state *st) {
  if (!st) return;
  for (int p = 0; p <= MAX_DEG; p++) free(st->rule[p]);
  free(st->P), free(st->du), free(st->u), free(st->s), free(st->sn), free(st);
}

static int panel_init(ic_disc *d) {
  panel_state *st = calloc(1, sizeof *st);
  if (!st) return IC_ENOMEM;
  int s = mesh_build(st, &d->punch, d->n);
  if (s) {
    panel_free(st);
    return s;
  }
  gl_points(UP_POINTS, st->T, st->G);
  gl_points(KQ, st->kx, st->kw);
  size_t N = st->N;
  st->P = malloc(N * sizeof(double)), st->du = malloc(N * sizeof(double));
  st->u = malloc(N * sizeof(double)), st->s = malloc(N * sizeof(double)), st->sn = malloc(N * sizeof(double));
  if (!st->P || !st->du || !st->u || !st->s || !st->sn) {
    panel_free(st);
    return IC_ENOMEM;
  }
  for (size_t j = 0; j < st->np; j++) {
    const panel *P = &st->pn[j];
    if (!st->rule[P->p] && !(st->rule[P->p] = rule_new(P->p, st->T))) {
      panel_free(st);
      return IC_ENOMEM;
    }
    const gl_rule *R = st->rule[P->p];
    for (int q = 0; q < P->p; q++) {
      size_t k = P->off + (size_t)q;
      st->P[k] = P->P, st->du[k] = P->dm + P->half * R->t[q], st->u[k] = P->P + st->du[k];
      cos_sin(P->P, st->du[k], &st->s[k], &st->sn[k]);
    }
  }
  d->state = st;
  d->m = N + 1;
  return IC_OK;
}

static void panel_release(ic_disc *d) { panel_free(d->state); }

/* 1/sin x - 1/x, analytic for |x| < pi */
static double r1(double x) {
  if (fabs(x) < 1e-4) return x / 6.0 + 7.0 * x * x * x / 360.0;
  return 1.0 / sin(x) - 1.0 / x;
}
/* 1/sin y - 1/y - 1/(pi - y), analytic on [0, pi], from y and py = pi - y */
static double r2(double y, double py) { return y <= py ? r1(y) - 1.0 / py : r1(py) - 1.0 / y; }

/* Row i's Cauchy entries of panel P into row (pi times them, the basis of P): the poles
 * u = th, -th and pi - th exactly (each as an anchor and an offset), the rest by the panel's rule. */
static void cauchy_panel(const panel_state *st, const panel *P, size_t i, double *row) {
  const gl_rule *R = st->rule[P->p];
  double A = st->P[i], di = st->du[i], th = st->u[i], w[MAX_DEG];
  int p = P->p, own = i >= P->off && i < P->off + (size_t)p ? (int)(i - P->off) : -1;
  const double ya[3] = {A, -A, M_PI - A}, yd[3] = {di, -di, -di}, sg[3] = {1.0, 1.0, -1.0};
  const double y[3] = {th, -th, M_PI - th};
  for (int j = 0; j < p; j++) row[j] = 0.0;
  for (int k = 0; k < 3; k++) {
    cauchy_weights(st, R, p, gap(ya[k], yd[k], P->P, P->dm) / P->half, k == 0 ? own : -1, w);
    for (int j = 0; j < p; j++) {
      /* the panel at u = 0: (u/u_j) L_j, int = (1/u_j) (int L_j du + y int L_j/(u - y) du) */
      double v = P->first ? (P->half * R->g[j] + y[k] * w[j]) / st->u[P->off + (size_t)j] : w[j];
      row[j] += sg[k] * v;
    }
  }
  for (int j = 0; j < p; j++) {
    size_t q = P->off + (size_t)j;
    double x = gap(P->P, st->du[q], A, di), yy = st->u[q] + th, py = gap(M_PI - A, -di, P->P, st->du[q]);
    row[j] += P->half * R->g[j] * (r1(x) + r2(yy, py));
  }
}

static int panel_constant(const ic_disc *d, double *M0, double *b) {
  const panel_state *st = d->state;
  size_t N = st->N, m = d->m;
  memset(M0, 0, m * m * sizeof(double));
  memset(b, 0, m * sizeof(double));
  double row[MAX_DEG];
  for (size_t i = 0; i < N; i++) {
    for (size_t k = 0; k < st->np; k++) {
      const panel *P = &st->pn[k];
      cauchy_panel(st, P, i, row);
      for (int j = 0; j < P->p; j++) M0[i + (P->off + (size_t)j) * m] = row[j] / M_PI;
    }
    M0[i + N * m] = -ic_punch_rhs(&d->punch, st->s[i]);
  }
  for (size_t k = 0; k < st->np; k++) { /* (24): 2 int_0^{pi/2} F sin u du */
    const panel *P = &st->pn[k];
    const gl_rule *R = st->rule[P->p];
    for (int j = 0; j < P->p; j++) M0[N + (P->off + (size_t)j) * m] = 2.0 * P->half * R->g[j] * st->sn[P->off + (size_t)j];
  }
  b[N] = 1.0;
  return IC_OK;
}

/* The reduced kernel at s = cos th, e = cos u, x = u - th (its sign the side: e > s for
 * x < 0), and its alpha0-derivative into *dk. */
static double kred(double s, double th, double u, double e, double x, double alpha, double *dk) {
  double z = 2.0 * sin(0.5 * (u + th)) * sin(0.5 * fabs(x)); /* |s - e| without cancellation */
  double side = x < 0 ? -1.0 : 1.0, ea = exp(-z / alpha), zb = s + e, eb = exp(-zb / alpha);
  *dk = (side * z * ea + zb * eb) / (alpha * alpha);
  return side * ea + eb;
}

static void kernel_pieces(const panel_state *st, const panel *P, size_t i, double alpha, double *acc, double *dacc);

/* Row i's kernel entries of panel P (acc, dacc: the panel's p columns), by the panel's own
 * nodes where its rule integrates the kernel to rounding (the remainder of Gauss-Legendre for
 * e^-z over r = width/(2 alpha0) is about r^(p+1)/(p+1)!), else by pieces. */
static void kernel_panel(const panel_state *st, const panel *P, size_t i, double alpha, double *acc, double *dacc) {
  double s = st->s[i], xa = gap(P->P, P->dm - P->half, st->P[i], st->du[i]), xb = xa + 2.0 * P->half;
  double ea, eb, sn;
  cos_sin(P->P, P->dm - P->half, &ea, &sn);
  cos_sin(P->P, P->dm + P->half, &eb, &sn);
  int p = P->p, inside = xa < 0 && xb > 0;
  for (int j = 0; j < p; j++) acc[j] = dacc[j] = 0.0;
  double dist = inside ? 0.0 : fmin(fabs(s - ea), fabs(s - eb));
  if (dist / alpha >= KCUT && (s + eb) / alpha >= KCUT) return; /* below rounding */
  double r = (ea - eb) / (2.0 * alpha);
  if (!inside && (r == 0.0 || (p + 1) * log(r) - lgamma(p + 2.0) < -39.0)) {
    const gl_rule *R = st->rule[p];
    for (int j = 0; j < p; j++) {
      size_t q = P->off + (size_t)j;
      double dk, k = kred(s, st->u[i], st->u[q], st->s[q], gap(P->P, st->du[q], st->P[i], st->du[i]), alpha, &dk);
      double w = P->half * R->g[j] * st->sn[q];
      acc[j] = w * k, dacc[j] = w * dk;
    }
    return;
  }
  kernel_pieces(st, P, i, alpha, acc, dacc);
}

/* The panel in pieces of offsets: split at th where th lies inside, each part cut into at
 * most KPIECE alpha0 in e, pieces where the kernel is below e^-KCUT skipped. */
static void kernel_pieces(const panel_state *st, const panel *P, size_t i, double alpha, double *acc, double *dacc) {
  const gl_rule *R = st->rule[P->p];
  double s = st->s[i], th = st->u[i], L[MAX_DEG], lo0 = P->dm - P->half, hi0 = P->dm + P->half;
  double xi = gap(st->P[i], st->du[i], P->P, 0.0); /* th's offset from the anchor */
  int p = P->p;
  double cut[3] = {lo0, hi0, hi0};
  int nsub = 1;
  if (xi > lo0 && xi < hi0) cut[1] = xi, nsub = 2;
  for (int c = 0; c < nsub; c++) {
    double e0, e1, sn;
    cos_sin(P->P, cut[c], &e0, &sn);
    cos_sin(P->P, cut[c + 1], &e1, &sn);
    size_t np = (size_t)ceil((e0 - e1) / (KPIECE * alpha));
    if (np < 1) np = 1;
    double lo = cut[c];
    for (size_t k = 1; k <= np; k++) {
      double hi = k == np ? cut[c + 1] : acos(e0 - (double)k * (e0 - e1) / (double)np) - P->P;
      double elo, ehi;
      cos_sin(P->P, hi, &elo, &sn);
      cos_sin(P->P, lo, &ehi, &sn);
      double dmin = hi <= xi ? elo - s : s - ehi; /* e > s on the side u < th */
      if (fmax(dmin, 0.0) / alpha < KCUT || (s + elo) / alpha < KCUT) {
        double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
        for (int q = 0; q < KQ; q++) {
          double d = mid + half * st->kx[q], e, snu, dk;
          cos_sin(P->P, d, &e, &snu);
          double u = P->P + d, w = half * st->kw[q] * snu;
          double kv = w * kred(s, th, u, e, gap(P->P, d, st->P[i], st->du[i]), alpha, &dk);
          dk *= w;
          lagrange(R, p, (d - P->dm) / P->half, L);
          for (int j = 0; j < p; j++) {
            double bj = P->first ? L[j] * d / st->du[P->off + (size_t)j] : L[j];
            acc[j] += kv * bj, dacc[j] += dk * bj;
          }
        }
      }
      lo = hi;
    }
  }
}

static int panel_kernel(const ic_disc *d, double alpha0, double *K, double *dK) {
  const panel_state *st = d->state;
  size_t N = st->N, m = d->m;
  memset(K, 0, m * m * sizeof(double));
  if (dK) memset(dK, 0, m * m * sizeof(double));
  if (!(alpha0 > 0)) return IC_OK;
  double acc[MAX_DEG], dacc[MAX_DEG];
  for (size_t i = 0; i < N; i++)
    for (size_t k = 0; k < st->np; k++) {
      const panel *P = &st->pn[k];
      kernel_panel(st, P, i, alpha0, acc, dacc);
      for (int j = 0; j < P->p; j++) {
        K[i + (P->off + (size_t)j) * m] = acc[j];
        if (dK) dK[i + (P->off + (size_t)j) * m] = dacc[j];
      }
    }
  return IC_OK;
}

/* p*(s): the interpolant of the panel that holds u = acos|s|, found by the offset from each
 * panel's anchor (exact near u = 0 and pi/2). */
static double panel_pressure(const ic_disc *d, const double *x, double s) {
  const panel_state *st = d->state;
  if (!(fabs(s) < 1)) return 0.0;
  double a = fabs(s), u = 2.0 * asin(sqrt(0.5 * (1.0 - a))), from_top = -asin(a); /* acos(a) */
  size_t best = 0;
  double t = INFINITY, dq = 0.0; /* the panel that holds u, or (rounding at its end) is nearest */
  for (size_t k = 0; k < st->np && fabs(t) > 1.0; k++) {
    const panel *P = &st->pn[k];
    double dk = P->P == 0.5 * M_PI ? from_top : P->P == 0.0 ? u : u - P->P, tk = (dk - P->dm) / P->half;
    if (fabs(tk) < fabs(t)) t = tk, dq = dk, best = k;
  }
  {
    const panel *P = &st->pn[best];
    if (fabs(t) > 1.0) t = t > 0 ? 1.0 : -1.0;
    const gl_rule *R = st->rule[P->p];
    double L[MAX_DEG], sum = 0.0;
    lagrange(R, P->p, t, L);
    for (int j = 0; j < P->p; j++) {
      size_t q = P->off + (size_t)j;
      sum += (P->first ? L[j] * dq / st->du[q] : L[j]) * x[q];
    }
    return sum;
  }
}

/* ---- policy */

/* Only for a punch that declares its non-smooth points (punch.h: breakpoints), and not too
 * many of them: every point costs its own graded panels. */
static int panel_applies(const ic_disc_regime *g) { return g->breakpoints > 0 && g->breakpoints <= 2 * MAX_BREAK; }

static int panel_applicable(const ic_disc_regime *g, char *why, size_t len) {
  if (panel_applies(g)) return 1;
  if (g->breakpoints == 0)
    snprintf(why, len, "the punch declares no non-smooth points: the panel scheme grades towards them, "
                       "and the global schemes converge faster without; use solver.method = auto");
  else
    snprintf(why, len, "the punch has %zu non-smooth points, more than the panel scheme's %d; use "
                       "solver.method = auto", g->breakpoints, 2 * MAX_BREAK);
  return 0;
}

static double panel_cost(const ic_disc_regime *g) { return panel_applies(g) ? 1.0 : INFINITY; }

static size_t panel_next(size_t n) { return n + 1; }
static size_t panel_coarse(size_t n) { return n > 1 ? n - 1 : 1; }

const ic_disc_type ic_disc_panel = {
    .name = "panel",
    .init = panel_init,
    .release = panel_release,
    .constant_part = panel_constant,
    .kernel_part = panel_kernel,
    .pressure = panel_pressure,
    .even = 1, /* F(pi - u) = F(u): p* even by construction */
    .models = IC_DISC_KERNEL,
    .winkler_form = &ic_disc_winkler,
    .automatic = IC_DISC_AUTO_WHERE_APPLICABLE,
    .n_min = 1,
    .n_max = 40,
    .n_first = 4,
    .next_n = panel_next,
    .coarse_n = panel_coarse,
    .ratio = ic_seq_ratio,
    .levels = 2,
    .estimate = ic_estimate_pair,
    .order = 12.0,
    .est_factor = 3.0,
    .tail_order = 0.0,
    .resolve = 0.0,
    .n_trust = 1,
    .rate = 8.0,
    .margin = 1.0,
    .cap = 1.5,
    .one_step = 1,
    .applicable = panel_applicable,
    .cost = panel_cost,
};
