/* src/explicit/explicit.h — the explicit solution: the same body with its undulations drawn
 * on a grid, solved as a contact problem of the elastic half-plane (no layer model).
 *
 * The unknown is the pressure, piecewise constant on n cells of width dx (cell i centred at
 * x0 + (i + 1/2) dx), and the gap at the cell centres is
 *
 *   g_i = shape_i + u_i - delta,   u = K p  (fftconv.h),   shape = f + h0 (+ tilt term),
 *
 * with p >= 0, g >= 0, p g = 0 and dx sum p = load: a quadratic programme with one equality,
 * solved by the constrained conjugate gradient of Polonsky & Keer (1999), which fixes the
 * approach delta as the Lagrange multiplier of the load (the mean gap over the contact).
 * h0 is the scene's profile: the depth of the boundary below the plane of its crests
 * (microgeometry.h), so the body's surface is at -h0 and a crest touches first.
 */
#ifndef IC_EXPLICIT_EXPLICIT_H
#define IC_EXPLICIT_EXPLICIT_H

#include <stddef.h>

typedef struct {
  size_t n;
  double dx;
  int periodic;        /* the window is one period of a periodic problem (Westergaard) */
  const double *shape; /* f + h0 at the cell centres (m) */
  double load;         /* dx sum p (N/m): P, or the mean pressure times the window */
  double Estar;        /* plane-strain modulus E / (1 - nu^2) */
  double tol;          /* on dx sum |p_new - p_old| / load */
  size_t max_iter;
  int precond;         /* precondition the residual by fftconv's approximate inverse of K */
  int threads;         /* FFTW threads per transform (1: none) */
  void (*progress)(void *data, size_t iteration, double change); /* after each step, or NULL */
  void *data;
} xp_problem;

typedef struct {
  double delta;      /* the approach with the kernel's datum (fftconv.h: the cell width) */
  size_t iterations;
  double change;     /* the last relative change of p */
} xp_stats;

/* Solve; p holds a start on entry (all zero: uniform) and the pressure (Pa) on return;
 * gap (may be NULL) gets the gap at the cell centres.  IC_ENOCONV when max_iter is reached,
 * IC_ENOMEM. */
int xp_solve(const xp_problem *pr, double *p, double *gap, xp_stats *st);

/* The ends of a contact spot from the cells i_first..i_last (p > 0), refined inside the
 * cells by the gap's zero crossing: g ~ (distance)^(3/2) outside a smooth contact's end, so
 * g^(2/3) is fitted by a quadratic through the three cells beyond each end (two where only
 * two lie in the window); gap NULL (or no root there): the pressure's square-root law, p^2
 * linear in the distance, through the two end cells. */
void xp_spot_ends(const double *p, const double *gap, size_t n, double x0, double dx,
                  size_t i_first, size_t i_last, double *left, double *right);

#endif
