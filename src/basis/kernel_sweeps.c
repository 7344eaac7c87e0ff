/* src/basis/kernel_sweeps.c — the kernel's product-integration sweeps (kernel_sweeps.h). */
#include "config.h"

#include <math.h>
#include <string.h>

#include "basis/kernel_sweeps.h"

void ic_sweep_shift(double *U, double *U1, size_t N, double delta, double alpha0) {
  double rho = exp(-delta / alpha0);
  for (size_t k = 0; k < N; k++) {
    if (U1) U1[k] = rho * (U1[k] + delta * U[k]);
    U[k] *= rho;
  }
}

/* From above (e > s, sgn(s - e) = -1), down in e from e = 1: the row of s_i is the sum so
 * far, referred to s_i.  Continued to e = 0, the sum is int_0^1 f e^(-e/alpha) de, which
 * for the even f is also the integral over e < 0 referred to e = 0: so the sweep from
 * below (e < s, sgn = +1) starts there and runs back up through the same panels, without
 * the half e < 0. */
void ic_kernel_sweeps(size_t N, size_t m, const double *s, const double *ebp, double alpha0,
                      ic_sweep_panel_fn add, void *ctx, double *U, double *U1, double *K, double *dK) {
  double a2 = alpha0 * alpha0;
  memset(U, 0, N * sizeof(double));
  if (U1) memset(U1, 0, N * sizeof(double));
  for (size_t i = 0; i < N; i++) {
    if (i > 0) ic_sweep_shift(U, U1, N, s[i - 1] - s[i], alpha0);
    add(ctx, i, s[i], +1.0, U, U1);
    for (size_t k = 0; k < N; k++) {
      K[i + k * m] = -U[k];
      if (dK) dK[i + k * m] = -U1[k] / a2;
    }
  }
  ic_sweep_shift(U, U1, N, s[N - 1], alpha0);
  add(ctx, N, 0.0, +1.0, U, U1); /* [s_{N-1}, 0]: now the sum over e < 0 */
  for (size_t j = N; j-- > 0;) {
    /* panel j + 1 (the half panel for j = N - 1) runs from s_{j+1} (0) up to s_j */
    ic_sweep_shift(U, U1, N, s[j] - ebp[j + 2], alpha0);
    add(ctx, j + 1, s[j], -1.0, U, U1);
    for (size_t k = 0; k < N; k++) {
      K[j + k * m] += U[k];
      if (dK) dK[j + k * m] += U1[k] / a2;
    }
  }
}

void ic_sweep_modes4(size_t K, const double *w, const double *d, const double *c2, const double *sn, double *acc,
                     double *dacc) {
  double w0 = w[0], w1 = w[1], w2 = w[2], w3 = w[3];
  double a0 = c2[0], a1 = c2[1], a2 = c2[2], a3 = c2[3];
  double s0 = sn[0], s1 = sn[1], s2 = sn[2], s3 = sn[3];
  double p0 = -s0, p1 = -s1, p2 = -s2, p3 = -s3;
  if (dacc) {
    double d0 = d[0], d1 = d[1], d2 = d[2], d3 = d[3];
    for (size_t k = 0; k < K; k++) {
      acc[k] += (w0 * s0 + w1 * s1) + (w2 * s2 + w3 * s3);
      dacc[k] += (d0 * s0 + d1 * s1) + (d2 * s2 + d3 * s3);
      double x0 = a0 * s0 - p0, x1 = a1 * s1 - p1, x2 = a2 * s2 - p2, x3 = a3 * s3 - p3;
      p0 = s0, p1 = s1, p2 = s2, p3 = s3;
      s0 = x0, s1 = x1, s2 = x2, s3 = x3;
    }
  } else {
    for (size_t k = 0; k < K; k++) {
      acc[k] += (w0 * s0 + w1 * s1) + (w2 * s2 + w3 * s3);
      double x0 = a0 * s0 - p0, x1 = a1 * s1 - p1, x2 = a2 * s2 - p2, x3 = a3 * s3 - p3;
      p0 = s0, p1 = s1, p2 = s2, p3 = s3;
      s0 = x0, s1 = x1, s2 = x2, s3 = x3;
    }
  }
}
