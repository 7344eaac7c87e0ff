/* src/problem/asymmetric.c — the asymmetric contact: a tilted punch, or a moment (eccentric load) with
 * the tilt unknown; both contact ends unknown (doc/theory.md, general punches).
 *
 * Contact on (c - a, c + a), s = (x - c)/a, p*(s) = a p(c + a s)/P.  The equation is
 *
 *   (1/pi) PV int p*(e)/(s-e) de + L[p*](s) = (mu a/((1-nu) P)) (g'(c + a s) - tilt),
 *   int p* = 1 (24),   p*(+-1) = 0 (25),
 *
 * L the layer's term: beta0 int p*(e) sgn(s-e) e^{-|s-e|/alpha0} de (two-parameter model,
 * alpha0 = sqrt(2t/k)/a, beta0 = a mu/(4t(1-nu))) or -2 kappa p*'(s) (Winkler, kappa =
 * mu/(2k(1-nu)a)).  With a moment M about x = 0 given, the tilt is unknown and
 *
 *   M = int p x dx = P (c + a int s p*(s) ds).
 *
 * Bases (basis_of).  The plain angle: the unreduced Chebyshev-U expansion p* = sqrt(1-s^2)
 * sum_{j<N} c_j U_j(s), i.e. p*(cos th) = sum c_j sin((j+1) th): both ends bounded and zero,
 * so (25) is built in at both ends.  Its Cauchy image is exact, (1/pi) PV int sqrt(1-e^2)
 * U_j(e)/(s-e) de = T_{j+1}(s); int p* = (pi/2) c_0, so (24) fixes c_0 = 2/pi; int s p* =
 * (pi/4) c_1.  It converges like n^-4 for the cylinder on the layer (the edge terms
 * (1-s) log(1-s)): n = 210 for tol 1e-8 on the tilted default cylinder.
 *
 * The mapped angle (smooth punches on the two-parameter layer and the plane boundary): the
 * same sine series in t, th = g(t) = t - (a/2) sin 2t (scheme/mapped.c's map and a, without
 * its symmetry: every mode j, on the whole of [0, pi]), p*(cos g(t)) = sum c_j sin((j+1) t),
 * collocated at t_i = (2i+1) pi/(2(N+1)); the nodes crowd the edges (g'(0) = g'(pi) = 1 - a)
 * and the edge layer is resolved: N = 41 for the same 1e-8.  Its Cauchy image is cos((j+1) t)
 * plus a smooth correction by the trapezoidal rule (mapped_cauchy), int p* and int s p*
 * quadratures in t, (24) an equation (all c_j free); the pressure at s needs t = g^-1(acos s)
 * (ic_map_inverse, mapped_angle.h).
 *
 * The layer's columns, in either angle (th = g(t), g(t) = t for the plain one),
 *
 *   G_j(s) = int_0^pi sin((j+1) t) sin g(t) g'(t) sgn(s - cos g(t)) e^{-|s - cos g(t)|/alpha0} dt,
 *
 * are integrated by product integration over the whole of [0, pi] (no symmetry): at each
 * collocation angle t_i the integral is split at t = t_i, where the kernel jumps, and each
 * side is covered by Gauss-Legendre panels graded geometrically from t_i (kernel_nodes).
 * dG/dalpha0 comes from the same sums.
 *
 * The Winkler layer makes p* vanish linearly at the edges (src/scheme/winkler.c), which the
 * square-root basis resolves only like n^-2; there the basis is p* = (1-s^2) sum c_j U_j(s)
 * (both ends zero), its Cauchy image exact by a log term and Gauss-Legendre (sys_init), (24)
 * an equation (all c_j free), and -2 p*' exact: lam and a0 converge like n^-4 again.
 *
 * The simplified problem (load.a0, a tilt): a = a0 is fixed and q = P_ref/P (P_ref the centred
 * plane-boundary load of a0; lam's meaning there) takes rho's place among the unknowns.
 *
 * Unknowns (full problem, P given; a_H the plane width of the load, the plan's rho scale):
 * u = (c_1 .. c_{N-1}, rho = a/a_H, xi = c/a_H[, tilt]); equations: collocation at the N+1
 * points s_i = cos th_i (th_i = g(t_i))[, the moment equation] (mapped and Winkler: c_0 too,
 * and (24)).  One coupled system, solved by KINSOL
 * (Newton-Krylov with line search; the preconditioner is the exact dense Jacobian, factored
 * by UMFPACK, so SPGMR needs one iteration).  The Jacobian's columns: the matrix itself for
 * the coefficients; for rho the layer's dependence through alpha0 = Ahat/rho and beta0 =
 * Bhat rho (kappa = Khat/rho) with dG/dalpha0, and the right-hand side's; for xi and the tilt
 * the right-hand side's, with g'' by a central difference of the punch's slope.
 *
 * Adaptivity: levels N = 8, 12, 18, 27, ... (growth 3/2), each started from the one below.
 * The estimate of a level is its difference to the level below (relative: a and lam to
 * themselves, the centre to a, the tilt to itself or the contact's slope scale, p_max/a to
 * itself), checked against the level before: where the differences fall at an observed order
 * p, the finer level's error is d/(r^p - 1), and the estimate is d max(1, 2/(r^p - 1)); where
 * they do not fall (oscillating convergence), 2 d; not below 1e-15 N (rounding).  Measured:
 * 4x to 8x the true error for the cylinder on the Winkler layer (order 4); in the mapped angle,
 * where the error falls faster than any power, 60x to 3300x (the difference to the level below
 * is that level's error): tests/test_asymmetric.c.
 * The plane-boundary reference (asym_plane) is the same solve with the layer off, for the
 * same punch, load and moment or tilt: cheap (no kernel), converged in a few levels for
 * smooth punches.  A tabulated punch (symmetric or not) must keep the contact within its
 * samples.  What the basis cannot resolve within solver.n_max (stiff layers; n_needed) is
 * refused.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_integration.h>
#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include "impcontact.h"
#include "nonlinear/kinsol_driver.h"
#include "adapt/climb.h"
#include "adapt/estimate.h"
#include "basis/mapped_angle.h"
#include "basis/table_cache.h"
#include "problem/kind.h"
#include "punch/punch.h"
#include "result/result.h"
#include "level/solver.h"
#include "util/util.h"


enum { ASYM_N_FIRST = 8, ASYM_N_MIN = 4, ASYM_N_CAP = 400, ASYM_GL = 12, ASYM_N_STIFF = 41 };

/* ---------------------------------------------------------------- the bases' pressure
 * p*(s) from the N coefficients c of the basis (basis_of below). */

/* The mapped angle: mapped_angle.h, the symmetric scheme's map.  Two Newton steps after the
 * tabulated start (one leaves 1.3e-15). */
#define MAP_NEWTON 2

/* sum_{j<N} c_j U_j(x), by Clenshaw. */
static double clenshaw_u(size_t N, const double *c, double x) {
  double b1 = 0.0, b2 = 0.0;
  for (size_t k = N; k-- > 0;) {
    double b0 = c[k] + 2.0 * x * b1 - b2;
    b2 = b1, b1 = b0;
  }
  return b1;
}

/* The plain angle: p* = sqrt(1-s^2) sum c_j U_j(s). */
static double pressure_plain(size_t N, const double *x, double s) {
  if (!(fabs(s) < 1.0)) return 0.0;
  return sqrt((1.0 - s) * (1.0 + s)) * clenshaw_u(N, x, s);
}

/* The mapped basis: p*(cos g(t)) = sum c_j sin((j+1) t) = sin t sum c_j U_j(cos t). */
static double pressure_mapped(size_t N, const double *x, double s) {
  if (!(fabs(s) < 1.0)) return 0.0;
  double t = ic_map_inverse(ic_map_acos(s), MAP_NEWTON);
  return sin(t) * clenshaw_u(N, x, cos(t));
}

/* The Winkler basis: p* = (1-s^2) sum c_j U_j(s). */
static double pressure_winkler(size_t N, const double *x, double s) {
  if (!(fabs(s) < 1.0)) return 0.0;
  return (1.0 - s) * (1.0 + s) * clenshaw_u(N, x, s);
}

/* Which basis: the Winkler basis for the Winkler layer; the mapped angle for a smooth punch
 * (on the two-parameter layer its edge layer needs it; on the plane boundary, the layer's
 * reference, it converges as fast as the plain angle, and the odd modes of a smooth
 * asymmetric contact are checked there against Muskhelishvili's closed forms:
 * tests/test_asymmetric.c); else the plain angle: a kink of the punch inside the contact (the
 * flat's) converges only algebraically in either angle, and the mapped nodes, twice as far
 * apart mid-contact (g' = 1 + a there), lose a factor there (measured: the tilted flat on the
 * plane boundary, the pressure at n = 210 4x further from Muskhelishvili's). */
enum { ASYM_PLAIN, ASYM_MAPPED, ASYM_WINKLER };
static int basis_of(const ic_plan *p) {
  if (p->model == IC_MODEL_WINKLER) return ASYM_WINKLER;
  return ic_punch_smooth(&p->punch) ? ASYM_MAPPED : ASYM_PLAIN;
}
static double basis_pressure(int basis, size_t N, const double *c, double s) {
  return basis == ASYM_WINKLER ? pressure_winkler(N, c, s)
         : basis == ASYM_MAPPED ? pressure_mapped(N, c, s)
                                : pressure_plain(N, c, s);
}

/* The kind's solution (ic_result.kind_solution): the basis and its coefficients, and the
 * right-hand side the checks' gap integrates, f(s) = scale (g'(centre + a s) - tilt) (lam
 * folded into scale); the plane-boundary reference's solution, where it was solved. */
typedef struct asym_solution {
  int basis;
  size_t N;
  double *c;
  double a, centre, tilt, scale;
  struct asym_solution *plane;
} asym_solution;

static void solution_free(asym_solution *sol) {
  if (!sol) return;
  solution_free(sol->plane);
  free(sol->c), free(sol);
}

typedef struct {
  int basis;
  size_t N;
  const double *c;
} pressure_view;
static double view_pressure(double s, void *data) {
  const pressure_view *v = data;
  return basis_pressure(v->basis, v->N, v->c, s);
}
static void view_pressure_many(const double *s, double *p, size_t count, void *data) {
  for (size_t i = 0; i < count; i++) p[i] = view_pressure(s[i], data);
}

/* ---------------------------------------------------------------- the system */

/* a node of the kernel's product integration (kernel_nodes) */
typedef struct {
  double w, e, c2, sn;
} kn_node;

typedef struct {
  const ic_plan *p;
  size_t N, nu; /* coefficients; unknowns (= equations) */
  int moment, winkler, kernel;
  /* the basis (basis_of): ASYM_PLAIN, sqrt(1-s^2) U_j (c_0 = 2/pi fixed by (24));
   * ASYM_MAPPED, sin((j+1) t) at s = cos g(t); ASYM_WINKLER, (1-s^2) U_j; the last two with
   * (24) an equation.  Unknowns: the free coefficients c_{j0} .. c_{N-1} at 0 .. nc-1, then
   * rho, xi[, tilt]; rows: collocation 0..N, [(24) at N+1,] [the moment].  ma: the map's
   * parameter (0: th = t). */
  int basis, wb;
  double ma;
  /* simp: the simplified problem (load.a0: a = a_H fixed); the unknown at irho is then
   * q = P_ref/P (P_ref the centred plane-boundary load of a0), lam's meaning there */
  int simp;
  size_t j0, nc, irho, ixi, itilt, inorm, imom;
  double *m0, *m1; /* int p_j, int s p_j */
  double Q;     /* mu a_H/((1-nu) P): the right-hand side per unit slope and rho */
  double aH, tilt_given, MP; /* M/(P a_H) */
  double cscale;             /* continuation factor on the layer coefficient */
  double *s, *th, *T, *K, *dK; /* (N+1) x N, column-major with leading dimension N+1 */
  double alpha_K;
  int have_K;
  kn_node *kn; /* the kernel's nodes, row i at koff[i] .. koff[i+1]-1, made for alpha_g */
  size_t *koff, kcap;
  double *acc; /* a row's sums (2 N) */
  double alpha_g;
  double *J, *Ju, *y; /* Jacobian (nu x nu) at Ju */
  int have_J;
  ic_lu *lu;
  double rcond;
  gsl_integration_glfixed_table *gl;
  char *msg;
  size_t msglen;
  char kinsol_msg[IC_KINSOL_MSG_LEN];
} asys;

static void sys_free(asys *A) {
  free(A->m0), free(A->m1);
  free(A->kn), free(A->koff), free(A->acc);
  free(A->s), free(A->th), free(A->T), free(A->K), free(A->dK), free(A->J), free(A->Ju), free(A->y);
  ic_lu_free(A->lu);
  if (A->gl) gsl_integration_glfixed_table_free(A->gl);
  memset(A, 0, sizeof *A);
}


/* The mapped basis' constant blocks at the collocation angles t_i (i = 0..N, in t):
 *
 *   T[i + j (N+1)] = cos((j+1) t_i) + C_j(t_i),   the Cauchy image of sin((j+1) t),
 *   m0[j] = int p_j de = int_0^pi sin((j+1) tau) sin g g' dtau,   m1[j] = int e p_j de.
 *
 * With e = cos g(tau), s = cos g(t) and Q(tau) = p*(cos g(tau)) continued as an odd
 * 2 pi-periodic function (g is odd, g(tau + 2 pi) = g(tau) + 2 pi), sin ph/(cos th - cos ph) =
 * (cot((ph - th)/2) + cot((ph + th)/2))/2 gives
 *
 *   (1/pi) PV int p*(e)/(s - e) de = -(1/2pi) PV int_{-pi}^{pi} Q(tau) cot((g(t) - g(tau))/2) g'(tau) dtau;
 *
 * without the map (g(t) = t) that is the conjugate function, cos((j+1) t) for sin((j+1) tau).
 * The difference is the correction
 *
 *   C_j(t) = -(1/2pi) int_{-pi}^{pi} D(t, tau) sin((j+1) tau) dtau,
 *   D(t, tau) = cot((g(t) - g(tau))/2) g'(tau) - cot((t - tau)/2),   D(t, t) = -g''/g',
 *
 * whose integrand is analytic and periodic, so the trapezoidal rule on tau_m = 2 pi m/M
 * converges geometrically (the strip of analyticity is set by the complex zeros of g',
 * Im tau = acosh(1/a)/2): M >= 40/acosh(1/a) + 4 (N+1), as in scheme/mapped.c, and M = 2 (N+1) L
 * with L odd keeps the grid half a step off every t_i.  sin((j+1) tau) is odd, so the sum runs
 * over 0 < tau < pi with E(tau) = D(t, tau) - D(t, -tau); and sin((j+1)(pi - tau)) =
 * (-1)^j sin((j+1) tau) folds it onto (0, pi/2]: E(tau) + E(pi - tau) for even j, the
 * difference for odd j (no mode is assumed even: the contact is not symmetric).  The
 * moments' integrands are even, periodic and entire: the same nodes integrate them (only
 * even j have m0 != 0, only odd j m1 != 0). */
static int mapped_cauchy(size_t N, const double *t, double *T, double *m0, double *m1) {
  /* the ladder's N is 8..2048; the bound also tells GCC 14 that N * sizeof(double) cannot
   * wrap (it warned -Wstringop-overflow on the memsets below, for an N of SIZE_MAX) */
  if (N == 0 || N > 1u << 16) return IC_EINVAL;
  size_t R = N + 1, L = (size_t)ceil((40.0 / acosh(1.0 / IC_MAP_A) + 4.0 * (double)R) / (2.0 * (double)R));
  if (L % 2 == 0) L++;
  size_t M = 2 * R * L, half = M / 2;
  double h = 2.0 * M_PI / (double)M;
  double *buf = malloc((6 * R + N) * sizeof(double));
  if (!buf) return IC_ENOMEM;
  double *cth = buf, *sth = cth + R, *c1 = sth + R, *s1 = c1 + R, *Ep = s1 + R, *Em = Ep + R, *Sj = Em + R;
  for (size_t i = 0; i < R; i++) {
    double th = ic_map_g(t[i]);
    cth[i] = cos(th), sth[i] = sin(th), c1[i] = cos(t[i]), s1[i] = sin(t[i]);
  }
  memset(T, 0, R * N * sizeof(double));
  memset(m0, 0, N * sizeof(double));
  memset(m1, 0, N * sizeof(double));
  for (size_t m = 1; 2 * m <= half; m++) {
    double tau = h * (double)m, th = ic_map_g(tau), dg = ic_map_dg(tau);
    double cgj = cos(th), sgj = sin(th), ctj = cos(tau), stj = sin(tau);
    double w = 2 * m == half ? 0.5 : 1.0; /* tau = pi/2 is its own reflection */
    for (size_t i = 0; i < R; i++) {
      double cm = cth[i] * cgj + sth[i] * sgj, sm = sth[i] * cgj - cth[i] * sgj; /* g(t) - g(tau) */
      double cp = cth[i] * cgj - sth[i] * sgj, sp = sth[i] * cgj + cth[i] * sgj; /* g(t) + g(tau) */
      double um = c1[i] * ctj + s1[i] * stj, vm = s1[i] * ctj - c1[i] * stj;     /* t - tau */
      double up = c1[i] * ctj - s1[i] * stj, vp = s1[i] * ctj + c1[i] * stj;     /* t + tau */
      /* E(tau) = D(t, tau) - D(t, -tau) (g' even) */
      double e_dir = (dg * ic_cot_half(cm, sm) - ic_cot_half(um, vm)) - (dg * ic_cot_half(cp, sp) - ic_cot_half(up, vp));
      /* E(pi - tau): g(t) - g(pi - tau) = (g(t) + g(tau)) - pi, g(t) + g(pi - tau) = (g(t) - g(tau)) + pi
       * (cos and sin change sign); likewise for t -+ (pi - tau) */
      double e_ref = (dg * ic_cot_half(-cp, -sp) - ic_cot_half(-up, -vp)) - (dg * ic_cot_half(-cm, -sm) - ic_cot_half(-um, -vm));
      Ep[i] = w * (e_dir + e_ref), Em[i] = w * (e_dir - e_ref);
    }
    double sc = stj, sprev = 0.0, c2 = 2.0 * ctj; /* sin((j+1) tau) by the recurrence */
    for (size_t j = 0; j < N; j++) {
      Sj[j] = sc;
      double nx = c2 * sc - sprev;
      sprev = sc, sc = nx;
    }
    double jac = w * sgj * dg;
    for (size_t j = 0; j < N; j++) {
      const double *E = j % 2 ? Em : Ep;
      double *Tj = T + j * R, sk = Sj[j];
      for (size_t i = 0; i < R; i++) Tj[i] += E[i] * sk;
      if (j % 2) m1[j] += 2.0 * h * jac * cgj * sk;
      else m0[j] += 2.0 * h * jac * sk;
    }
  }
  for (size_t j = 0; j < N; j++)
    for (size_t i = 0; i < R; i++) T[i + j * R] = cos((double)(j + 1) * t[i]) - h / (2.0 * M_PI) * T[i + j * R];
  free(buf);
  return IC_OK;
}

/* The blocks depend on N alone (the map is fixed): for N <= ASYM_CACHE_N made once per N and
 * process (basis/table_cache.h), as the mapped scheme's geometry, and copied into the level
 * (the ladder's N, their partners and the plane-boundary reference's recur in every solve; a
 * block costs about as much as the level's Newton iterations on moderate scenes). */
#define ASYM_CACHE_N 128
typedef struct {
  double *T, *m0, *m1; /* one allocation */
} mapped_entry;
static void block_release(void *p) {
  mapped_entry *e = p;
  free(e->T), free(e);
}
static void *block_cache_slots[ASYM_CACHE_N + 1];
static ic_table_cache block_cache = IC_TABLE_CACHE(block_cache_slots, block_release);

static void *block_make(size_t N, void *angles) {
  const double *t = angles;
  size_t R = N + 1;
  mapped_entry *e = malloc(sizeof *e);
  double *buf = malloc((R * N + 2 * N) * sizeof(double));
  if (!e || !buf || (e->T = buf, e->m0 = buf + R * N, e->m1 = e->m0 + N, mapped_cauchy(N, t, e->T, e->m0, e->m1))) {
    free(e), free(buf);
    return NULL;
  }
  return e;
}

static int mapped_blocks(size_t N, const double *t, double *T, double *m0, double *m1) {
  size_t R = N + 1;
  int cached;
  const mapped_entry *e = ic_table_cache_get(&block_cache, N, block_make, (void *)t, &cached);
  if (!cached) return mapped_cauchy(N, t, T, m0, m1);
  if (!e) return IC_ENOMEM;
  memcpy(T, e->T, R * N * sizeof(double));
  memcpy(m0, e->m0, N * sizeof(double));
  memcpy(m1, e->m1, N * sizeof(double));
  return IC_OK;
}

/* The Winkler basis p_j = (1-s^2) U_j(s) = sin(th) sin((j+1) th): p* vanishes linearly at
 * the edges, as the Winkler layer makes it (src/scheme/winkler.c).  Its Cauchy image
 *   (1/pi) PV int p_j(e)/(s-e) de = (1/pi) [p_j(s) log((1+s)/(1-s)) + int (p_j(e) - p_j(s))/(s-e) de],
 * the last integral of a polynomial of degree j+1 in e, exact by Gauss-Legendre with
 * an even count (no node at a collocation point's s = 0); int p_j and int s p_j likewise.
 * The layer's -2 p_j' = 2 (cos th sin((j+1) th)/sin th + (j+1) cos((j+1) th)). */
static int winkler_blocks(asys *A) {
  size_t N = A->N, R = N + 1;
  size_t ng = N + 4 + (N % 2);
  gsl_integration_glfixed_table *g = gsl_integration_glfixed_table_alloc(ng);
  double *eq = malloc(ng * sizeof(double)), *wq = malloc(ng * sizeof(double)), *pq = malloc(ng * N * sizeof(double));
  if (!g || !eq || !wq || !pq) {
    if (g) gsl_integration_glfixed_table_free(g);
    free(eq), free(wq), free(pq);
    return IC_ENOMEM;
  }
  for (size_t q = 0; q < ng; q++) {
    gsl_integration_glfixed_point(-1.0, 1.0, q, &eq[q], &wq[q], g);
    double ph = acos(eq[q]);
    for (size_t j = 0; j < N; j++) {
      pq[q + j * ng] = sin(ph) * sin((double)(j + 1) * ph);
      A->m0[j] += wq[q] * pq[q + j * ng];
      A->m1[j] += wq[q] * eq[q] * pq[q + j * ng];
    }
  }
  for (size_t i = 0; i < R; i++) {
    double th = A->th[i], si = A->s[i], lg = log((1.0 + si) / (1.0 - si));
    for (size_t j = 0; j < N; j++) {
      double kk = (double)(j + 1), pj = sin(th) * sin(kk * th), sum = 0.0;
      for (size_t q = 0; q < ng; q++) sum += wq[q] * (pq[q + j * ng] - pj) / (si - eq[q]);
      A->T[i + j * R] = (pj * lg + sum) / M_PI;
      A->K[i + j * R] = 2.0 * (cos(th) * sin(kk * th) / sin(th) + kk * cos(kk * th));
    }
  }
  gsl_integration_glfixed_table_free(g);
  free(eq), free(wq), free(pq);
  return IC_OK;
}

/* result.h: for tests/test_asymmetric.c */
int ic_asym_mapped_block(size_t N, double *T, double *m0, double *m1, double *s) {
  double *t = malloc((N + 1) * sizeof(double));
  if (!t) return IC_ENOMEM;
  for (size_t i = 0; i <= N; i++) {
    t[i] = M_PI * (2.0 * (double)i + 1.0) / (2.0 * (double)(N + 1));
    s[i] = cos(ic_map_g(t[i]));
  }
  int st = mapped_cauchy(N, t, T, m0, m1);
  free(t);
  return st;
}

static int sys_init(asys *A, const ic_plan *p, size_t N, char *msg, size_t msglen) {
  memset(A, 0, sizeof *A);
  A->p = p, A->N = N, A->msg = msg, A->msglen = msglen;
  A->moment = p->moment_given;
  A->winkler = p->model == IC_MODEL_WINKLER;
  A->basis = basis_of(p);
  A->wb = A->basis == ASYM_WINKLER;
  A->ma = A->basis == ASYM_MAPPED ? IC_MAP_A : 0.0;
  A->j0 = A->basis == ASYM_PLAIN ? 1 : 0;
  A->nc = N - A->j0;
  A->irho = A->nc, A->ixi = A->nc + 1, A->itilt = A->nc + 2;
  A->inorm = N + 1, A->imom = N + 2 - A->j0;
  A->nu = A->nc + 2 + (size_t)A->moment;
  A->kernel = p->model == IC_MODEL_TWO_PARAMETER;
  A->aH = p->a_H;
  A->simp = p->problem != IC_PROBLEM_FULL;
  double Pref = A->simp ? ic_punch_load_from_width(&p->punch, p->mu_c, p->nu, p->a_H) : p->P;
  A->Q = p->mu_c * p->a_H / ((1.0 - p->nu) * Pref);
  A->tilt_given = p->tilt;
  A->MP = A->moment ? p->M / (p->P * p->a_H) : 0.0;
  A->cscale = 1.0;
  size_t R = N + 1, nu = A->nu;
  A->s = malloc(R * sizeof(double));
  A->th = malloc(R * sizeof(double));
  A->T = malloc(R * N * sizeof(double));
  A->K = calloc(R * N, sizeof(double));
  A->dK = calloc(R * N, sizeof(double));
  A->J = malloc(nu * nu * sizeof(double));
  A->Ju = malloc(nu * sizeof(double));
  A->y = malloc(nu * sizeof(double));
  A->m0 = calloc(N, sizeof(double));
  A->m1 = calloc(N, sizeof(double));
  A->gl = gsl_integration_glfixed_table_alloc(ASYM_GL);
  A->koff = malloc((R + 1) * sizeof(size_t));
  A->acc = malloc(2 * N * sizeof(double));
  if (!A->koff || !A->acc || !A->s || !A->th || !A->T || !A->K || !A->dK || !A->J || !A->Ju || !A->y || !A->gl || !A->m0 || !A->m1 ||
      ic_lu_new(&A->lu, nu) != IC_OK) {
    sys_free(A);
    return IC_ENOMEM;
  }
  for (size_t i = 0; i < R; i++) {
    A->th[i] = M_PI * (2.0 * (double)i + 1.0) / (2.0 * (double)R);
    A->s[i] = cos(A->th[i]);
  }
  if (A->basis == ASYM_PLAIN) {
    A->m0[0] = M_PI / 2.0;
    if (N > 1) A->m1[1] = M_PI / 4.0;
    for (size_t i = 0; i < R; i++)
      for (size_t j = 0; j < N; j++) A->T[i + j * R] = cos((double)(j + 1) * A->th[i]);
    return IC_OK;
  }
  if (A->basis == ASYM_MAPPED) {
    for (size_t i = 0; i < R; i++) A->s[i] = cos(ic_map_g(A->th[i])); /* th[i]: the mapped angle t_i */
    int st = mapped_blocks(N, A->th, A->T, A->m0, A->m1);
    if (st) sys_free(A);
    return st;
  }
  int st = winkler_blocks(A);
  if (st) sys_free(A);
  return st;
}

/* The kernel's quadrature nodes (two-parameter model), product integration in the mapped
 * angle: G_j(s_i) = int_0^pi sin((j+1) tau) sin g(tau) g'(tau) sgn(s_i - e) e^{-|s_i - e|/alpha} dtau,
 * e = cos g(tau), split at tau = t_i where the kernel jumps.  Each side is covered by
 * 12-point Gauss-Legendre panels graded geometrically from t_i: the first alpha_g/(4 (1 + a))
 * wide (|de/dtau| = sin g g' <= 1 + a, so the kernel's scale in tau is at least alpha/(1 + a)),
 * doubling up to 3 pi/(N+1) (1.5 periods of the highest mode per panel; halving it changes
 * lam at rounding level), cut off where e^{-|s_i - e|/(2 alpha_g)} < e^{-40}.  What does not
 * depend on alpha (the weight with its Jacobian and sign, e, the mode recurrence's sin tau and
 * 2 cos tau) is kept, and serves every alpha in [alpha_g, 2 alpha_g]: finer than that alpha
 * needs, and complete to e^{-40}.  Newton moves alpha = Ahat/rho by a few per cent on a level,
 * so the nodes are made once or twice per level, and an assembly is one exp per node and the
 * mode sums. */
static int kernel_nodes(asys *A, double alpha) {
  size_t N = A->N, R = N + 1, total = 0;
  double ag = alpha, hmax = fmin(3.0 * M_PI / (double)R, 0.25), h0 = fmin(ag / (4.0 * (1.0 + A->ma)), hmax);
  for (int pass = 0; pass < 2; pass++) { /* count, then fill */
    total = 0;
    for (size_t i = 0; i < R; i++) {
      double ti = A->th[i], s = A->s[i];
      if (pass) A->koff[i] = total;
      for (int side = -1; side <= 1; side += 2) { /* side -1: tau < t_i, e > s, sgn = -1 */
        double Lside = side > 0 ? M_PI - ti : ti, t = 0.0, h = h0;
        while (t < Lside) {
          double t1 = fmin(t + h, Lside);
          if (fabs(s - cos(ic_map_g_with(A->ma, ti + side * t))) > 80.0 * ag) break;
          for (size_t q = 0; pass && q < ASYM_GL; q++) {
            double tq, wq;
            gsl_integration_glfixed_point(t, t1, q, &tq, &wq, A->gl);
            /* two sincos per node: tau's, then th = g(tau) from the double angle */
            double tau = ti + side * tq, sn = sin(tau), cs = cos(tau);
            double s2 = 2.0 * sn * cs, c2 = (cs - sn) * (cs + sn), th = tau - 0.5 * A->ma * s2;
            kn_node *nd = A->kn + total + q;
            nd->w = side * wq * sin(th) * (1.0 - A->ma * c2);
            nd->e = cos(th), nd->c2 = 2.0 * cs, nd->sn = sn;
          }
          total += ASYM_GL;
          t = t1;
          h = fmin(2.0 * h, hmax);
        }
      }
    }
    if (!pass && total > A->kcap) {
      kn_node *kn = realloc(A->kn, total * sizeof *kn);
      if (!kn) return IC_ENOMEM;
      A->kn = kn, A->kcap = total;
    }
  }
  A->koff[R] = total;
  A->alpha_g = ag;
  return IC_OK;
}

/* G_j(s_i) and dG_j/dalpha at alpha from the nodes (made again where alpha leaves
 * [alpha_g, 2 alpha_g]). */
static int kernel_assemble(asys *A, double alpha) {
  size_t N = A->N, R = N + 1;
  if (!A->kn || !(alpha >= A->alpha_g && alpha <= 2.0 * A->alpha_g)) {
    int st = kernel_nodes(A, alpha);
    if (st) return st;
  }
  double *acc = A->acc, *dacc = A->acc + N, a2 = 1.0 / (alpha * alpha);
  for (size_t i = 0; i < R; i++) {
    double s = A->s[i];
    memset(acc, 0, 2 * N * sizeof(double));
    size_t q = A->koff[i], end = A->koff[i + 1];
    /* four nodes at a time: their mode recurrences are independent, which hides the latency
     * of each one's chain (the row's count is a multiple of ASYM_GL, so of 4) */
    for (; q + 4 <= end; q += 4) {
      const kn_node *nd = A->kn + q;
      double f[4], fd[4], c2[4], s0[4], sm[4];
      for (int u = 0; u < 4; u++) {
        double d = fabs(s - nd[u].e);
        f[u] = nd[u].w * exp(-d / alpha), fd[u] = f[u] * d * a2;
        c2[u] = nd[u].c2, s0[u] = nd[u].sn, sm[u] = 0.0;
      }
      for (size_t j = 0; j < N; j++) {
        acc[j] += f[0] * s0[0] + f[1] * s0[1] + f[2] * s0[2] + f[3] * s0[3];
        dacc[j] += fd[0] * s0[0] + fd[1] * s0[1] + fd[2] * s0[2] + fd[3] * s0[3];
        for (int u = 0; u < 4; u++) {
          double sn = c2[u] * s0[u] - sm[u];
          sm[u] = s0[u], s0[u] = sn;
        }
      }
    }
    for (size_t j = 0; j < N; j++) A->K[i + j * R] = acc[j], A->dK[i + j * R] = dacc[j];
  }
  A->alpha_K = alpha;
  A->have_K = 1;
  return IC_OK;
}

static double tilt_of(const asys *A, const double *u) { return A->moment ? u[A->itilt] : A->tilt_given; }
/* c_j from the unknowns */
static double coef_j(const asys *A, const double *u, size_t j) {
  return j < A->j0 ? 2.0 / M_PI : u[j - A->j0];
}

/* F(u) and, if J != NULL, the Jacobian (column-major nu x nu).  1: recoverable (KINSOL
 * backtracks), 0: done, -1: out of memory (the kernel's nodes; KINSOL stops). */
static int sys_eval(asys *A, const double *u, double *F, double *J) {
  const ic_plan *p = A->p;
  const ic_punch *pu = &p->punch;
  size_t N = A->N, R = N + 1, nu = A->nu;
  double w = u[A->irho], xi = u[A->ixi], tilt = tilt_of(A, u);
  if (!(w > 0) || !isfinite(w) || !isfinite(xi) || !isfinite(tilt)) return 1;
  /* rho = a/a_H (the layer and the geometry follow it) and the right-hand side's factor
   * fac = Q rho (full problem), or rho = 1 and fac = Q q (simplified) */
  double rho = A->simp ? 1.0 : w, fac = A->Q * w;
  const ic_scaling *sc = &p->scaling;
  double coef = A->kernel || A->winkler ? A->cscale * sc->Chat * pow(rho, sc->cpow) : 0.0;
  double alpha = A->kernel ? sc->Ahat / rho : 0.0;
  double dcoef = A->simp ? 0.0 : sc->cpow * coef / rho, dalpha = A->simp ? 0.0 : -alpha / rho;
  if (coef != 0.0 && A->kernel && !(alpha > 0)) return 1;
  if (coef != 0.0 && A->kernel && (!A->have_K || alpha != A->alpha_K) && kernel_assemble(A, alpha)) return -1;
  double Q = A->Q, aH = A->aH, h = 1e-6 * aH * rho;
  if (J) memset(J, 0, nu * nu * sizeof(double));
  for (size_t i = 0; i < R; i++) {
    double x = aH * (xi + rho * A->s[i]);
    double gp = ic_punch_slope(pu, x) - tilt;
    double sum = 0.0, dsum = 0.0;
    for (size_t j = 0; j < N; j++) {
      double cj = coef_j(A, u, j);
      double kij = coef != 0.0 ? A->K[i + j * R] : 0.0;
      double aij = A->T[i + j * R] + coef * kij;
      sum += cj * aij;
      if (J) {
        if (coef != 0.0) dsum += cj * (dcoef * kij + (A->kernel ? coef * dalpha * A->dK[i + j * R] : 0.0));
        if (j >= A->j0) J[i + (j - A->j0) * nu] = aij;
      }
    }
    F[i] = sum - fac * gp;
    if (J) {
      double gpp = (ic_punch_slope(pu, x + h) - ic_punch_slope(pu, x - h)) / (2.0 * h);
      J[i + A->irho * nu] = A->simp ? -Q * gp : dsum - Q * gp - Q * rho * gpp * aH * A->s[i];
      J[i + A->ixi * nu] = -fac * gpp * aH;
      if (A->moment) J[i + A->itilt * nu] = fac;
    }
  }
  if (!A->j0) { /* (24) */
    double m = 0.0;
    for (size_t j = 0; j < N; j++) {
      m += A->m0[j] * coef_j(A, u, j);
      if (J && j >= A->j0) J[A->inorm + (j - A->j0) * nu] = A->m0[j];
    }
    F[A->inorm] = m - 1.0;
  }
  if (A->moment) { /* xi + rho int s p* = M/(P a_H) */
    double m1 = 0.0;
    for (size_t j = 0; j < N; j++) {
      m1 += A->m1[j] * coef_j(A, u, j);
      if (J && j >= A->j0) J[A->imom + (j - A->j0) * nu] = rho * A->m1[j];
    }
    F[A->imom] = xi + rho * m1 - A->MP;
    if (J) {
      J[A->imom + A->irho * nu] = m1;
      J[A->imom + A->ixi * nu] = 1.0;
    }
  }
  for (size_t i = 0; i < nu; i++)
    if (!isfinite(F[i])) return 1;
  return 0;
}

static int cb_residual(N_Vector uu, N_Vector ff, void *data) {
  return sys_eval(data, N_VGetArrayPointer(uu), N_VGetArrayPointer(ff), NULL);
}

static int jacobian_at(asys *A, const double *u) {
  if (A->have_J && !memcmp(A->Ju, u, A->nu * sizeof(double))) return 0;
  int st = sys_eval(A, u, A->y, A->J);
  if (st) return st;
  memcpy(A->Ju, u, A->nu * sizeof(double));
  A->have_J = 1;
  return 0;
}

static int cb_jtimes(N_Vector vv, N_Vector Jv, N_Vector uu, ic_sunbool *new_u, void *data) {
  asys *A = data;
  (void)new_u;
  double *v = N_VGetArrayPointer(vv), *jv = N_VGetArrayPointer(Jv);
  int st = jacobian_at(A, N_VGetArrayPointer(uu));
  if (st) return st;
  size_t nu = A->nu;
  memset(jv, 0, nu * sizeof(double));
  for (size_t j = 0; j < nu; j++) {
    const double *col = A->J + j * nu;
    for (size_t i = 0; i < nu; i++) jv[i] += col[i] * v[j];
  }
  return 0;
}

static int cb_psetup(N_Vector uu, N_Vector us, N_Vector ff, N_Vector fs, void *data) {
  asys *A = data;
  (void)us, (void)ff, (void)fs;
  int st = jacobian_at(A, N_VGetArrayPointer(uu));
  if (st) return st;
  st = ic_lu_factor(A->lu, A->J, &A->rcond);
  return st == IC_OK ? 0 : (st == IC_ESING ? 1 : -1);
}

static int cb_psolve(N_Vector uu, N_Vector us, N_Vector ff, N_Vector fs, N_Vector vv, void *data) {
  asys *A = data;
  (void)uu, (void)us, (void)ff, (void)fs;
  double *v = N_VGetArrayPointer(vv);
  if (ic_lu_solve_unrefined(A->lu, v, A->y)) return 1;
  memcpy(v, A->y, A->nu * sizeof(double));
  return 0;
}

/* One KINSOL run from u (in place on success). */
static int kinsol_run(asys *A, SUNContext ctx, double *uio, ic_nonlinear_stats *stats) {
  size_t nu = A->nu;
  double *fs = malloc(nu * sizeof(double));
  if (!fs) return IC_ENOMEM;
  /* rows scaled by the size of their terms at the start (the kernel's are large at large
   * beta0, and their rounding sets the residual's floor) */
  A->have_J = 0;
  if (jacobian_at(A, uio)) {
    snprintf(A->msg, A->msglen, "the asymmetric system could not be evaluated at its start");
    free(fs);
    return IC_ENOCONV;
  }
  for (size_t i = 0; i < nu; i++) {
    double t = fabs(A->y[i]);
    for (size_t j = 0; j < nu; j++) t += fabs(A->J[i + j * nu] * (j < A->nc ? uio[j] : 1.0));
    if (i <= A->N && A->j0) t += 2.0 / M_PI * fabs(A->T[i]);
    fs[i] = 1.0 / (t > 1e-300 ? t : 1.0);
  }
  /* the exact Jacobian's LU at every Newton step (one setup each): the system is small */
  ic_newton_system sys = {.n = nu, .residual = cb_residual, .psetup = cb_psetup, .psolve = cb_psolve,
                          .jtimes = cb_jtimes, .data = A, .fscale = fs, .positive = A->irho,
                          .krylov_dim = 10, .krylov_restarts = 0, .max_setup_calls = 1, .eta = 1e-10,
                          .kinsol_msg = A->kinsol_msg};
  int flag, st = ic_newton_solve(&sys, ctx, uio, NULL, stats, &flag);
  if (st == IC_EUNSUP) {
    snprintf(A->msg, A->msglen, "KINSOL could not be set up");
    st = IC_ENOCONV;
  } else if (st == IC_ENOCONV)
    snprintf(A->msg, A->msglen, "Newton-Krylov failed on the asymmetric contact (KINSOL flag %d%s%s)", flag,
             A->kinsol_msg[0] ? ": " : "", A->kinsol_msg);
  free(fs);
  return st;
}

/* One step of the continuation in the layer's stiffness: the layer's terms scaled by t, from
 * the state of the last solved step (u0). */
typedef struct {
  asys *A;
  SUNContext ctx;
  double *u, *u0;
  ic_nonlinear_stats *stats;
} layer_step;

static int layer_solve(double t, int first, void *data) {
  layer_step *ls = data;
  (void)first;
  ls->A->cscale = t;
  memcpy(ls->u0, ls->u, ls->A->nu * sizeof(double));
  int st = kinsol_run(ls->A, ls->ctx, ls->u, ls->stats);
  ls->stats->continuation_steps++;
  if (st != IC_OK) memcpy(ls->u, ls->u0, ls->A->nu * sizeof(double));
  return st;
}

/* Solve at the system's N from u; on failure, continuation in the layer's coefficient
 * (from the plane boundary, where the start is close): t from 0 to 1, steps from 1/8
 * growing by half after each success. */
static int level_solve(asys *A, SUNContext ctx, double *u, ic_nonlinear_stats *stats) {
  double *u0 = malloc(A->nu * sizeof(double));
  if (!u0) return IC_ENOMEM;
  memcpy(u0, u, A->nu * sizeof(double));
  int st = kinsol_run(A, ctx, u, stats);
  if (st == IC_ENOCONV && (A->kernel || A->winkler)) {
    char first[512];
    snprintf(first, sizeof first, "%s", A->msg);
    memcpy(u, u0, A->nu * sizeof(double));
    layer_step ls = {.A = A, .ctx = ctx, .u = u, .u0 = u0, .stats = stats};
    ic_continuation c = {.from = 0.0, .to = 1.0, .step = 0.125, .grow = 1.5, .max_halvings = 12};
    int steps;
    st = ic_continue(&c, layer_solve, &ls, &steps);
    A->cscale = 1.0;
    if (st) {
      char second[512];
      snprintf(second, sizeof second, "%s", A->msg);
      snprintf(A->msg, A->msglen, "%.400s; continuation in the layer's stiffness also failed (%.300s)", first,
               second);
    }
  }
  free(u0);
  return st;
}

/* ---------------------------------------------------------------- levels and estimate */

typedef struct {
  size_t N;
  double rho, xi, tilt, lam, pmax, s_max, rcond;
  double *c; /* c_0 .. c_{N-1} */
  double m1; /* int s p* ds */
} asym_level;

/* Where g'(x) = tilt (the tilted punch's lowest point; bisection on the monotone slope):
 * the centre of the contact on a plane boundary for a symmetric shape. */
static double lowest_point(const ic_punch *pu, double tilt, double scale) {
  double lo = -scale, hi = scale;
  for (int k = 0; k < 60 && ic_punch_slope(pu, lo) - tilt > 0; k++) lo *= 2.0;
  for (int k = 0; k < 60 && ic_punch_slope(pu, hi) - tilt < 0; k++) hi *= 2.0;
  for (int k = 0; k < 200; k++) {
    double m = 0.5 * (lo + hi);
    if (ic_punch_slope(pu, m) - tilt < 0) lo = m;
    else hi = m;
  }
  return 0.5 * (lo + hi);
}

/* The levels grow as the schemes' (ic_seq_growth_next: 2, 3, 5, 8, 12, 18, ..., from N = 8 on).  The
 * estimates' floor is the ladders' ic_rounding_floor(N) (adapt/estimate.h); measured: at
 * (alpha0, beta0) = (6e-4, 2.2e4) a0 of the levels N = 93, 140, 210, 315 scatters by 1.5e-13
 * about its mean, while consecutive levels may agree to 1e-15. */
#define grow ic_seq_growth_next

/* Resolution the basis needs for the layer, at the widest and narrowest contact the solve may
 * reach.  The plain angle: the edge layer about beta0^(-1/2) wide in th, the kernel's scale
 * alpha0 (Winkler: kappa^(1/2)).  The mapped angle: the same edge layer about (3/(2a))^(1/3)
 * beta0^(-1/6) wide in t, and the kernel's shelf of width alpha0 in s at the edges about
 * alpha0^(1/6) in t; the ladder starts at about a third of it (doc/validation.md, "The
 * asymmetric contact's first level"). */
static double n_needed(const ic_plan *p) {
  const ic_disc_regime *g = &p->regime;
  int basis = basis_of(p);
  if (basis == ASYM_MAPPED && p->model == IC_MODEL_TWO_PARAMETER)
    return 6.0 * M_PI * cbrt(2.0 * IC_MAP_A / 3.0) *
           fmax(pow(fmax(g->beta_hi, 0.0), 1.0 / 6.0), g->alpha_lo > 0 ? pow(g->alpha_lo, -1.0 / 6.0) : INFINITY);
  if (p->model == IC_MODEL_TWO_PARAMETER)
    return 3.0 * fmax(M_PI * sqrt(fmax(g->beta_hi, 0.0)), g->alpha_lo > 0 ? 2.0 / g->alpha_lo : INFINITY);
  if (p->model == IC_MODEL_WINKLER) return 3.0 * M_PI / sqrt(p->scaling.Chat / 1.3);
  return 0.0;
}

static double rel(double a, double b, double scale) { return fabs(a - b) / fmax(fabs(scale), 1e-300); }

/* The scene's refusals before any solve: a fixed n out of range, a prescribed width without a
 * plane load, a layer the basis cannot resolve within cap (about *need unknowns). */
static int asym_refusals(ic_result *r, const ic_plan *p, size_t cap, double *need) {
  if (p->n_fixed && (p->n_fixed < ASYM_N_MIN || p->n_fixed > ASYM_N_CAP)) {
    snprintf(r->msg, sizeof r->msg, "solver.n = %zu is out of range for the asymmetric contact (expected %d..%d)",
             p->n_fixed, ASYM_N_MIN, ASYM_N_CAP);
    return IC_EINVAL;
  }
  if (p->problem != IC_PROBLEM_FULL && !(ic_punch_load_from_width(&p->punch, p->mu_c, p->nu, p->a_H) > 0)) {
    snprintf(r->msg, sizeof r->msg, "the tilted punch's prescribed half-width has no centred plane-boundary load to "
                                    "measure the load in (a flat punch: load.a0 must exceed the flat)");
    return IC_EINVAL;
  }
  *need = n_needed(p);
  if (p->n_fixed || *need <= (double)cap) return IC_OK;
  if (p->model == IC_MODEL_TWO_PARAMETER)
    snprintf(r->msg, sizeof r->msg,
             "the asymmetric contact's %s Chebyshev basis cannot resolve this layer (alpha0 = %.3g, "
             "beta0 = %.3g: about n = %.0f needed, solver.n_max allows %zu)",
             basis_of(p) == ASYM_MAPPED ? "mapped" : "plain", p->regime.alpha0, p->regime.beta0, *need, cap);
  else
    snprintf(r->msg, sizeof r->msg,
             "the asymmetric contact's plain Chebyshev basis cannot resolve this Winkler layer (kappa = %.3g: "
             "about n = %.0f needed, solver.n_max allows %zu)",
             p->scaling.Chat, *need, cap);
  return IC_ETOL;
}

/* The levels: a fixed n with its partner 2n/3 (for the estimate), or the ladder from about a
 * third of the n needed.  Returns their count (at most 32). */
static size_t asym_sequence(const ic_plan *p, size_t cap, double need, size_t *seq) {
  size_t nseq = 0;
  if (p->n_fixed) {
    size_t nc = 2 * p->n_fixed / 3;
    if (nc >= ASYM_N_MIN) seq[nseq++] = nc;
    seq[nseq++] = p->n_fixed;
    return nseq;
  }
  size_t n0 = ASYM_N_FIRST;
  if (need > 0) while (grow(n0) <= need / 3.0 && grow(n0) <= cap) n0 = grow(n0);
  /* the mapped angle at beta0 >= 1e4: levels below N = 41 can agree on a plateau of p_max's
   * error (as the mapped scheme's below K = 24), so they start there (doc/validation.md,
   * "The asymmetric contact's first level") */
  if (basis_of(p) == ASYM_MAPPED && p->model == IC_MODEL_TWO_PARAMETER && p->regime.beta_hi >= 1e4)
    while (n0 < ASYM_N_STIFF && grow(n0) <= cap) n0 = grow(n0);
  for (size_t n = n0; n <= cap && nseq < 32; n = grow(n)) seq[nseq++] = n;
  return nseq;
}

/* The first level's start: the centred width (or the hint's), the contact centred on the tilted
 * punch's lowest point (or at M/P, with the slope there, for a given moment). */
typedef struct {
  double rho, tilt, c;
} asym_start;

static asym_start asym_first_start(const ic_result *r, const ic_plan *p) {
  asym_start s = {.rho = r->hint.rho > 0 ? r->hint.rho : 1.0, .tilt = p->tilt};
  if (p->moment_given) {
    s.c = p->M / p->P;
    s.tilt = ic_punch_slope(&p->punch, s.c);
  } else
    s.c = lowest_point(&p->punch, p->tilt, p->a_H);
  return s;
}

/* The level's answer from its solution u into L. */
static int asym_level_keep(const ic_plan *p, const asys *A, const double *u, size_t N, asym_level *L) {
  L->N = N;
  L->c = malloc(N * sizeof(double));
  if (!L->c) return IC_ENOMEM;
  for (size_t j = 0; j < N; j++) L->c[j] = coef_j(A, u, j);
  L->rho = A->simp ? 1.0 : u[A->irho], L->xi = u[A->ixi], L->tilt = tilt_of(A, u);
  L->m1 = 0.0;
  for (size_t j = 0; j < N; j++) L->m1 += A->m1[j] * L->c[j];
  /* lam = P_plane(a)/P, the centred plane-boundary load of the half-width a over P; NAN where
   * there is none (a tilted flat in contact over less than its flat's width) */
  L->lam = A->simp ? u[A->irho] /* q = P_H/P */
           : ic_punch_centred_lam(&p->punch, L->rho);
  L->rcond = A->rcond;
  pressure_view v = {A->basis, N, L->c};
  L->pmax = ic_disc_sampled_max(view_pressure_many, view_pressure, &v, &L->s_max);
  return IC_OK;
}

/* One level of N unknowns solved from the level before (prev, or the first start) into L. */
static int asym_level_solve(ic_result *r, const ic_plan *p, size_t N, const asym_level *prev,
                            const asym_start *s0, SUNContext ctx, asym_level *L) {
  asys A;
  int st = sys_init(&A, p, N, r->msg, sizeof r->msg);
  if (st) return st;
  double *u = calloc(A.nu, sizeof(double));
  if (!u) {
    sys_free(&A);
    return IC_ENOMEM;
  }
  if (prev) {
    for (size_t j = A.j0; j < N && j < prev->N; j++) u[j - A.j0] = prev->c[j];
    u[A.irho] = prev->rho, u[A.ixi] = prev->xi;
    if (A.moment) u[A.itilt] = prev->tilt;
  } else {
    /* p* = (3/4)(1 - s^2), or (mapped) sin g(t) / int sin g(t) de, about Hertz's (2/pi) sqrt(1 - s^2) */
    if (A.basis != ASYM_PLAIN) u[0] = A.wb ? 0.75 : 1.0 / A.m0[0];
    u[A.irho] = s0->rho, u[A.ixi] = s0->c / p->a_H;
    if (A.moment) u[A.itilt] = s0->tilt;
  }
  st = level_solve(&A, ctx, u, &r->nl);
  if (!st) st = asym_level_keep(p, &A, u, N, L);
  free(u);
  sys_free(&A);
  return st;
}

/* The estimate of level L from the level b below it (r's est_*), and the difference d that
 * sets it; *d_prev the difference of the pair before.  Returns factor d, what solver.tol is
 * held against. */
static double asym_estimate(ic_result *r, const ic_plan *p, const asym_level *L, const asym_level *b,
                            double *d_prev) {
  /* the tilt relative to itself, or to the slope scale of the contact, 1/Q ((1-nu) P/(mu a_H):
   * a_H/R for the cylinder), where it is near 0 */
  double Q = p->mu_c * p->a_H / ((1.0 - p->nu) * p->P);
  double e[5] = {rel(L->rho, b->rho, L->rho), rel(L->lam, b->lam, L->lam),
                 rel(L->pmax / L->rho, b->pmax / b->rho, L->pmax / L->rho), rel(L->xi, b->xi, L->rho),
                 p->moment_given ? rel(L->tilt, b->tilt, fmax(fabs(L->tilt), 1.0 / Q)) : 0.0};
  double d = fmax(fmax(e[0], e[1]), fmax(e[3], e[4]));
  if (p->peak_bounded) d = fmax(d, e[2]);
  /* The difference to the level below, times the observed order's factor (2 where the
   * differences do not fall: the first pair, or the flat punch's log terms oscillating). */
  double factor = ic_observed_factor(d, *d_prev, (double)L->N / (double)b->N);
  /* not below rounding: where two levels agree to the last bits (the mapped basis from
   * n = 62 on the default cylinder) the error is still at rounding (tests/test_asymmetric.c) */
  r->est_a0 = fmax(factor * e[0], ic_rounding_floor(L->N));
  r->est_lam = fmax(factor * e[1], ic_rounding_floor(L->N));
  r->est_pmax = fmax(factor * e[2], ic_rounding_floor(L->N));
  r->est_centre = fmax(factor * e[3], ic_rounding_floor(L->N));
  r->est_tilt = p->moment_given ? fmax(factor * e[4], ic_rounding_floor(L->N)) : 0.0;
  r->have_estimate = 1;
  r->n_prev = b->N;
  *d_prev = d;
  return factor * d;
}

/* The finest level's answer into r, its coefficients into r's solution (taken from L). */
static int asym_result(ic_result *r, const ic_plan *p, asym_level *L) {
  r->n = L->N;
  r->rho = L->rho;
  r->no_lam = !isfinite(L->lam);
  r->lam = r->no_lam ? 1.0 : L->lam; /* the checks' lam f is the right-hand side either way */
  r->pstar_max = L->pmax;
  r->s_max = L->s_max;
  r->rcond = L->rcond;
  r->centre = L->xi * p->a_H;
  r->tilt = L->tilt;
  /* the load: given, or (simplified) the centred plane load of a0 over lam = q */
  double P = p->problem == IC_PROBLEM_FULL ? p->P : ic_punch_load_from_width(&p->punch, p->mu_c, p->nu, p->a_H) / L->lam;
  /* a given moment is reported as given (the solve meets it to its tolerance); a given
   * tilt's moment is the solution's */
  r->moment = p->moment_given ? p->M : P * (r->centre + L->rho * p->a_H * L->m1);
  /* the solution the pressure, the checks and the record read (the kind's) */
  asym_solution *sol = calloc(1, sizeof *sol);
  if (!sol) return IC_ENOMEM;
  sol->basis = basis_of(p), sol->N = L->N, sol->c = L->c;
  L->c = NULL;
  sol->a = L->rho * p->a_H, sol->centre = r->centre, sol->tilt = r->tilt;
  sol->scale = p->mu_c * L->rho * p->a_H / ((1.0 - p->nu) * P) / r->lam;
  solution_free(r->kind_solution);
  r->kind_solution = sol;
  r->have_level = 1;
  return IC_OK;
}

/* The ladder's refusal: solver.tol not met within cap. */
static int asym_not_met(ic_result *r, const ic_plan *p, size_t cap) {
  /* the largest of those the ladder judged: p_max counts where it is bounded */
  double e = fmax(fmax(fmax(r->est_a0, r->est_lam), fmax(r->est_centre, r->est_tilt)),
                  p->peak_bounded ? r->est_pmax : 0.0);
  snprintf(r->msg, sizeof r->msg,
           "the asymmetric contact did not meet solver.tol = %.3g within n = %zu (estimate %.3g; its "
           "ladder's ceiling is n = %zu, %s); solver.tol = %g is met at that n",
           p->tol, r->n, e, cap, cap < p->n_max ? "the asymmetric contact's largest n whatever solver.n_max" : "solver.n_max",
           ic_tol_passing(e));
  return IC_ETOL;
}

/* A tabulated punch: the contact must stay within the samples (beyond them the profile is the
 * interpolant's linear extension, not the punch). */
static int asym_table_range(ic_result *r, const ic_plan *p) {
  double x0, x1;
  if (!r->have_level || !ic_punch_table_span(&p->punch, &x0, &x1)) return IC_OK;
  double left = r->centre - r->rho * p->a_H, right = r->centre + r->rho * p->a_H;
  if (left >= x0 && right <= x1) return IC_OK;
  snprintf(r->msg, sizeof r->msg,
           "punch.table: the contact %.6g m .. %.6g m leaves the table's range %.6g m .. %.6g m: extend "
           "punch.table",
           left, right, x0, x1);
  return IC_EINVAL;
}

/* The climb (adapt/climb.h) over the sequence of asym_sequence: each level solved from the
 * one before, the estimate from the second level on (asym_estimate). */
typedef struct {
  ic_result *r;
  const ic_plan *p;
  const size_t *seq;
  size_t nseq, nl;
  asym_level lv[32];
  asym_start s0;
  SUNContext ctx;
  double d_prev;
} asym_climb;

static int asym_climb_solve(void *data, size_t n) {
  asym_climb *cl = data;
  int st = asym_level_solve(cl->r, cl->p, n, cl->nl ? &cl->lv[cl->nl - 1] : NULL, &cl->s0, cl->ctx, &cl->lv[cl->nl]);
  if (!st) cl->nl++;
  return st;
}

static double asym_climb_estimate(void *data, size_t k) {
  asym_climb *cl = data;
  (void)k;
  if (cl->nl < 2) return INFINITY;
  return asym_estimate(cl->r, cl->p, &cl->lv[cl->nl - 1], &cl->lv[cl->nl - 2], &cl->d_prev);
}

static size_t asym_climb_next(void *data, size_t n) {
  const asym_climb *cl = data;
  for (size_t k = 0; k + 1 < cl->nseq; k++)
    if (cl->seq[k] == n) return cl->seq[k + 1];
  return 0;
}

static int asym_solve(ic_result *r) {
  const ic_plan *p = r->plan;
  r->stages |= IC_STAGE_DISCRETISATION | IC_STAGE_NEWTON;
  r->scheme = NULL; /* no scheme of the registry: the kind's own bases */
  r->asym = 1;
  size_t cap = p->n_max < ASYM_N_CAP ? p->n_max : ASYM_N_CAP, seq[32];
  double need = 0.0;
  int st = asym_refusals(r, p, cap, &need);
  if (st) return st;
  asym_climb cl = {.r = r, .p = p, .seq = seq, .d_prev = INFINITY};
  cl.nseq = asym_sequence(p, cap, need, seq);
  if (!cl.nseq) return IC_ENOCONV;
  if (SUNContext_Create(IC_SUN_COMM_NULL, &cl.ctx) != 0) return IC_ENOMEM;
  cl.s0 = asym_first_start(r, p);
  r->have_nonlinear = 1;
  static const ic_climb climb = {asym_climb_solve, asym_climb_estimate, asym_climb_next, 3};
  st = ic_climb_run(&climb, &cl, seq[0], p->tol, !p->n_fixed);
  SUNContext_Free(&cl.ctx);
  if (!st || st == IC_ETOL) {
    int sr = asym_result(r, p, &cl.lv[cl.nl - 1]);
    st = sr ? sr : st ? asym_not_met(r, p, cap) : IC_OK;
  }
  for (size_t k = 0; k < cl.nl; k++) free(cl.lv[k].c);
  if (!st || st == IC_ETOL) {
    int t = asym_table_range(r, p);
    if (t) st = t;
  }
  return st;
}

/* The plane-boundary reference: the plan with the layer off (the model Hertz: no kernel, no
 * Winkler term) and the full problem for the load r->P found, the same moment or tilt.  Cheap
 * (no kernel).  A failure leaves plane_known = 0 (the reference is then not reported). */
static int asym_plane(ic_result *r) {
  const ic_plan *p = r->plan;
  if (p->model == IC_MODEL_HERTZ) { /* the solve is its own reference */
    r->plane_known = 1;
    r->plane_a = r->a0, r->plane_centre = r->centre, r->plane_pmax = r->p_max;
    return IC_OK;
  }
  ic_plan q = *p;
  q.model = IC_MODEL_HERTZ;
  q.problem = IC_PROBLEM_FULL;
  q.P = r->P;
  double aH = ic_punch_width_from_load(&p->punch, p->mu_c, p->nu, r->P);
  q.a_H = aH > 0 && isfinite(aH) ? aH : r->a0;
  memset(&q.scaling, 0, sizeof q.scaling);
  ic_result *t = calloc(1, sizeof *t);
  if (!t) return IC_ENOMEM;
  t->plan = &q;
  int st = asym_solve(t);
  asym_solution *sol = r->kind_solution;
  if (st == IC_OK) {
    r->plane_known = 1;
    r->plane_a = t->rho * q.a_H;
    r->plane_centre = t->centre;
    r->plane_pmax = t->pstar_max * r->P / r->plane_a;
    sol->plane = t->kind_solution;
    t->kind_solution = NULL;
  } else {
    ic_result_warn(r, "the plane-boundary reference of the asymmetric contact was not found: %s", t->msg);
    st = st == IC_ENOMEM ? st : IC_OK;
  }
  solution_free(t->kind_solution);
  free(t);
  return st;
}

static int asym_kind_solve(ic_result *r) {
  int st = asym_solve(r);
  ic_kind_rough_remark(r, st);
  return st;
}

/* The centred values first; then the plane-boundary reference: for another punch than the
 * cylinder a_plane and p_plane_max are the tilted (or eccentric) plane contact's, not the
 * centred one's (the cylinder's are Hertz's, shifted); a_H and p_H_max stay the centred ones. */
static int asym_kind_finish(ic_result *r) {
  ic_kind_centred_values(r);
  if (!r->plan->physical) return IC_OK;
  int st = asym_plane(r);
  if (st) return st;
  if (!ic_punch_plane_closed_form(&r->plan->punch)) {
    r->a_plane = r->plane_known ? r->plane_a : NAN;
    r->p_plane_max = r->plane_known ? r->plane_pmax : NAN;
  }
  return IC_OK;
}

/* The plane boundary's tilted cylinder is Hertz shifted by R tilt; another punch's tilted
 * plane pressure is the plane-boundary solve's (asym_plane), at the same x. */
static double asym_kind_plane_pressure(const ic_result *r, double s) {
  const ic_punch *pu = &r->plan->punch;
  if (ic_punch_plane_closed_form(pu))
    return ic_punch_plane_pressure(pu, r->P, r->aH_load, r->centre + s * r->a0 - r->plan->R * r->tilt);
  if (!r->plane_known || !r->plan->physical) return NAN;
  double sp = (r->centre + s * r->a0 - r->plane_centre) / r->plane_a;
  if (!(fabs(sp) < 1.0)) return 0.0;
  const asym_solution *sol = r->kind_solution, *L = sol->plane ? sol->plane : sol;
  return basis_pressure(L->basis, L->N, L->c, sp) * r->P / r->plane_a;
}

static const char *asym_kind_method(const ic_result *r) {
  (void)r;
  return "asymmetric";
}

/* The solution as the checks and the record read it. */
static double asym_kind_pstar(const ic_result *r, double s) {
  const asym_solution *sol = r->kind_solution;
  if (fabs(s) >= 1.0 || !sol) return 0.0;
  return basis_pressure(sol->basis, sol->N, sol->c, s);
}
static void asym_kind_pstar_many(const ic_result *r, const double *s, double *p, size_t count) {
  for (size_t i = 0; i < count; i++) p[i] = asym_kind_pstar(r, s[i]);
}
static double asym_kind_gap_rhs(const ic_result *r, double s) {
  const asym_solution *sol = r->kind_solution;
  return r->lam * (sol->scale * (ic_punch_slope(&r->plan->punch, sol->centre + sol->a * s) - sol->tilt));
}
static size_t asym_kind_modes(const ic_result *r) { return ((const asym_solution *)r->kind_solution)->N; }
static int asym_kind_mirrored(const ic_result *r) {
  (void)r;
  return 0; /* the bases lean */
}
static void asym_kind_release(ic_result *r) {
  solution_free(r->kind_solution);
  r->kind_solution = NULL;
}

static double asym_kind_abscissa(const ic_result *r, double s) {
  return r->plan->physical ? r->centre + s * r->a0 : s;
}

const ic_problem_kind ic_kind_asymmetric = {
    .name = "asymmetric",
    .reports = IC_REPORTS_PEAK | IC_REPORTS_ENDS,
    .solve = asym_kind_solve,
    .finish = asym_kind_finish,
    .abscissa = asym_kind_abscissa,
    .plane_pressure = asym_kind_plane_pressure,
    .pstar = asym_kind_pstar,
    .pstar_many = asym_kind_pstar_many,
    .gap_rhs = asym_kind_gap_rhs,
    .modes = asym_kind_modes,
    .mirrored = asym_kind_mirrored,
    .release = asym_kind_release,
    .no_study = "the asymmetric contact (punch.tilt, load.M or load.eccentricity) is solved by one scheme "
                "only; the convergence study compares the symmetric ones (use solver.n for a level)",
    .method = asym_kind_method,
    .peak = ic_kind_centred_peak,
    .flat_layer = 0,
};
