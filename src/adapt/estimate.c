/* src/adapt/estimate.c — the pieces of the ladders' error estimates (estimate.h). */
#include "config.h"

#include <math.h>

#include "adapt/estimate.h"

double ic_rounding_floor(size_t m) { return 1e-15 * (double)m; }

double ic_rel_diff(double a, double b, size_t m) {
  double d = fabs(a - b) / fabs(a), floor_ = ic_rounding_floor(m);
  return d > floor_ ? d : floor_;
}

double ic_estimate_ratio3(double v0, double v1, double v2, double floor) {
  double d1 = fabs(v1 - v0), d2 = fabs(v2 - v1), scale = fabs(v2) > 0 ? fabs(v2) : 1.0;
  if (d2 == 0.0 && d1 == 0.0) return floor;
  double ratio = d2 > 0 ? d1 / d2 : INFINITY;
  double est = ratio > 1.5 ? d2 / (ratio - 1.0) : 2.0 * d2 + d1;
  if (est < d2) est = d2;
  est /= scale;
  return est > floor ? est : floor;
}

double ic_observed_factor(double d, double d_prev, double r_n) {
  if (!(isfinite(d_prev) && d < d_prev && d > 0)) return 2.0;
  double p = log(d_prev / d) / log(r_n);
  return fmax(1.0, 2.0 / (pow(r_n, p) - 1.0));
}
