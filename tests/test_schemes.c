/* tests/test_schemes.c — the discretisations of the simplified problem:
 * nodes and weights, Hertz exactness, observed orders, published check values
 * (shared/MATH.md §5), agreement of the two methods, honesty of the estimate. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "impcontact.h"
#include "solver.h"
#include "tap.h"

static double lam_at(const ic_disc_type *t, size_t n, double alpha0, double beta0, double *p0) {
  ic_level L;
  if (ic_level_init(&L, t, n)) return NAN;
  double lam = NAN;
  if (ic_level_solve_linear(&L, beta0, alpha0) == IC_OK) {
    lam = L.x[L.m - 1];
    if (p0) *p0 = ic_level_pressure(&L, 0.0);
  }
  ic_level_free(&L);
  return lam;
}

/* Solve through the public API with extra scene keys. */
static int solve_scene(const char *text, ic_result **r) {
  ic_scene *sc;
  ic_scene_new(&sc);
  int st = ic_scene_read_string(sc, text, "<test>");
  if (st == IC_OK) st = ic_solve(sc, r);
  else *r = NULL;
  ic_scene_free(sc);
  return st;
}

/* Reference lam: the extrapolated spectral solve at n = 256 (error ~1e-14). */
static double ref_lam(double alpha0, double beta0) {
  char text[256];
  snprintf(text, sizeof text, "[model]\nalpha0 = %.17g\nbeta0 = %.17g\n[solver]\nn = 256\n", alpha0, beta0);
  ic_result *r;
  double lam = NAN;
  if (solve_scene(text, &r) == IC_OK) ic_result_get(r, "lam", &lam);
  ic_result_free(r);
  return lam;
}

int main(void) {
  /* Gauss–Chebyshev (2nd kind) weights integrate sqrt(1-x^2) x^{2j} exactly. */
  {
    size_t n = 15;
    double sum0 = 0, sum2 = 0, sum4 = 0;
    for (size_t k = 1; k <= n; k++) {
      double th = (double)k * M_PI / (double)(n + 1), w = M_PI / (double)(n + 1) * sin(th) * sin(th);
      double x = cos(th);
      sum0 += w, sum2 += w * x * x, sum4 += w * pow(x, 4);
    }
    tap_rel(sum0, M_PI / 2, 1e-14, "sum w_k = int sqrt(1-x^2) = pi/2");
    tap_rel(sum2, M_PI / 8, 1e-14, "sum w_k x_k^2 = pi/8");
    tap_rel(sum4, M_PI / 16, 1e-14, "sum w_k x_k^4 = pi/16");
  }
  /* Hertz: beta0 = 0 is exact for both schemes at every n. */
  {
    const ic_disc_type *types[] = {&ic_disc_paper, &ic_disc_spectral};
    for (int i = 0; i < 2; i++) {
      ic_level L;
      ic_level_init(&L, types[i], 31);
      ic_level_solve_linear(&L, 0.0, 0.5);
      double worst = 0;
      for (int k = 0; k <= 40; k++) {
        double s = -1 + k / 20.0, e = fabs(ic_level_pressure(&L, s) - 2 / M_PI * sqrt(fmax(0, 1 - s * s)));
        if (e > worst) worst = e;
      }
      tap_rel(L.x[L.m - 1], 1.0, 1e-13, types[i]->name);
      tap_ok(worst < 1e-13, "%s: beta0 = 0 gives p* = (2/pi) sqrt(1-s^2) to %.1e", types[i]->name, worst);
      ic_level_free(&L);
    }
  }
  /* Published check values (MATH.md §5), within each scheme's error at its n. */
  {
    double ref1 = 1.77027555755, ref2 = 1.01873168696, p0;
    double l = lam_at(&ic_disc_paper, 1023, 0.5, 2.0, &p0);
    tap_rel(l, ref1, 1e-6, "paper n = 1023: lam(0.5, 2) within 1e-6 of 1.77027555755");
    tap_rel(p0, 0.61458540266, 1e-5, "paper n = 1023: p*(0) for (0.5, 2)");
    l = lam_at(&ic_disc_spectral, 128, 0.5, 2.0, &p0);
    tap_rel(l, ref1, 5e-10, "spectral n = 128 (degree 255): lam(0.5, 2)");
    tap_rel(p0, 0.61458540266, 5e-10, "spectral n = 128: p*(0) for (0.5, 2)");
    l = lam_at(&ic_disc_spectral, 128, 0.1, 0.5, &p0);
    tap_rel(l, ref2, 5e-10, "spectral n = 128: lam(0.1, 0.5)");
    tap_rel(p0, 0.63841754834, 5e-10, "spectral n = 128: p*(0) for (0.1, 0.5)");
    l = ref_lam(0.5, 2.0);
    tap_rel(l, ref1, 2e-11, "spectral extrapolated n = 256: lam(0.5, 2) to the 11 published digits");
    l = ref_lam(0.1, 0.5);
    tap_rel(l, ref2, 2e-11, "spectral extrapolated n = 256: lam(0.1, 0.5) to the 11 published digits");
  }
  /* Observed orders from three n (errors against a far finer spectral solve). */
  {
    double ref = ref_lam(0.5, 2.0);
    double e1 = fabs(lam_at(&ic_disc_paper, 63, 0.5, 2, NULL) - ref);
    double e2 = fabs(lam_at(&ic_disc_paper, 127, 0.5, 2, NULL) - ref);
    double e3 = fabs(lam_at(&ic_disc_paper, 255, 0.5, 2, NULL) - ref);
    double o1 = log(e1 / e2) / log(128.0 / 64.0), o2 = log(e2 / e3) / log(256.0 / 128.0);
    tap_ok(fabs(o1 - 2) < 0.15 && fabs(o2 - 2) < 0.15, "paper scheme: observed order %.3f, %.3f (expect 2)", o1, o2);
    e1 = fabs(lam_at(&ic_disc_spectral, 24, 0.5, 2, NULL) - ref);
    e2 = fabs(lam_at(&ic_disc_spectral, 48, 0.5, 2, NULL) - ref);
    e3 = fabs(lam_at(&ic_disc_spectral, 96, 0.5, 2, NULL) - ref);
    o1 = log(e1 / e2) / log(2.0), o2 = log(e2 / e3) / log(2.0);
    tap_ok(o1 > 3.7 && o2 > 3.7, "spectral scheme: observed order %.3f, %.3f (expect 4)", o1, o2);
  }
  /* Two methods agree to the coarser one's estimate; estimates are honest on a grid. */
  {
    const double alphas[] = {0.05, 0.25, 1.0, 2.0}, betas[] = {0.5, 2.0, 5.0};
    for (size_t i = 0; i < 4; i++)
      for (size_t j = 0; j < 3; j++) {
        char text[512];
        double ref = ref_lam(alphas[i], betas[j]);
        const char *methods[] = {"auto", "paper"};
        for (int m = 0; m < 2; m++) {
          snprintf(text, sizeof text, "[model]\nalpha0 = %g\nbeta0 = %g\n[solver]\nmethod = %s\ntol = %g\n",
                   alphas[i], betas[j], methods[m], m ? 1e-5 : 1e-8);
          ic_result *r;
          int st = solve_scene(text, &r);
          double lam = NAN, est = NAN;
          if (st == IC_OK) {
            ic_result_get(r, "lam", &lam);
            ic_result_get(r, "error_estimate.lam", &est);
          }
          double err = fabs(lam - ref) / ref;
          tap_ok(st == IC_OK && err <= est && est <= 100 * fmax(err, 1e-14 * 100),
                 "%s (%g, %g): true error %.2e <= estimate %.2e <= 100x", methods[m], alphas[i],
                 betas[j], err, est);
          ic_result_free(r);
        }
      }
  }
  return tap_done();
}
