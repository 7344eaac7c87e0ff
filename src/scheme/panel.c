/* src/scheme/panel.c — graded panels in the angle for punches whose f is not analytic at known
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
 * Panels.  [0, pi/2] is cut at the singular angles: acos(c) for each breakpoint 0 < c < 1
 * (pi/2 for c = 0, an apex), with the order gam of f there (f ~ |s - c|^gam).  The panel that
 * touches a breakpoint carries, beside the interpolant at its Gauss-Legendre nodes, psi L_j
 * (psi = delta^gam, times log delta for an integer gam, delta = |u - acos c|): the pressure's
 * local form (s - c) log|s - c| at a kink, |s|^(k-1) or log|s| at an apex, times an analytic
 * factor (enriched_side); between it and the rest of its side lie 1 + n/5 plain panels graded
 * geometrically (the kernel's scale alpha0 puts structure there that four enrichment terms
 * do not carry).  The edge u = 0 is one panel with u^3 log u (the layer's (1-s) log(1-s) in
 * p* / sqrt(1-s^2)), its nodal functions u/u_j L_j (F(0) = 0, (25)).  The enrichment is
 * orthonormalised against the panel's polynomials (enrich_basis: psi L_j is nearly a
 * polynomial); an enriched panel is collocated at its p + pe Gauss-Legendre points clustered
 * towards the breakpoint (CLUSTER), the others at their nodes.  Every panel keeps its nodes as
 * offsets from its breakpoint, so that widths far below 1e-16 stay resolved at s = 1 and 0.
 *
 * Product integration.  1/sin x = 1/x + r1(x) (r1 analytic for |x| < pi) and
 * 1/sin y = 1/y + 1/(pi - y) + (analytic on [0, pi]): the three poles u = th, -th, pi - th are
 * integrated exactly against the interpolant (cauchy_weights: singularity subtraction, exact
 * for polynomials, near the panel; an upsampled Gauss-Legendre rule away from it), the
 * enrichment by a rule graded towards its breakpoint (enrich_rule, with subtraction where the
 * pole lies on the panel's side), the rest by the panels' rules (cauchy_rest).  The exponential
 * kernel, reduced to u >= 0,
 *
 *   int_{-1}^{1} p*(e) sgn(s-e) e^{-|s-e|/alpha0} de = int_0^{pi/2} F(u) sin u
 *       [sgn(s - cos u) e^{-|s - cos u|/alpha0} + e^{-(s + cos u)/alpha0}] du,
 *
 * by precomputed rules (kernel_rule) split at u = th where th lies inside, pieces no wider than
 * KPIECE alpha0 in e where a panel is wider, skipped where the kernel is below e^-KCUT.
 * int p* = 2 int_0^{pi/2} F(u) sin u du (24).  doc/theory.md §4, doc/validation.md.
 *
 * Resolution n (2..24): degree 4 + n on every panel (params_of).  The unknowns are F at the
 * nodes, the enrichment's coefficients and lam, m = N + 1.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_integration.h>

#include "disc/discretisation.h"
#include "impcontact.h"

#define MAX_DEG 32
#define UP_POINTS 48  /* the upsampled rule for poles near a panel */
#define KQ 32         /* Gauss-Legendre points of a kernel piece: degree 31 + 32 of e^(-z) over 4 alpha0 */
#define KPIECE 4.0    /* a kernel piece spans at most this many alpha0 in e */
#define KCUT 40.0     /* e^-40: a kernel contribution below rounding */
#define MAX_BREAK 8   /* more breakpoints (a fine table's knots): not this scheme's */
#define MAX_PANELS 512
#define EQ 16         /* Gauss-Legendre points of the outermost piece of the enrichment's graded
                       * rule (rho = 3.4 there: 3.4^-32 = 1e-17), one fewer every other level in
                       * (the pieces' share falls like 0.3^k), at least EQ_MIN */
#define EQ_MIN 4
#define ESIGMA 0.3    /* its grading towards the breakpoint: the singular end at 1.86 half-widths */
#define ELEVELS 36    /* at most down to 0.3^36 = 1.5e-19 of the panel (the wedge's log) */

typedef struct {
  double t[MAX_DEG], g[MAX_DEG], bw[MAX_DEG]; /* nodes, weights, barycentric weights on [-1, 1] */
  double D[MAX_DEG * MAX_DEG];                /* D[k p + j] = L_j'(t_k) */
  double U[UP_POINTS * MAX_DEG];              /* U[r p + j] = L_j(T_r) at the upsampled nodes */
} gl_rule;

/* A panel: u in anchor + [dm - half, dm + half], the offsets from the singular point it was
 * graded towards, so that panels of width 1e-30 next to u = 0 or pi/2 keep their nodes apart
 * (u itself resolves only 1e-16 there).  An enriched panel (pe > 0) touches its anchor, a
 * breakpoint, and adds psi(delta) L_j, delta = |u - anchor|, to its p nodal functions. */
typedef struct {
  double P, dm, half; /* anchor, signed offset of the midpoint, half-width */
  int dir, p, pe, first; /* side of the anchor; nodal functions, enrichment; first: at u = 0 */
  double gam;         /* enrichment psi = delta^gam, times log(delta) if logt */
  int logt, lev;      /* lev: the levels of its graded rule */
  size_t off;         /* its first unknown (nodal p, then pe enrichment) and collocation row */
  size_t nq;          /* enriched: the graded rule on [0, 2 half] in delta (qd, qw), psi L_j at */
  double *qd, *qw, *qv; /* its nodes (qv[r pe + j]) */
  double *qc, *qs;      /* cos u, sin u there */
  /* enriched: the functions the unknowns multiply, E_i = sum_j G_ij psi L_j + sum_q H_iq L_q:
   * psi L_j less its projection on the polynomials, orthonormalised (enrich_basis) */
  double *G, *H;
  /* the kernel's rule where no cut is needed (kernel_rule): offsets, weights times sin u, cos u,
   * and the raw functions there (kf[r (p + pe) + j]) */
  size_t nk, npc;      /* npc pieces, piece c the nodes pc0[c]..pc0[c + 1] on the offsets */
  double *kd, *kw, *ke, *kf; /* plo[c]..phi[c] (the enriched rule's levels; a plain panel whole) */
  size_t pc0[ELEVELS + 2];
  double plo[ELEVELS + 1], phi[ELEVELS + 1];
  double *kp, *km; /* exp(+-e/alpha0) at those nodes, for the alpha0 of the assembly under way */
} panel;

typedef struct {
  size_t np, N;
  panel pn[MAX_PANELS];
  double *P, *du, *u, *s, *sn;      /* nodal unknowns: anchor, offset, angle, cos, sin */
  double *rP, *rdu, *ru, *rs, *rsn; /* collocation rows: the same */
  gl_rule *rule[MAX_DEG + 1];
  double T[UP_POINTS], G[UP_POINTS]; /* the upsampled rule */
  double kx[KQ], kw[KQ];             /* the kernel pieces' rule */
  double ex[EQ + 1][EQ], ew[EQ + 1][EQ]; /* the enrichment's pieces' rules, ex[n] of n points */
  double *C; /* the Cauchy part and (24), assembled once (m x m): the full problem's lam column
              * follows rho through constant_part, which then only copies it */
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

/* Resolution n: degree 4 + n on every panel (at most MAX_DEG) with PE enrichment functions
 * where the pressure has a singular local form, and 1 + n/5 plain panels between a breakpoint's
 * enriched panel and the rest of its side (GRADE_RATIO): the kernel's scale alpha0 and the
 * large-beta0 edge layer put structure near the breakpoints that the enrichment's analytic
 * factor then need not carry (doc/validation.md, "The panel scheme"). */
#define PE 4             /* enrichment functions a panel: more only add rounding (validation.md) */
#define GRADE_RATIO 0.45 /* the singularity then lies 1.6 half-widths off a plain panel: rho = 3.2 */
#define CLUSTER 1.5      /* an enriched panel's collocation points, t -> ((1 + t)/2)^1.5 */
typedef struct {
  int p_out, pe, plain;
} mesh_params;

static mesh_params params_of(size_t n) {
  mesh_params m = {.p_out = 4 + (int)n, .pe = PE, .plain = 1 + (int)n / 5};
  if (m.p_out > MAX_DEG) m.p_out = MAX_DEG;
  return m;
}

static panel *add_panel(panel_state *st, double P, int dir, double lo, double hi, int p) {
  if (!(hi > lo) || st->np >= MAX_PANELS) return NULL;
  if (p > MAX_DEG) p = MAX_DEG;
  panel *pn = &st->pn[st->np++];
  *pn = (panel){.P = P, .dm = 0.5 * dir * (lo + hi), .half = 0.5 * (hi - lo), .dir = dir, .p = p,
                .first = P == 0.0 && lo == 0.0};
  return pn;
}

/* The side [0, D] of a breakpoint of order gam (f ~ |s - c|^gam): the enriched panel at the
 * breakpoint (psi = delta^gam, with log delta for an integer gam: the pressure's local form
 * (s - c) log|s - c|, |s|^(k-1), log|s|, each times an analytic function), then mp->plain
 * panels growing by 1/GRADE_RATIO to D. */
static int enriched_side(panel_state *st, double P, int dir, double D, double gam, const mesh_params *mp) {
  int pl = mp->plain;
  panel *e = add_panel(st, P, dir, 0.0, D * pow(GRADE_RATIO, pl), mp->p_out);
  if (!e) return IC_ENOMEM;
  for (int k = pl; k > 0; k--)
    if (!add_panel(st, P, dir, D * pow(GRADE_RATIO, k), D * pow(GRADE_RATIO, k - 1), mp->p_out)) return IC_ENOMEM;
  e->pe = mp->pe;
  e->gam = gam;
  e->logt = gam == floor(gam);
  return IC_OK;
}

/* The edge u = 0: one panel, enriched with the layer's edge terms u^3 log u (phi = p* / sin u
 * carries (1-s) log(1-s), (1-s) = 2 sin^2(u/2)); the nodal functions vanish at u = 0 (25). */
static int edge_panel(panel_state *st, double D, const mesh_params *mp) {
  panel *e = add_panel(st, 0.0, +1, 0.0, D, mp->p_out);
  if (!e) return IC_ENOMEM;
  e->pe = mp->pe;
  e->gam = 3.0;
  e->logt = 1;
  return IC_OK;
}

/* The singular angles: 0 (the edge), acos(c) for the punch's breakpoints 0 < c < 1, ascending,
 * then pi/2, with their orders (ord[k]); *apex: c = 0 (a power law's apex at pi/2) is one, of
 * order *apex_ord.  Returns the segments' count. */
static size_t singular_angles(const ic_punch *pu, double *th, double *ord, int *apex, double *apex_ord) {
  double c[2 * MAX_BREAK + 2], o[2 * MAX_BREAK + 2];
  size_t nb = ic_punch_breakpoints(pu, c, o, sizeof c / sizeof *c), k = 0;
  *apex = 0;
  th[k] = 0.0, ord[k++] = 0.0;
  for (size_t i = 0; i < nb && i < sizeof c / sizeof *c; i++) {
    if (fabs(c[i]) < 1e-14) *apex = 1, *apex_ord = o[i];
    else if (c[i] > 0 && c[i] < 1 && k < MAX_BREAK + 1) th[k] = acos(c[i]), ord[k++] = o[i];
  }
  for (size_t i = 1; i < k; i++)
    for (size_t j = i; j > 0 && th[j - 1] > th[j]; j--) {
      double x = th[j], y = ord[j];
      th[j] = th[j - 1], ord[j] = ord[j - 1], th[j - 1] = x, ord[j - 1] = y;
    }
  th[k] = 0.5 * M_PI;
  return k;
}

/* Each segment between singular angles: graded towards the edge u = 0, enriched at a
 * breakpoint or the apex (split at the midpoint where both ends are singular). */
static int mesh_build(panel_state *st, const ic_punch *pu, size_t n) {
  mesh_params mp = params_of(n);
  double th[MAX_BREAK + 2], ord[MAX_BREAK + 2], apex_ord = 0.0;
  int apex, s = IC_OK;
  size_t k = singular_angles(pu, th, ord, &apex, &apex_ord);
  for (size_t i = 0; i < k && !s; i++) {
    int right = i + 1 < k || apex; /* a breakpoint, or the apex at pi/2 */
    double D = th[i + 1] - th[i], Dl = right ? 0.5 * D : D;
    s = i > 0 ? enriched_side(st, th[i], +1, Dl, ord[i], &mp) : edge_panel(st, Dl, &mp);
    if (!s && right) s = enriched_side(st, th[i + 1], -1, 0.5 * D, i + 1 < k ? ord[i + 1] : apex_ord, &mp);
  }
  if (s) return s;
  size_t N = 0;
  for (size_t j = 0; j < st->np; j++) st->pn[j].off = N, N += (size_t)(st->pn[j].p + st->pn[j].pe);
  st->N = N;
  return IC_OK;
}

/* ---- the scheme's state */

/* psi in the panel's own scale (delta/(2 half)): delta log(delta) would carry log(2 half)
 * times a polynomial, which the nodal functions hold already */
static double psi(const panel *P, double delta) {
  double x = delta / (2.0 * P->half), v = P->gam == 0.0 ? 1.0 : pow(x, P->gam);
  return P->logt ? v * log(x) : v;
}

/* The panel's nodal functions' argument t at the distance delta from its anchor */
static double t_of(const panel *P, double delta) { return (P->dir * delta - P->dm) / P->half; }

/* The enriched panel's graded rule: pieces [D sigma^(k+1), D sigma^k] towards delta = 0
 * (ESIGMA, ELEVELS), EQ points each, and psi(delta) L_j(t) at its nodes. */
/* Level k's share of an integral of psi is about 0.3^(k (1 + gam)): the points it needs fall
 * by (1 + gam)/2 a level (3.4^-2 per point, 0.3^(1 + gam) per level), and the levels end
 * where the share is below 1e-22. */
static int eq_at(const panel *P, int k) {
  int n = EQ - (int)floor(0.5 * k * (1.0 + fmax(P->gam, 0.0)));
  return n < EQ_MIN ? EQ_MIN : n;
}
static int levels_of(double gam) {
  int l = (int)ceil(42.0 / (1.0 + fmax(gam, 0.0)));
  return l > ELEVELS ? ELEVELS : l;
}

static int enrich_rule(panel_state *st, panel *P) {
  size_t nq = 0;
  P->lev = levels_of(P->gam);
  for (int k = 0; k <= P->lev; k++) nq += (size_t)eq_at(P, k);
  P->qd = malloc(nq * sizeof(double)), P->qw = malloc(nq * sizeof(double));
  P->qv = malloc(nq * (size_t)P->pe * sizeof(double));
  P->qc = malloc(nq * sizeof(double)), P->qs = malloc(nq * sizeof(double));
  if (!P->qd || !P->qw || !P->qv || !P->qc || !P->qs) return IC_ENOMEM;
  double D = 2.0 * P->half, L[MAX_DEG];
  const gl_rule *R = st->rule[P->pe];
  size_t r = 0;
  for (int k = P->lev; k >= 0; k--) {
    double lo = k == P->lev ? 0.0 : D * pow(ESIGMA, k + 1), hi = D * pow(ESIGMA, k);
    double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    int n = eq_at(P, k);
    for (int q = 0; q < n; q++, r++) {
      double d = mid + half * st->ex[n][q], ps = psi(P, d);
      P->qd[r] = d, P->qw[r] = half * st->ew[n][q];
      cos_sin(P->P, P->dir * d, &P->qc[r], &P->qs[r]);
      lagrange(R, P->pe, t_of(P, d), L);
      for (int j = 0; j < P->pe; j++) P->qv[r * (size_t)P->pe + (size_t)j] = ps * L[j];
    }
  }
  P->nq = nq;
  return IC_OK;
}

/* Modified Gram-Schmidt of vector i (length nq, stride ld, in v) against vectors 0..i-1, all
 * with the rule's weights w; the combination in c (row i of an n x n matrix, c[i][k] over the
 * original vectors, the first i rows already orthonormal combinations). */
static void mgs_step(double *v, size_t ld, size_t nq, const double *w, int i, double *c, int n) {
  for (int k = 0; k < n; k++) c[i * n + k] = k == i;
  for (int k = 0; k < i; k++) {
    double dot = 0.0;
    for (size_t r = 0; r < nq; r++) dot += w[r] * v[r * ld + (size_t)i] * v[r * ld + (size_t)k];
    for (size_t r = 0; r < nq; r++) v[r * ld + (size_t)i] -= dot * v[r * ld + (size_t)k];
    for (int l = 0; l < n; l++) c[i * n + l] -= dot * c[k * n + l];
  }
  double nrm = 0.0;
  for (size_t r = 0; r < nq; r++) nrm += w[r] * v[r * ld + (size_t)i] * v[r * ld + (size_t)i];
  nrm = nrm > 0 ? 1.0 / sqrt(nrm) : 1.0;
  for (size_t r = 0; r < nq; r++) v[r * ld + (size_t)i] *= nrm;
  for (int l = 0; l < n; l++) c[i * n + l] *= nrm;
}

/* Why: psi L_j is close to a polynomial of degree p (delta log delta is, to 1/p^2), so the raw
 * set {L_q} + {psi L_j} is nearly dependent (rcond 1e-9 at pe = 4) and the solve loses what the
 * basis gains.  E_i spans the same space: the residuals of psi L_j after their projection on the
 * panel's nodal functions, orthonormalised (modified Gram-Schmidt in the graded rule's inner
 * product: the nodal functions first, then the residuals).  Any G, H give the same discrete
 * solution up to rounding; these keep it well conditioned. */
static void basis_at(const panel_state *st, const panel *P, double d, double *f);

static int enrich_basis(panel_state *st, panel *P) {
  int p = P->p, pe = P->pe, nf = p + pe;
  size_t nq = P->nq;
  double *v = malloc(nq * (size_t)nf * sizeof(double)), *c = calloc((size_t)(nf * nf), sizeof(double));
  P->G = calloc((size_t)(pe * pe), sizeof(double)), P->H = calloc((size_t)(pe * p), sizeof(double));
  if (!v || !c || !P->G || !P->H) {
    free(v), free(c);
    return IC_ENOMEM;
  }
  for (size_t r = 0; r < nq; r++) basis_at(st, P, P->dir * P->qd[r], v + r * (size_t)nf);
  for (int i = 0; i < nf; i++) mgs_step(v, (size_t)nf, nq, P->qw, i, c, nf);
  for (int i = 0; i < pe; i++) { /* E_i = the orthonormal vector p + i, over the raw functions */
    for (int j = 0; j < pe; j++) P->G[i * pe + j] = c[(p + i) * nf + p + j];
    for (int q = 0; q < p; q++) P->H[i * p + q] = c[(p + i) * nf + q];
  }
  free(v), free(c);
  return IC_OK;
}

/* Values (or integrals) v of the raw functions L_q, psi L_j of panel P to those of L_q, E_i. */
static void to_basis(const panel *P, double *v) {
  int p = P->p, pe = P->pe;
  if (!pe) return;
  double e[MAX_DEG];
  for (int i = 0; i < pe; i++) {
    double x = 0.0;
    for (int j = 0; j < pe; j++) x += P->G[i * pe + j] * v[p + j];
    for (int q = 0; q < p; q++) x += P->H[i * p + q] * v[q];
    e[i] = x;
  }
  for (int i = 0; i < pe; i++) v[p + i] = e[i];
}

static void panel_free(panel_state *st) {
  if (!st) return;
  for (int p = 0; p <= MAX_DEG; p++) free(st->rule[p]);
  for (size_t k = 0; k < st->np; k++)
    free(st->pn[k].qd), free(st->pn[k].qw), free(st->pn[k].qv), free(st->pn[k].G), free(st->pn[k].H),
        free(st->pn[k].qc), free(st->pn[k].qs),
        free(st->pn[k].kd), free(st->pn[k].kw), free(st->pn[k].ke), free(st->pn[k].kf), free(st->pn[k].kp),
        free(st->pn[k].km);
  free(st->C);
  free(st->P), free(st->du), free(st->u), free(st->s), free(st->sn);
  free(st->rP), free(st->rdu), free(st->ru), free(st->rs), free(st->rsn), free(st);
}

/* Nodes, collocation points (an enriched panel's: Gauss-Legendre of its p + pe unknowns;
 * pe = p keeps them off the nodes), rules. */
static int panel_points(panel_state *st) {
  for (size_t j = 0; j < st->np; j++) {
    panel *P = &st->pn[j];
    int rules[2] = {P->p, P->pe};
    for (int k = 0; k < 2; k++)
      if (rules[k] && !st->rule[rules[k]] && !(st->rule[rules[k]] = rule_new(rules[k], st->T))) return IC_ENOMEM;
    const gl_rule *R = st->rule[P->p];
    double t[2 * MAX_DEG], w[2 * MAX_DEG];
    int nr = P->p + P->pe;
    if (P->pe) gl_points((size_t)nr, t, w);
    for (int q = 0; q < nr; q++) {
      size_t k = P->off + (size_t)q;
      if (q < P->p) {
        st->P[k] = P->P, st->du[k] = P->dm + P->half * R->t[q], st->u[k] = P->P + st->du[k];
        cos_sin(P->P, st->du[k], &st->s[k], &st->sn[k]);
      }
      double tq = P->pe ? t[q] : R->t[q];
      if (P->pe) { /* clustered towards the anchor */
        double x = pow(0.5 * (1.0 + tq), CLUSTER);
        st->rdu[k] = P->dir * 2.0 * P->half * x;
      } else
        st->rdu[k] = P->dm + P->half * tq;
      st->rP[k] = P->P, st->ru[k] = P->P + st->rdu[k];
      cos_sin(P->P, st->rdu[k], &st->rs[k], &st->rsn[k]);
    }
    if (P->pe && (enrich_rule(st, P) || enrich_basis(st, P))) return IC_ENOMEM; /* after the nodes */
  }
  return IC_OK;
}

static void cauchy_assemble(const panel_state *st, size_t m, double *C);
static int kernel_rule(const panel_state *st, panel *P);

static int panel_init(ic_disc *d) {
  panel_state *st = calloc(1, sizeof *st);
  if (!st) return IC_ENOMEM;
  int s = mesh_build(st, &d->punch, d->n);
  gl_points(UP_POINTS, st->T, st->G);
  gl_points(KQ, st->kx, st->kw);
  for (int q = EQ_MIN; q <= EQ; q++) gl_points((size_t)q, st->ex[q], st->ew[q]);
  size_t N = st->N;
  double **arr[] = {&st->P, &st->du, &st->u, &st->s, &st->sn, &st->rP, &st->rdu, &st->ru, &st->rs, &st->rsn};
  for (size_t k = 0; k < sizeof arr / sizeof *arr && !s; k++)
    if (!(*arr[k] = calloc(N, sizeof(double)))) s = IC_ENOMEM;
  if (!s) s = panel_points(st);
  for (size_t k = 0; k < st->np && !s; k++) s = kernel_rule(st, &st->pn[k]);
  if (!s && !(st->C = malloc((N + 1) * (N + 1) * sizeof(double)))) s = IC_ENOMEM;
  if (!s) cauchy_assemble(st, N + 1, st->C);
  if (s) {
    panel_free(st);
    return s;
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
/* r1(u - th) + (1/sin y - 1/y - 1/(pi - y)), y = u + th (analytic on [0, pi]), from x = u - th, y = u + th, py = pi - y and the sines and cosines of
 * u and th: sin(u -+ th) by the addition theorems (no sin() a node and row) where that loses
 * nothing that matters, sin(u - th) directly for |x| < 0.1 (there the difference would cancel). */
static double cauchy_rest(double x, double y, double py, double su, double cu, double st_, double ct) {
  double a = fabs(x) < 0.1 ? r1(x) : 1.0 / (su * ct - cu * st_) - 1.0 / x;
  double sy = su * ct + cu * st_; /* sin y = sin py: a sum of two positive terms */
  return a + 1.0 / sy - 1.0 / y - 1.0 / py;
}

/* int_0^{2 half} psi L_j / (delta - dy) d delta for the enriched panel P: by subtraction of
 * psi L_j(dy) where dy lies on the panel's side of its anchor (the quotient is then smooth
 * but for psi's own singularity, which the graded rule resolves), else directly. */
static void enrich_cauchy(const panel_state *st, const panel *P, double dy, double *w) {
  int pe = P->pe;
  double D = 2.0 * P->half, S = 0.0, gy[MAX_DEG];
  int sub = dy > 0 && dy < 2.0 * D;
  if (sub) {
    double L[MAX_DEG], ps = psi(P, dy);
    lagrange(st->rule[pe], pe, t_of(P, dy), L);
    for (int j = 0; j < pe; j++) gy[j] = ps * L[j];
  }
  for (int j = 0; j < pe; j++) w[j] = 0.0;
  for (size_t r = 0; r < P->nq; r++) {
    double f = P->qw[r] / (P->qd[r] - dy);
    const double *v = P->qv + r * (size_t)pe;
    for (int j = 0; j < pe; j++) w[j] += f * v[j];
    S += f;
  }
  if (sub) {
    double c = log(fabs((D - dy) / dy)) - S;
    for (int j = 0; j < pe; j++) w[j] += gy[j] * c;
  }
}

/* Row i's Cauchy entries of panel P into row (pi times them, the panel's p + pe functions):
 * the poles u = th, -th and pi - th exactly (each as an anchor and an offset), the rest by the
 * panel's rule. */
static void cauchy_panel(const panel_state *st, const panel *P, size_t i, double *row) {
  const gl_rule *R = st->rule[P->p];
  double A = st->rP[i], di = st->rdu[i], th = st->ru[i], w[MAX_DEG];
  int p = P->p, pe = P->pe;
  int own = !pe && i >= P->off && i < P->off + (size_t)p ? (int)(i - P->off) : -1;
  const double ya[3] = {A, -A, M_PI - A}, yd[3] = {di, -di, -di}, sg[3] = {1.0, 1.0, -1.0};
  const double y[3] = {th, -th, M_PI - th};
  for (int j = 0; j < p + pe; j++) row[j] = 0.0;
  for (int k = 0; k < 3; k++) {
    cauchy_weights(st, R, p, gap(ya[k], yd[k], P->P, P->dm) / P->half, k == 0 ? own : -1, w);
    for (int j = 0; j < p; j++) {
      /* the panel at u = 0: (u/u_j) L_j, int = (1/u_j) (int L_j du + y int L_j/(u - y) du) */
      double v = P->first ? (P->half * R->g[j] + y[k] * w[j]) / st->u[P->off + (size_t)j] : w[j];
      row[j] += sg[k] * v;
    }
    if (!pe) continue;
    enrich_cauchy(st, P, P->dir * gap(ya[k], yd[k], P->P, 0.0), w); /* u - y = dir (delta - dy) */
    for (int j = 0; j < pe; j++) row[p + j] += sg[k] * P->dir * w[j];
  }
  for (int j = 0; j < p; j++) {
    size_t q = P->off + (size_t)j;
    double x = gap(P->P, st->du[q], A, di), yy = st->u[q] + th, py = gap(M_PI - A, -di, P->P, st->du[q]);
    row[j] += P->half * R->g[j] * cauchy_rest(x, yy, py, st->sn[q], st->s[q], st->rsn[i], st->rs[i]);
  }
  for (size_t r = 0; r < P->nq; r++) {
    double d = P->dir * P->qd[r], x = gap(P->P, d, A, di), py = gap(M_PI - A, -di, P->P, d);
    double f = P->qw[r] * cauchy_rest(x, P->P + d + th, py, P->qs[r], P->qc[r], st->rsn[i], st->rs[i]);
    for (int j = 0; j < pe; j++) row[p + j] += f * P->qv[r * (size_t)pe + (size_t)j];
  }
  to_basis(P, row);
}

/* The Cauchy rows and (24) into C (m x m, the lam column left 0). */
static void cauchy_assemble(const panel_state *st, size_t m, double *C) {
  size_t N = st->N;
  double row[2 * MAX_DEG];
  memset(C, 0, m * m * sizeof(double));
  for (size_t i = 0; i < N; i++)
    for (size_t k = 0; k < st->np; k++) {
      const panel *P = &st->pn[k];
      cauchy_panel(st, P, i, row);
      for (int j = 0; j < P->p + P->pe; j++) C[i + (P->off + (size_t)j) * m] = row[j] / M_PI;
    }
  for (size_t k = 0; k < st->np; k++) { /* (24): 2 int_0^{pi/2} F sin u du */
    const panel *P = &st->pn[k];
    const gl_rule *R = st->rule[P->p];
    for (int j = 0; j < P->p; j++) row[j] = 2.0 * P->half * R->g[j] * st->sn[P->off + (size_t)j];
    for (int j = 0; j < P->pe; j++) row[P->p + j] = 0.0;
    for (size_t r = 0; r < P->nq; r++) {
      double c, sn;
      cos_sin(P->P, P->dir * P->qd[r], &c, &sn);
      for (int j = 0; j < P->pe; j++) row[P->p + j] += 2.0 * P->qw[r] * sn * P->qv[r * (size_t)P->pe + (size_t)j];
    }
    to_basis(P, row);
    for (int j = 0; j < P->p + P->pe; j++) C[N + (P->off + (size_t)j) * m] = row[j];
  }
}

static int panel_constant(const ic_disc *d, double *M0, double *b) {
  const panel_state *st = d->state;
  size_t N = st->N, m = d->m;
  memcpy(M0, st->C, m * m * sizeof(double));
  memset(b, 0, m * sizeof(double));
  for (size_t i = 0; i < N; i++) M0[i + N * m] = -ic_punch_rhs(&d->punch, st->rs[i]);
  b[N] = 1.0;
  return IC_OK;
}

/* The reduced kernel at s = cos th, e = cos u, x = u - th (its sign the side: e > s for
 * x < 0), and its alpha0-derivative into *dk. */
static double kred(double s, double th, double u, double e, double x, double alpha, double *dk) {
  /* |s - e|, without cancellation where the angles are close */
  double z = fabs(x) > 0.01 ? fabs(s - e) : 2.0 * sin(0.5 * (u + th)) * sin(0.5 * fabs(x));
  double side = x < 0 ? -1.0 : 1.0, ea = exp(-z / alpha), zb = s + e, eb = exp(-zb / alpha);
  *dk = (side * z * ea + zb * eb) / (alpha * alpha);
  return side * ea + eb;
}

/* The functions of panel P at the offset d (signed) into f (p + pe values). */
static void basis_at(const panel_state *st, const panel *P, double d, double *f) {
  double L[MAX_DEG];
  lagrange(st->rule[P->p], P->p, (d - P->dm) / P->half, L);
  for (int j = 0; j < P->p; j++) f[j] = P->first ? L[j] * d / st->du[P->off + (size_t)j] : L[j];
  if (!P->pe) return;
  double delta = P->dir * d, ps = psi(P, delta);
  lagrange(st->rule[P->pe], P->pe, t_of(P, delta), L);
  for (int j = 0; j < P->pe; j++) f[P->p + j] = ps * L[j];
}

/* Add sum_q w_q K(s_i, u_q) f(u_q) over EQ or KQ Gauss-Legendre points of the offsets [lo, hi]. */
static void kernel_piece(const panel_state *st, const panel *P, size_t i, double alpha, double lo, double hi,
                         int nq, const double *x, const double *wq, double *acc, double *dacc) {
  double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo), f[2 * MAX_DEG];
  int nf = P->p + P->pe;
  for (int q = 0; q < nq; q++) {
    double d = mid + half * x[q], e, snu, dk;
    cos_sin(P->P, d, &e, &snu);
    double w = half * wq[q] * snu;
    double kv = w * kred(st->rs[i], st->ru[i], P->P + d, e, gap(P->P, d, st->rP[i], st->rdu[i]), alpha, &dk);
    dk *= w;
    basis_at(st, P, d, f);
    for (int j = 0; j < nf; j++) acc[j] += kv * f[j], dacc[j] += dk * f[j];
  }
}

/* The panel in pieces of offsets: at the enrichment's graded cuts, split at th where th lies
 * inside, each part cut into at most KPIECE alpha0 in e, pieces where the kernel is below
 * e^-KCUT skipped. */
static void kernel_pieces(const panel_state *st, const panel *P, size_t i, double alpha, double *acc, double *dacc) {
  double s = st->rs[i], lo0 = P->dm - P->half, hi0 = P->dm + P->half;
  double xi = gap(st->rP[i], st->rdu[i], P->P, 0.0); /* th's offset from the anchor */
  double cut[ELEVELS + 4];
  int nc = 0;
  cut[nc++] = lo0;
  if (P->pe) /* towards the anchor: dir = +1 from lo0 = 0 up, dir = -1 from hi0 = 0 down */
    for (int k = P->lev; k >= 1; k--) cut[nc++] = P->dir * 2.0 * P->half * pow(ESIGMA, k);
  cut[nc++] = hi0;
  for (int a = 1; a < nc; a++) /* ascending, then th inserted */
    for (int b = a; b > 0 && cut[b - 1] > cut[b]; b--) {
      double t = cut[b];
      cut[b] = cut[b - 1], cut[b - 1] = t;
    }
  for (int a = 0; a + 1 < nc; a++)
    if (xi > cut[a] && xi < cut[a + 1]) {
      memmove(cut + a + 2, cut + a + 1, (size_t)(nc - a - 1) * sizeof(double));
      cut[a + 1] = xi, nc++;
      break;
    }
  for (int c = 0; c + 1 < nc; c++) {
    double e0, e1, sn;
    cos_sin(P->P, cut[c], &e0, &sn);
    cos_sin(P->P, cut[c + 1], &e1, &sn);
    double dmin = cut[c + 1] <= xi ? e1 - s : s - e0; /* e > s on the side u < th */
    if (!(fmax(dmin, 0.0) / alpha < KCUT || (s + e1) / alpha < KCUT)) continue;
    size_t np = (size_t)ceil((e0 - e1) / (KPIECE * alpha));
    if (np < 1) np = 1;
    double lo = cut[c];
    for (size_t k = 1; k <= np; k++) {
      double hi = k == np ? cut[c + 1] : acos(e0 - (double)k * (e0 - e1) / (double)np) - P->P;
      if (P->pe) kernel_piece(st, P, i, alpha, lo, hi, EQ, st->ex[EQ], st->ew[EQ], acc, dacc);
      else kernel_piece(st, P, i, alpha, lo, hi, KQ, st->kx, st->kw, acc, dacc);
      lo = hi;
    }
  }
}

static void basis_at(const panel_state *st, const panel *P, double d, double *f);

/* The rule of a panel's kernel integrals where no cut is needed (th outside the panel, the
 * panel within KPIECE alpha0 in e): the enriched panel's graded rule, a plain panel's KQ
 * points; the functions there in their final basis. */
static int kernel_rule(const panel_state *st, panel *P) {
  int nf = P->p + P->pe;
  size_t nk = P->pe ? P->nq : KQ, skip = 0;
  P->kd = malloc(nk * sizeof(double)), P->kw = malloc(nk * sizeof(double)), P->ke = malloc(nk * sizeof(double));
  P->kf = malloc(nk * (size_t)nf * sizeof(double));
  P->kp = malloc(nk * sizeof(double)), P->km = malloc(nk * sizeof(double));
  if (!P->kd || !P->kw || !P->ke || !P->kf || !P->kp || !P->km) return IC_ENOMEM;
  if (P->pe) { /* the levels, innermost first, as enrich_rule laid them out */
    double D = 2.0 * P->half;
    size_t r = 0;
    P->npc = 0;
    for (int k = P->lev; k >= 0; k--, P->npc++) {
      double lo = k == P->lev ? 0.0 : D * pow(ESIGMA, k + 1), hi = D * pow(ESIGMA, k);
      P->pc0[P->npc] = r;
      P->plo[P->npc] = P->dir > 0 ? lo : -hi, P->phi[P->npc] = P->dir > 0 ? hi : -lo;
      r += (size_t)eq_at(P, k);
    }
    P->pc0[P->npc] = r;
  } else
    P->npc = 1, P->pc0[0] = 0, P->pc0[1] = KQ, P->plo[0] = P->dm - P->half, P->phi[0] = P->dm + P->half;
  for (size_t r = 0; r < nk; r++) {
    double d, w, e, sn;
    if (P->pe) d = P->dir * P->qd[skip + r], w = P->qw[skip + r];
    else d = P->dm + P->half * st->kx[r], w = P->half * st->kw[r];
    cos_sin(P->P, d, &e, &sn);
    P->kd[r] = d, P->kw[r] = w * sn, P->ke[r] = e;
    basis_at(st, P, d, P->kf + r * (size_t)nf);
    to_basis(P, P->kf + r * (size_t)nf);
  }
  P->nk = nk;
  return IC_OK;
}

/* The same by the precomputed rule: exp(-|s - e|/alpha0) = exp(-+s/alpha0) exp(+-e/alpha0), the
 * node factors (kp, km) computed once per assembly, the row's (sp = exp(s/alpha0), sm) once per
 * row: two exponentials a node instead of two a node and row.  |s - e| itself (dK's factor)
 * without cancellation where the angles are close. */
static void kernel_fast(const panel_state *st, const panel *P, size_t i, double alpha, double sp, double sm,
                        size_t r0, size_t r1, double *acc, double *dacc) {
  int nf = P->p + P->pe;
  double s = st->rs[i], th = st->ru[i], a2 = alpha * alpha;
  for (size_t r = r0; r < r1; r++) {
    double x = gap(P->P, P->kd[r], st->rP[i], st->rdu[i]), e = P->ke[r];
    double z = fabs(x) > 0.01 ? fabs(s - e) : 2.0 * sin(0.5 * (P->P + P->kd[r] + th)) * sin(0.5 * fabs(x));
    double ea = x < 0 ? P->km[r] * sp : P->kp[r] * sm, eb = sm * P->km[r], side = x < 0 ? -1.0 : 1.0;
    double w = P->kw[r], a = w * (side * ea + eb), b = w * (side * z * ea + (s + e) * eb) / a2;
    const double *f = P->kf + r * (size_t)nf;
    for (int j = 0; j < nf; j++) acc[j] += a * f[j], dacc[j] += b * f[j];
  }
}

/* Row i's kernel entries of panel P (acc, dacc: its p + pe columns), by the panel's own nodes
 * where its rule integrates the kernel to rounding (the remainder of Gauss-Legendre for e^-z
 * over r = width/(2 alpha0) is about r^(p+1)/(p+1)!), else by pieces. */
static void kernel_panel(const panel_state *st, const panel *P, size_t i, double alpha, double sp, double sm,
                         double *acc, double *dacc) {
  double s = st->rs[i], xa = gap(P->P, P->dm - P->half, st->rP[i], st->rdu[i]), xb = xa + 2.0 * P->half;
  double ea, eb, sn;
  cos_sin(P->P, P->dm - P->half, &ea, &sn);
  cos_sin(P->P, P->dm + P->half, &eb, &sn);
  int p = P->p, inside = xa < 0 && xb > 0;
  for (int j = 0; j < p + P->pe; j++) acc[j] = dacc[j] = 0.0;
  double dist = inside ? 0.0 : fmin(fabs(s - ea), fabs(s - eb));
  if (dist / alpha >= KCUT && (s + eb) / alpha >= KCUT) return; /* below rounding */
  double r = (ea - eb) / (2.0 * alpha);
  if (!P->pe && !inside && (r == 0.0 || (p + 1) * log(r) - lgamma(p + 2.0) < -39.0)) {
    const gl_rule *R = st->rule[p];
    for (int j = 0; j < p; j++) {
      size_t q = P->off + (size_t)j;
      double dk, k = kred(s, st->ru[i], st->u[q], st->s[q], gap(P->P, st->du[q], st->rP[i], st->rdu[i]), alpha, &dk);
      double w = P->half * R->g[j] * st->sn[q];
      acc[j] = w * k, dacc[j] = w * dk;
    }
    return;
  }
  if (P->nk && r <= KPIECE / 2.0 && sp > 0) {
    if (!inside) {
      kernel_fast(st, P, i, alpha, sp, sm, 0, P->nk, acc, dacc);
      return;
    }
    /* th inside: the rule's pieces but the one holding th, that one split there (the kernel's
     * jump), its contribution in the raw functions turned into the final ones */
    double xi = gap(st->rP[i], st->rdu[i], P->P, 0.0), ra[2 * MAX_DEG], rd[2 * MAX_DEG];
    for (int j = 0; j < p + P->pe; j++) ra[j] = rd[j] = 0.0;
    for (size_t c = 0; c < P->npc; c++) {
      if (!(xi > P->plo[c] && xi < P->phi[c])) {
        kernel_fast(st, P, i, alpha, sp, sm, P->pc0[c], P->pc0[c + 1], acc, dacc);
        continue;
      }
      const double *x = P->pe ? st->ex[EQ] : st->kx, *w = P->pe ? st->ew[EQ] : st->kw;
      int nq = P->pe ? EQ : KQ;
      kernel_piece(st, P, i, alpha, P->plo[c], xi, nq, x, w, ra, rd);
      kernel_piece(st, P, i, alpha, xi, P->phi[c], nq, x, w, ra, rd);
    }
    to_basis(P, ra);
    to_basis(P, rd);
    for (int j = 0; j < p + P->pe; j++) acc[j] += ra[j], dacc[j] += rd[j];
    return;
  }
  kernel_pieces(st, P, i, alpha, acc, dacc);
  to_basis(P, acc);
  to_basis(P, dacc);
}

static int panel_kernel(const ic_disc *d, double alpha0, double *K, double *dK) {
  const panel_state *st = d->state;
  size_t N = st->N, m = d->m;
  memset(K, 0, m * m * sizeof(double));
  if (dK) memset(dK, 0, m * m * sizeof(double));
  if (!(alpha0 > 0)) return IC_OK;
  double acc[2 * MAX_DEG], dacc[2 * MAX_DEG];
  int separable = 1.0 / alpha0 < 600.0; /* exp(1/alpha0) in range */
  for (size_t k = 0; k < st->np && separable; k++) {
    panel *P = (panel *)&st->pn[k]; /* the scratch of this assembly */
    for (size_t r = 0; r < P->nk; r++) P->kp[r] = exp(P->ke[r] / alpha0), P->km[r] = 1.0 / P->kp[r];
  }
  for (size_t i = 0; i < N; i++) {
    double sp = separable ? exp(st->rs[i] / alpha0) : 0.0, sm = separable ? 1.0 / sp : 0.0;
    for (size_t k = 0; k < st->np; k++) {
      const panel *P = &st->pn[k];
      kernel_panel(st, P, i, alpha0, sp, sm, acc, dacc);
      for (int j = 0; j < P->p + P->pe; j++) {
        K[i + (P->off + (size_t)j) * m] = acc[j];
        if (dK) dK[i + (P->off + (size_t)j) * m] = dacc[j];
      }
    }
  }
  return IC_OK;
}

/* p*(s): the functions of the panel that holds u = acos|s|, found by the offset from each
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
  const panel *P = &st->pn[best];
  if (fabs(t) > 1.0) dq = P->dm + (t > 0 ? P->half : -P->half);
  /* at the anchor itself: psi's limit, or where psi is unbounded (the wedge's log, k < 1) its
   * value 1e-12 of the panel off, the discretisation's finite stand-in (pipeline.c warns) */
  double dmin = P->gam > 0 ? 1e-300 : 2e-12 * P->half;
  if (P->pe && P->dir * dq < dmin) dq = P->dir * dmin;
  double f[2 * MAX_DEG], sum = 0.0;
  basis_at(st, P, dq, f);
  to_basis(P, f);
  for (int j = 0; j < P->p + P->pe; j++) sum += f[j] * x[P->off + (size_t)j];
  return sum;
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

/* n = 6, 8, 10, ...: a step adds 2 to every panel's degree and a level of the edge's grading */
static size_t panel_next(size_t n) { return n < 6 ? 6 : n + 2; }
static size_t panel_coarse(size_t n) { return n > 3 ? n - 2 : 1; }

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
    .n_min = 2,
    .n_max = 24,
    .n_first = 8,
    .next_n = panel_next,
    .coarse_n = panel_coarse,
    .ratio = ic_seq_ratio,
    .meshes_breakpoints = 1,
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
