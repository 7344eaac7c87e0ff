/* src/basis/mapped_angle.c — the inverse of the mapped angle (mapped_angle.h). */
#include "config.h"

#include <math.h>
#include <stddef.h>

#include "basis/mapped_angle.h"
#include "basis/mapped_tables.h"

double ic_map_inverse_half(double th, int newton_steps) {
  double t = 0.5 * M_PI;
  if (ic_mapped_table_a == IC_MAP_A) {
    const double *tt = ic_mapped_inv_th, *dg = ic_mapped_inv_dg;
    size_t lo = 0, hi = IC_MAPPED_INV_CELLS;
    while (hi - lo > 1) {
      size_t mid = (lo + hi) / 2;
      if (tt[mid] <= th) lo = mid;
      else hi = mid;
    }
    double h = tt[hi] - tt[lo], u = (th - tt[lo]) / h, cell = 0.5 * M_PI / IC_MAPPED_INV_CELLS;
    double m0 = h / dg[lo], m1 = h / dg[hi], u2 = u * u, u3 = u2 * u;
    t = cell * (double)lo * (2 * u3 - 3 * u2 + 1) + m0 * (u3 - 2 * u2 + u) + cell * (double)hi * (-2 * u3 + 3 * u2) +
        m1 * (u3 - u2);
  } else
    newton_steps = 60;
  for (int k = 0; k < newton_steps; k++) t -= (ic_map_g(t) - th) / ic_map_dg(t);
  return fmin(fmax(t, 0.0), 0.5 * M_PI);
}

double ic_map_inverse(double th, int newton_steps) {
  if (th > 0.5 * M_PI) return M_PI - ic_map_inverse_half(M_PI - th, newton_steps);
  if (!(th > 0)) return 0.0;
  return ic_map_inverse_half(th, newton_steps);
}

double ic_map_acos(double s) {
  if (s > 0.5) return 2.0 * asin(sqrt(0.5 * (1.0 - s)));
  if (s < -0.5) return M_PI - 2.0 * asin(sqrt(0.5 * (1.0 + s)));
  return acos(s);
}
