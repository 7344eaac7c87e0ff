/* src/adapt/estimate.c — the pieces of the ladders' error estimates (estimate.h). */
#include "config.h"

#include <math.h>

#include "adapt/estimate.h"

double ic_rounding_floor(size_t m) { return 1e-15 * (double)m; }

double ic_rel_diff(double a, double b, size_t m) {
  double d = fabs(a - b) / fabs(a), floor_ = ic_rounding_floor(m);
  return d > floor_ ? d : floor_;
}

double ic_observed_factor(double d, double d_prev, double r_n) {
  if (!(isfinite(d_prev) && d < d_prev && d > 0)) return 2.0;
  double p = log(d_prev / d) / log(r_n);
  return fmax(1.0, 2.0 / (pow(r_n, p) - 1.0));
}
