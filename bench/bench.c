/* bench/bench.c — benchmarks (not tests): time to tolerance per method over the
 * (alpha0, beta0) grid of the accuracy issue, and the full problem's solve time
 * against one simplified solve at the same n.  Medians of repeated in-process runs.
 *
 *   bench/bench [repeats]        (make bench)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "impcontact.h"

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static char last_method[32]; /* ic_result_method() of the last solve */

/* Median in-process time_s of `reps` solves; value and n of the last. */
static double median_time(const char *text, int reps, double *lam, double *n, int *status) {
  double t[64];
  *status = IC_OK;
  for (int i = 0; i < reps; i++) {
    ic_scene *sc;
    ic_result *r = NULL;
    ic_scene_new(&sc);
    int st = ic_scene_read_string(sc, text, "<bench>");
    if (st == IC_OK) st = ic_solve(sc, &r);
    ic_scene_free(sc);
    if (st) {
      *status = st;
      ic_result_free(r);
      return NAN;
    }
    ic_result_get(r, "time_s", &t[i]);
    ic_result_get(r, "lam", lam);
    ic_result_get(r, "n", n);
    snprintf(last_method, sizeof last_method, "%s", ic_result_method(r));
    ic_result_free(r);
  }
  qsort(t, (size_t)reps, sizeof *t, cmp);
  return t[reps / 2];
}

int main(int argc, char **argv) {
  int reps = argc > 1 ? atoi(argv[1]) : 5;
  if (reps < 1 || reps > 64) reps = 5;
  const double alphas[] = {0.05, 0.1, 0.25, 0.5, 1, 2}, betas[] = {0.5, 1, 2, 5};
  const double tols[] = {1e-6, 1e-8, 1e-10};
  char text[512];
  printf("# time to tolerance (median of %d in-process runs; paper: 1 run, tol 1e-6 only)\n", reps);
  printf("# default method (auto): e = enriched, s = spectral (auto's fallback)\n");
  printf("%-6s %-5s | %-22s %-22s %-22s | %-22s %s\n", "alpha0", "beta0", "default 1e-6 (n, ms)",
         "default 1e-8", "default 1e-10", "paper 1e-6 (n, ms)", "ratio@1e-6");
  double ratios[24], t10[24];
  int nr = 0, under1ms = 0;
  for (size_t i = 0; i < 6; i++)
    for (size_t j = 0; j < 4; j++) {
      double ts[3], ns[3], lam, tp, np;
      int st;
      printf("%-6g %-5g |", alphas[i], betas[j]);
      for (int k = 0; k < 3; k++) {
        snprintf(text, sizeof text, "[model]\nalpha0=%g\nbeta0=%g\n[solver]\ntol=%g\n", alphas[i], betas[j], tols[k]);
        ts[k] = median_time(text, reps, &lam, &ns[k], &st);
        printf(" %c n=%-5g %8.3f ms   ", last_method[0], ns[k], 1e3 * ts[k]);
      }
      t10[nr] = ts[2];
      under1ms += ts[2] <= 1e-3;
      snprintf(text, sizeof text, "[model]\nalpha0=%g\nbeta0=%g\n[solver]\nmethod=paper\ntol=1e-6\n", alphas[i], betas[j]);
      tp = median_time(text, 1, &lam, &np, &st);
      printf("| n=%-5g %9.2f ms    | %.0fx\n", np, 1e3 * tp, tp / ts[0]);
      ratios[nr++] = tp / ts[0];
      fflush(stdout);
    }
  qsort(ratios, (size_t)nr, sizeof *ratios, cmp);
  qsort(t10, (size_t)nr, sizeof *t10, cmp);
  printf("# median speed-up of the default method over paper at tol 1e-6: %.0fx (min %.0fx)\n",
         ratios[nr / 2], ratios[0]);
  printf("# tol 1e-10: median %.3f ms, max %.3f ms; %d of %d scenes within 1 ms\n", 1e3 * t10[nr / 2],
         1e3 * t10[nr - 1], under1ms, nr);

  /* Full problem against one simplified solve at the same n (default scene). */
  const char *full = "[material]\nE=210e9\nnu=0.3\n[punch]\nR=0.01\n[load]\nP=1e5\n[surface]\nprofile=sine\n"
                     "amplitude=1e-6\nperiod=1e-5\nH=1e-4\n[solver]\nn=%d\n";
  const char *simp = "[material]\nE=210e9\nnu=0.3\n[punch]\nR=0.01\n[load]\na0=%.17g\n[surface]\nprofile=sine\n"
                     "amplitude=1e-6\nperiod=1e-5\nH=1e-4\n[solver]\nn=%d\n";
  printf("# full problem (default scene) against one simplified solve at the same n, medians of %d\n", reps);
  printf("# (n <= 47: the enriched scheme, beyond: spectral)\n");
  static const int fulln[] = {23, 31, 47, 64, 128, 256};
  for (size_t q = 0; q < sizeof fulln / sizeof *fulln; q++) {
    int n = fulln[q];
    double lam, nn, a0 = 9.0303e-05;
    int st;
    snprintf(text, sizeof text, full, n);
    double tf = median_time(text, reps, &lam, &nn, &st);
    snprintf(text, sizeof text, simp, a0, n);
    double tsimp = median_time(text, reps, &lam, &nn, &st);
    printf("n = %4d  full %8.2f ms  simplified %8.2f ms  ratio %.2f\n", n, 1e3 * tf, 1e3 * tsimp, tf / tsimp);
  }
  return 0;
}
