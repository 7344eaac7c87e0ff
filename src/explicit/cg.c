/* src/explicit/cg.c — the constrained conjugate gradient of Polonsky & Keer (1999) for the
 * explicit contact problem (explicit.h), and the sub-cell ends of a contact spot. */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "impcontact.h"
#include "explicit/explicit.h"
#include "explicit/fftconv.h"

/* Polonsky & Keer (1999), Wear 231, the algorithm of their Sec. 2, step by step:
 *   (a) g = K p + shape; on the contact set Ic = {p > 0}: g -= mean_Ic g (that mean is delta);
 *   (b) G = sum_Ic g^2; t = g + [restart ? 0 : G / G_old] t on Ic, 0 elsewhere;
 *   (c) r = K t, r -= mean_Ic r; tau = sum_Ic g t / sum_Ic r t;
 *   (d) p -= tau t on Ic, negative values set to 0;
 *   (e) cells out of contact with g < 0 (overlap) enter it, p -= tau g there, and the next
 *       direction restarts (steepest descent);
 *   (f) p scaled to the load; stop when dx sum |p - p_old| / load < tol.
 * The log kernel is positive definite on directions of zero sum, which is where (c) works:
 * its constant (the datum of the displacement) drops out of tau. */
/* (a): the gap g = K p + shape less its mean on the contact set (that mean, *delta, is the
 * approach), and *G = sum of g^2 there; returns the contact set's size. */
static size_t pk_gap_on_contact(size_t n, const double *u, const double *shape, const double *p, double *g,
                                double *delta, double *G) {
  double gbar = 0.0;
  size_t nc = 0;
  for (size_t i = 0; i < n; i++) {
    g[i] = u[i] + shape[i];
    if (p[i] > 0.0) gbar += g[i], nc++;
  }
  *G = 0.0;
  if (!nc) return 0;
  gbar /= (double)nc;
  *delta = gbar;
  for (size_t i = 0; i < n; i++) {
    g[i] -= gbar;
    if (p[i] > 0.0) *G += g[i] * g[i];
  }
  return nc;
}

/* (d) and (e): the step along t on the contact set, clipped at 0, and the overlapping cells
 * out of it entered. */
static void pk_step(size_t n, double tau, const double *t, const double *g, double *p, int *overlap,
                    int *clipped) {
  for (size_t i = 0; i < n; i++) {
    if (p[i] > 0.0) {
      p[i] -= tau * t[i];
      if (p[i] < 0.0) p[i] = 0.0, *clipped = 1;
    } else if (g[i] < 0.0) {
      p[i] = -tau * g[i];
      *overlap = 1;
    }
  }
}

/* The preconditioned residual z = Pi M Pi g on the contact set (Pi: restriction to it with
 * the mean removed, which keeps the load; M: fftconv's approximate inverse of K) into z;
 * returns sum g z there, the quantity whose ratio gives the conjugate direction's weight. */
static double pk_precondition(xp_conv *c, size_t n, const double *p, const double *g, double *z, size_t nc) {
  for (size_t i = 0; i < n; i++) z[i] = p[i] > 0.0 ? g[i] : 0.0;
  xp_conv_precond(c, z, z);
  double zbar = 0.0, gz = 0.0;
  for (size_t i = 0; i < n; i++)
    if (p[i] > 0.0) zbar += z[i];
  zbar /= (double)nc;
  for (size_t i = 0; i < n; i++) {
    z[i] = p[i] > 0.0 ? z[i] - zbar : 0.0;
    gz += g[i] * z[i];
  }
  return gz;
}

/* (c): the step's numerator sum g t and denominator sum (r - mean r) t on the contact set. */
static void pk_line(size_t n, const double *p, const double *g, const double *t, const double *r, size_t nc,
                    double *num, double *den) {
  double rbar = 0.0;
  for (size_t i = 0; i < n; i++)
    if (p[i] > 0.0) rbar += r[i];
  rbar /= (double)nc;
  *num = *den = 0.0;
  for (size_t i = 0; i < n; i++)
    if (p[i] > 0.0) *num += g[i] * t[i], *den += (r[i] - rbar) * t[i];
}

/* (f): p, and u = K p with it, scaled to the load; *change = dx sum |p - p_old| / load.
 * 0 when the sum is not a positive number. */
static int pk_scale(size_t n, double dx, double load, double *p, double *u, const double *p_old, double *change) {
  double sum = 0.0;
  for (size_t i = 0; i < n; i++) sum += p[i];
  if (!(sum > 0.0) || !isfinite(sum)) return 0;
  double scale = load / (dx * sum), diff = 0.0;
  for (size_t i = 0; i < n; i++) {
    p[i] *= scale;
    u[i] *= scale;
    diff += fabs(p[i] - p_old[i]);
  }
  *change = diff * dx / load;
  return 1;
}

int xp_solve(const xp_problem *pr, double *p, double *gap, xp_stats *st) {
  size_t n = pr->n;
  double dx = pr->dx;
  double *g = malloc(n * sizeof *g), *t = calloc(n, sizeof *t), *r = malloc(n * sizeof *r);
  double *u = malloc(n * sizeof *u);
  xp_conv *c = xp_conv_new(n, dx, pr->Estar, pr->periodic, pr->threads);
  if (!g || !t || !r || !u || !c) {
    free(g), free(t), free(r), free(u), xp_conv_free(c);
    return IC_ENOMEM;
  }
  double sum = 0.0;
  for (size_t i = 0; i < n; i++) sum += p[i] > 0.0 ? p[i] : 0.0;
  if (!(sum > 0.0))
    for (size_t i = 0; i < n; i++) p[i] = pr->load / (dx * (double)n);
  int restart = 1, status = IC_ENOCONV, have_u = 0;
  double G_old = 1.0, delta = 0.0, change = INFINITY;
  size_t it;
  for (it = 0; it < pr->max_iter; it++) {
    /* (a); u = K p is carried from the step before when the step was a plain one (no cell
     * clipped or added: p_new = scale (p - tau t), so u_new = scale (u - tau K t)), and
     * recomputed after the others and every 32 iterations (against the drift) */
    if (!have_u || it % 32 == 0) xp_conv_apply(c, p, u);
    double G;
    size_t nc = pk_gap_on_contact(n, u, pr->shape, p, g, &delta, &G);
    if (!nc) break;
    /* (b), with the residual preconditioned (into r, free until (c)) when asked */
    double Gz = pr->precond ? pk_precondition(c, n, p, g, r, nc) : G;
    const double *z = pr->precond ? r : g;
    for (size_t i = 0; i < n; i++)
      t[i] = p[i] > 0.0 ? z[i] + (restart ? 0.0 : Gz / G_old) * t[i] : 0.0;
    G_old = Gz;
    xp_conv_apply(c, t, r);                                   /* (c) */
    double num, den;
    pk_line(n, p, g, t, r, nc, &num, &den);
    if (!(den > 0.0)) { /* converged to rounding (t = 0), or a lost direction: restart */
      if (G == 0.0) {
        status = IC_OK;
        break;
      }
      restart = 1;
      continue;
    }
    double tau = num / den;
    for (size_t i = 0; i < n; i++) u[i] -= tau * r[i];
    memcpy(r, p, n * sizeof *r); /* r is done with: p_old */
    int overlap = 0, clipped = 0;
    pk_step(n, tau, t, g, p, &overlap, &clipped);
    restart = overlap;
    have_u = !overlap && !clipped;
    if (!pk_scale(n, dx, pr->load, p, u, r, &change)) {     /* (f) */
      status = IC_ENONFINITE;
      break;
    }
    if (pr->progress) pr->progress(pr->data, it + 1, change);
    if (change < pr->tol) {
      status = IC_OK;
      it++;
      break;
    }
  }
  if (gap && status == IC_OK) {
    xp_conv_apply(c, p, u);
    double G;
    pk_gap_on_contact(n, u, pr->shape, p, g, &delta, &G);
    for (size_t i = 0; i < n; i++) gap[i] = p[i] > 0.0 ? 0.0 : g[i];
  }
  if (st) *st = (xp_stats){delta, it, change};
  free(g), free(t), free(r), free(u);
  xp_conv_free(c);
  return status;
}

/* Distance (in cells, outward from the centre of the end cell) to the end, from the gap of
 * the two cells beyond it: g^(2/3) is linear in the distance near a smooth end. */
static int end_by_gap(double g1, double g2, double *s) {
  if (g1 < 0.0 && g1 > -1e-9 * g2) g1 = 0.0;
  if (!(g1 >= 0.0) || !(g2 > g1)) return 0;
  double q1 = cbrt(g1 * g1), q2 = cbrt(g2 * g2);
  double v = 1.0 - q1 / (q2 - q1);
  if (!(v >= 0.0 && v <= 1.0)) return 0;
  *s = v;
  return 1;
}

/* The same through three cells: g^(2/3) = c (s - s*) (1 + k (s - s*)) near the end, a
 * quadratic in s whose root removes the curvature's O(dx) bias of the two-cell line. */
static int end_by_gap3(double g1, double g2, double g3, double *s) {
  if (g1 < 0.0 && g1 > -1e-9 * g3) g1 = 0.0; /* the solve's rounding on a cell at the end */
  if (!(g1 >= 0.0) || !(g2 > g1) || !(g3 > g2)) return 0;
  double q1 = cbrt(g1 * g1), q2 = cbrt(g2 * g2), q3 = cbrt(g3 * g3);
  /* q(s) = q1 + b (s - 1) + c (s - 1)(s - 2) */
  double b = q2 - q1, c = 0.5 * (q3 - 2.0 * q2 + q1);
  /* q(s*) = 0 with u = s* - 1 <= 0: c u^2 + (b - c) u + q1 = 0 */
  double B = b - c, u;
  if (fabs(c) < 1e-12 * fabs(B)) u = -q1 / B;
  else {
    double disc = B * B - 4.0 * c * q1;
    if (disc < 0.0) return 0;
    double sq = sqrt(disc), qq = -0.5 * (B + (B > 0 ? sq : -sq));
    double u1 = qq / c, u2 = q1 / qq;
    /* the root nearest the first cell beyond the end */
    u = fabs(u1 + 0.5) < fabs(u2 + 0.5) ? u1 : u2;
  }
  double v = 1.0 + u;
  if (!(v >= 0.0 && v <= 1.0)) return 0;
  *s = v;
  return 1;
}

/* ... or from the pressure of the end cell and the next one in: p^2 linear in distance. */
static double end_by_pressure(double p0, double p1) {
  double q0 = p0 * p0, q1 = p1 * p1;
  if (!(q1 > q0)) return 0.5;
  double v = q0 / (q1 - q0);
  return v > 1.0 ? 1.0 : v;
}

/* The pressure's square-root law fitted away from the end: p^2 by least squares as a quadratic
 * in the distance through the cells 2 to 5 in from the end cell (the two cells at the end
 * carry most of the grid's edge error, which depends on where the end falls in its cell).
 * Its root, as a distance outward from the end cell's centre in cells; 0 if none in
 * [-0.5, 1.5]. */
static int end_by_pressure_fit(const double *p, size_t end, int dir, double *s) {
  double S[5] = {0}, T[3] = {0};
  for (int k = 2; k < 6; k++) {
    double t = -(double)k, q = p[dir > 0 ? end - (size_t)k : end + (size_t)k];
    q *= q;
    double tp = 1.0;
    for (int j = 0; j < 5; j++) {
      S[j] += tp;
      if (j < 3) T[j] += tp * q;
      tp *= t;
    }
  }
  double a[3][4] = {{S[0], S[1], S[2], T[0]}, {S[1], S[2], S[3], T[1]}, {S[2], S[3], S[4], T[2]}}, c[3];
  for (int i = 0; i < 3; i++)
    for (int j = i + 1; j < 3; j++) {
      double f = a[j][i] / a[i][i];
      for (int k = i; k < 4; k++) a[j][k] -= f * a[i][k];
    }
  for (int i = 2; i >= 0; i--) {
    double v = a[i][3];
    for (int k = i + 1; k < 3; k++) v -= a[i][k] * c[k];
    c[i] = v / a[i][i];
  }
  double t;
  if (fabs(c[2]) < 1e-12 * fabs(c[1])) t = -c[0] / c[1];
  else {
    double disc = c[1] * c[1] - 4.0 * c[2] * c[0];
    if (!(disc >= 0.0)) return 0;
    double sq = sqrt(disc), r1 = (-c[1] + sq) / (2.0 * c[2]), r2 = (-c[1] - sq) / (2.0 * c[2]);
    t = fabs(r1 - 0.5) < fabs(r2 - 0.5) ? r1 : r2;
  }
  if (!(t >= -0.5 && t <= 1.5)) return 0;
  *s = t;
  return 1;
}

void xp_spot_ends(const double *p, const double *gap, size_t n, double x0, double dx,
                  size_t i_first, size_t i_last, double *left, double *right) {
  double s;
  /* left end: outward is -x */
  if (i_last >= i_first + 11 && end_by_pressure_fit(p, i_first, -1, &s))
    ;
  else if (gap && i_first >= 3 && end_by_gap3(gap[i_first - 1], gap[i_first - 2], gap[i_first - 3], &s))
    ;
  else if (gap && i_first >= 2 && end_by_gap(gap[i_first - 1], gap[i_first - 2], &s))
    ;
  else
    s = i_last > i_first ? end_by_pressure(p[i_first], p[i_first + 1]) : 0.5;
  *left = x0 + ((double)i_first + 0.5 - s) * dx;
  if (i_last >= i_first + 11 && end_by_pressure_fit(p, i_last, 1, &s))
    ;
  else if (gap && i_last + 3 < n && end_by_gap3(gap[i_last + 1], gap[i_last + 2], gap[i_last + 3], &s))
    ;
  else if (gap && i_last + 2 < n && end_by_gap(gap[i_last + 1], gap[i_last + 2], &s))
    ;
  else
    s = i_last > i_first ? end_by_pressure(p[i_last], p[i_last - 1]) : 0.5;
  *right = x0 + ((double)i_last + 0.5 + s) * dx;
}
