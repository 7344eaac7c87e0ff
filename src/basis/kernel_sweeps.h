/* src/basis/kernel_sweeps.h — the product integration of the layer's exponential kernel that
 * the spectral, enriched and mapped schemes share (kernel_sweeps.c).
 *
 * Each of those schemes collocates at N points s_0 > s_1 > ... > s_{N-1} > 0 (p* even) and
 * needs, for every basis function f_k,
 *   G_k(s_i) = int_{-1}^{1} f_k(e) sgn(s_i - e) exp(-|s_i - e|/alpha0) de
 * (and its alpha0-derivative for the full problem's Jacobian).  The scheme cuts [0, 1] in
 * e into the panels between the collocation points (panel 0 from e = 1 down to s_0, panel
 * N the half panel from s_{N-1} to e = 0) and adds a panel's quadrature, referred to a
 * point s (ic_sweep_panel_fn); the sweeps here run down and back up over them, moving the
 * reference point from one s_i to the next by one factor exp(-delta/alpha0)
 * (ic_sweep_shift), so that each panel is integrated twice in all instead of once per
 * collocation point.  The basis-specific part, the panel's nodes and functions, stays
 * with the scheme; ic_sweep_modes4 is the inner loop both schemes' sine modes use. */
#ifndef IC_KERNEL_SWEEPS_H
#define IC_KERNEL_SWEEPS_H

#include <stddef.h>

/* acc[k] (dacc[k], if not NULL) += panel j's sum_q w_q exp(-z_q/alpha0) f_k(e_q) (times z_q),
 * z_q = sign (e_q - s) >= 0. */
typedef void (*ic_sweep_panel_fn)(void *ctx, size_t j, double s, double sign, double *acc, double *dacc);

/* Rows 0..N-1 of K (column k at K + k m) and of dK (NULL: not wanted) for the N basis
 * functions: the kernel term of the collocation equations, -G_k(s_i), and its derivative
 * in alpha0.  s: the collocation points; ebp[j + 2]: the lower end in e of panel j + 1
 * (ebp[N + 1] = 0).  U, U1: the scheme's accumulators (N doubles each; U1 only with dK).
 * K and dK must be zero on entry. */
void ic_kernel_sweeps(size_t N, size_t m, const double *s, const double *ebp, double alpha0,
                      ic_sweep_panel_fn add, void *ctx, double *U, double *U1, double *K, double *dK);

/* Move the sweep's reference point by delta >= 0: every term decays by exp(-delta/alpha0);
 * the alpha0-derivative sums gain delta times the value. */
void ic_sweep_shift(double *U, double *U1, size_t N, double delta, double alpha0);

/* Four nodes' contributions to the K sine modes sin((2k+1) ph): weights w[4] (and, if dacc,
 * d[4] = w z), the recurrence's 2 cos(2 ph) in c2[4] and sin(ph) in sn[4].  Four at a time:
 * the mode recurrences of different nodes are independent, which hides the latency of
 * each one's chain; sin((2k+3) ph) = 2 cos(2 ph) sin((2k+1) ph) - sin((2k-1) ph). */
void ic_sweep_modes4(size_t K, const double *w, const double *d, const double *c2, const double *sn, double *acc,
                     double *dacc);

#endif
