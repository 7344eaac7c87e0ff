/* bench/bench.c — benchmarks (not tests): the first solve of the process, the stress
 * matrix of issue 16 under the default method (scheme, n, estimate, true error, warm
 * time, page faults per solve) beside the method auto chose before the mapped scheme,
 * time to tolerance per method over the (alpha0, beta0) grid of the accuracy issue, and
 * the full problem's solve time against one simplified solve at the same n.  Medians of
 * repeated in-process runs.
 *
 *   bench/bench [repeats]        (make bench)
 *   bench/bench --first          the first solve only (make bench runs it in 11 fresh processes)
 *   bench/bench --full [repeats] (only the full problem against the simplified solve)
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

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
    if (st == IC_OK) st = ic_scene_set(sc, "output.flat_layer", "no"); /* the solve alone */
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

static double ic_clock_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static long minor_faults(void) {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_minflt;
}

/* One solve: its status, lam, estimate of lam, n, time; scheme in last_method. */
static int solve_once(const char *text, double *lam, double *est, double *n, double *t) {
  ic_scene *sc;
  ic_result *r = NULL;
  ic_scene_new(&sc);
  int st = ic_scene_read_string(sc, text, "<bench>");
  if (st == IC_OK) st = ic_scene_set(sc, "output.flat_layer", "no"); /* the solve alone */
  if (st == IC_OK) st = ic_solve(sc, &r);
  ic_scene_free(sc);
  if (!st) {
    ic_result_get(r, "lam", lam);
    ic_result_get(r, "error_estimate.lam", est);
    ic_result_get(r, "n", n);
    ic_result_get(r, "time_s", t);
    snprintf(last_method, sizeof last_method, "%s", ic_result_method(r));
  }
  ic_result_free(r);
  return st;
}

/* The stress matrix of issue 16 at one tolerance: the default method (medians of reps
 * solves; page faults per solve from getrusage) against the reference (the mapped
 * scheme at n = 128, within 1.7e-12 of the spectral scheme at n = 1536/2048 extrapolated
 * on the stiff cells of tests/test_mapped.c), and beside it the method auto chose before
 * the mapped scheme (enriched within alpha0 >= 0.01, beta0 <= 10, else spectral; one
 * solve).  Returns the largest warm time; counts cells that failed or were dishonest. */
/* IC_BENCH_QUICK=1 (make bench BENCH_QUICK=1): the stress matrix without its "before" column, the
 * old auto's solves of up to n = 2048 that take most of the run (for comparing releases) */
static int quick;

static double stress_matrix(double tol, int reps, double beta_max, int *failed, int *dishonest) {
  static const double as[] = {1e-4, 1e-3, 1e-2, 0.1, 1, 10, 100, 1000}, bs[] = {0, 1e-3, 1, 1e2, 1e4, 1e5};
  char text[512];
  double worst = 0.0, ratios[64];
  size_t nratio = 0;
  printf("# stress matrix, tol %g: default method (median of %d) | before (auto without mapped, 1 solve)\n", tol, reps);
  printf("%-7s %-6s | %-11s %4s %9s %9s %9s %7s | %-8s %5s %9s %9s\n", "alpha0", "beta0", "scheme", "n",
         "estimate", "error", "warm ms", "faults", "scheme", "n", "error", "ms");
  for (size_t i = 0; i < 8; i++)
    for (size_t j = 0; j < 6; j++) {
      double a = as[i], b = bs[j], ref = 1.0, lam = NAN, est = NAN, n = 0, t = NAN, tt[64], x, y;
      if (b > beta_max) continue;
      if (b > 0) {
        snprintf(text, sizeof text, "[model]\nalpha0=%g\nbeta0=%g\n[solver]\nmethod=mapped\nn=128\n", a, b);
        if (solve_once(text, &ref, &x, &y, &t)) ref = NAN;
      }
      snprintf(text, sizeof text, "[model]\nalpha0=%g\nbeta0=%g\n[solver]\ntol=%g\n", a, b, tol);
      int st = solve_once(text, &lam, &est, &n, &t); /* warm-up */
      long f0 = minor_faults();
      for (int r = 0; r < reps && !st; r++) st = solve_once(text, &lam, &est, &n, &tt[r]);
      double faults = (double)(minor_faults() - f0) / reps;
      char scheme[32];
      snprintf(scheme, sizeof scheme, "%s", last_method);
      double err = fabs(lam - ref) / fabs(ref);
      if (st) {
        (*failed)++;
        printf("%-7g %-6g | failed (status %d)\n", a, b, st);
        continue;
      }
      qsort(tt, (size_t)reps, sizeof *tt, cmp);
      double warm = tt[reps / 2];
      if (warm > worst) worst = warm;
      if (est < err - 2e-12) (*dishonest)++;
      if (err > 1e-13 && nratio < 64) ratios[nratio++] = est / err; /* above rounding */
      printf("%-7g %-6g | %-11s %4.0f %9.2e %9.2e %9.3f %7.1f |", a, b, scheme, n, est, err, 1e3 * warm, faults);
      int enriched = a >= 0.01 && b <= 10;
      if (quick)
        printf(" (not run: BENCH_QUICK)\n");
      else if (b == 0 || (enriched && !strcmp(scheme, "enriched")))
        printf(" (same)\n");
      else {
        /* the old auto: enriched in its range, spectral beyond it or where enriched fails */
        double lb, eb, nb, tb, t_first = 0.0;
        int sb = 1;
        if (enriched) {
          snprintf(text, sizeof text, "[model]\nalpha0=%g\nbeta0=%g\n[solver]\nmethod=enriched\ntol=%g\n", a, b, tol);
          double t0 = ic_clock_s();
          sb = solve_once(text, &lb, &eb, &nb, &tb);
          t_first = sb ? ic_clock_s() - t0 : 0.0;
        }
        if (sb) {
          snprintf(text, sizeof text, "[model]\nalpha0=%g\nbeta0=%g\n[solver]\nmethod=spectral\ntol=%g\n", a, b, tol);
          sb = solve_once(text, &lb, &eb, &nb, &tb);
          tb += t_first;
        }
        if (sb) printf(" failed\n");
        else printf(" %-8s %5.0f %9.2e %9.3f\n", last_method, nb, fabs(lb - ref) / fabs(ref), 1e3 * tb);
      }
      fflush(stdout);
    }
  if (nratio) {
    qsort(ratios, nratio, sizeof *ratios, cmp);
    printf("# tol %g: estimate/error over the %zu cells with error > 1e-13: min %.2f, median %.1f, max %.0f\n", tol,
           nratio, ratios[0], ratios[nratio / 2], ratios[nratio - 1]);
  }
  return worst;
}

/* Full problem against one simplified solve at the same n (default scene): issue 16's
 * target is a ratio of at most 2. */
static void full_table(int reps) {
  char text[512], stext[512];
  const char *full = "[material]\nE=210e9\nnu=0.3\n[punch]\nR=0.01\n[load]\nP=1e5\n[surface]\nprofile=sine\n"
                     "amplitude=1e-6\nperiod=1e-5\nH=1e-4\n[solver]\nn=%d\n";
  const char *simp = "[material]\nE=210e9\nnu=0.3\n[punch]\nR=0.01\n[load]\na0=%.17g\n[surface]\nprofile=sine\n"
                     "amplitude=1e-6\nperiod=1e-5\nH=1e-4\n[solver]\nn=%d\n";
  printf("# full problem (default scene) against one simplified solve at the same n, medians of %d\n"
         "# (the two alternate, after one warm-up solve of each); page faults per solve (getrusage) of each\n",
         reps);
  printf("# (a fixed n under auto: the enriched scheme for n <= 47, the mapped one beyond)\n");
  static const int fulln[] = {23, 31, 47, 64, 128, 256};
  for (size_t q = 0; q < sizeof fulln / sizeof *fulln; q++) {
    int n = fulln[q];
    double lam, nn, a0 = 9.0303e-05, tf[64], ts[64];
    long ff = 0, fs = 0;
    int st;
    snprintf(text, sizeof text, full, n);
    snprintf(stext, sizeof stext, simp, a0, n);
    /* Warm-up first: the table's first row would otherwise time the process's first full
     * solves (fresh pages) against warm simplified ones.  Then the two alternate, so that
     * both meet the same state of the heap (glibc moves its mmap threshold as large blocks
     * are freed, which changed the simplified solve's page faults and time at n = 128 by a
     * third, depending on what ran before). */
    median_time(text, 1, &lam, &nn, &st);
    median_time(stext, 1, &lam, &nn, &st);
    for (int i = 0; i < reps; i++) {
      long f0 = minor_faults();
      tf[i] = median_time(text, 1, &lam, &nn, &st);
      long f1 = minor_faults();
      ts[i] = median_time(stext, 1, &lam, &nn, &st);
      ff += f1 - f0, fs += minor_faults() - f1;
    }
    qsort(tf, (size_t)reps, sizeof *tf, cmp);
    qsort(ts, (size_t)reps, sizeof *ts, cmp);
    printf("n = %4d  full %8.2f ms  simplified %8.2f ms  ratio %.2f  page faults per solve %.1f, %.1f\n", n,
           1e3 * tf[reps / 2], 1e3 * ts[reps / 2], tf[reps / 2] / ts[reps / 2], (double)ff / reps,
           (double)fs / reps);
  }
  /* The default scene as a user runs it (auto, tol 1e-8), against the simplified problem at
   * the a0 it finds, also to tolerance, alternating as above. */
  {
    const char *fd = "[material]\nE=210e9\nnu=0.3\n[punch]\nR=0.01\n[load]\nP=1e5\n[surface]\nprofile=sine\n"
                     "amplitude=1e-6\nperiod=1e-5\nH=1e-4\n";
    const char *sd = "[material]\nE=210e9\nnu=0.3\n[punch]\nR=0.01\n[load]\na0=%.17g\n[surface]\nprofile=sine\n"
                     "amplitude=1e-6\nperiod=1e-5\nH=1e-4\n";
    ic_scene *sc;
    ic_result *r = NULL;
    double a0 = NAN, lam, nf = NAN, ns = NAN, tf[64], ts[64];
    int st;
    ic_scene_new(&sc);
    if (ic_scene_read_string(sc, fd, "<bench>") == IC_OK && ic_scene_set(sc, "output.flat_layer", "no") == IC_OK &&
        ic_solve(sc, &r) == IC_OK)
      ic_result_get(r, "a0", &a0);
    ic_result_free(r);
    ic_scene_free(sc);
    snprintf(stext, sizeof stext, sd, a0);
    median_time(stext, 1, &lam, &ns, &st);
    for (int i = 0; i < reps; i++) {
      tf[i] = median_time(fd, 1, &lam, &nf, &st);
      ts[i] = median_time(stext, 1, &lam, &ns, &st);
    }
    qsort(tf, (size_t)reps, sizeof *tf, cmp);
    qsort(ts, (size_t)reps, sizeof *ts, cmp);
    printf("default tol (auto, %s): full %.3f ms (n = %.0f)  simplified %.3f ms (n = %.0f)  ratio %.2f\n",
           last_method, 1e3 * tf[reps / 2], nf, 1e3 * ts[reps / 2], ns, tf[reps / 2] / ts[reps / 2]);
  }
}

/* --cells: three warm figures, medians of 51 solves after 5, for comparing two builds or two
 * releases by alternating runs of each (README, "Run times by release"): the published cell
 * (0.5, 2) at tol 1e-10, the stiff cell (1, 1e5) at 1e-8 (mapped, K = 64: the largest blocks
 * the default reaches) and the default physical scene (the full problem, KINSOL). */
static int cells(void) {
  static const char *const texts[] = {"[model]\nalpha0=0.5\nbeta0=2\n[solver]\ntol=1e-10\n",
                                      "[model]\nalpha0=1\nbeta0=1e5\n[solver]\ntol=1e-8\n", NULL};
  static const char *const names[] = {"(0.5, 2), tol 1e-10", "(1, 1e5), tol 1e-8", "the default physical scene"};
  for (size_t c = 0; c < 3; c++) {
    double t[51];
    for (int r = -5; r < 51; r++) {
      ic_scene *sc;
      ic_result *res = NULL;
      double dt = NAN;
      if (ic_scene_new(&sc)) return 1;
      int st = texts[c] ? ic_scene_read_string(sc, texts[c], "<bench>") : ic_scene_load_default(sc);
      if (!st) st = ic_scene_set(sc, "output.flat_layer", "no"); /* the solve alone */
      if (!st) st = ic_solve(sc, &res);
      if (!st) ic_result_get(res, "time_s", &dt);
      ic_result_free(res);
      ic_scene_free(sc);
      if (st) return 1;
      if (r >= 0) t[r] = dt;
    }
    qsort(t, 51, sizeof *t, cmp);
    printf("# warm %s: median %.3f ms (51 solves)\n", names[c], 1e3 * t[25]);
  }
  return 0;
}

int main(int argc, char **argv) {
  if (argc > 1 && !strcmp(argv[1], "--cells")) return cells();
  quick = getenv("IC_BENCH_QUICK") && *getenv("IC_BENCH_QUICK") == '1';
  int only_full = argc > 1 && !strcmp(argv[1], "--full");
  int only_first = argc > 1 && !strcmp(argv[1], "--first"); /* make bench: in fresh processes */
  if (only_full || only_first) argc--, argv++;
  int reps = argc > 1 ? atoi(argv[1]) : 5;
  if (reps < 1 || reps > 64) reps = 5;
  if (only_full) {
    full_table(reps);
    return 0;
  }
  {
    /* before anything else: the first solve of the process (fresh pages, empty caches) */
    double lam, est, n, t, t2;
    const char *nd = "[model]\nalpha0=0.5\nbeta0=2\n[solver]\ntol=1e-10\n";
    /* page faults from getrusage around each solve: in a fresh process every first touch
     * of a heap or library page is one, and they are most of the first solve's extra time */
    long f0 = minor_faults();
    solve_once(nd, &lam, &est, &n, &t);
    long f1 = minor_faults();
    solve_once(nd, &lam, &est, &n, &t2);
    long f2 = minor_faults();
    printf("# first solve in this process (alpha0 = 0.5, beta0 = 2, tol 1e-10, %s, n = %g): %.3f ms, "
           "%ld page faults; the second: %.3f ms, %ld page faults\n", last_method, n, 1e3 * t, f1 - f0,
           1e3 * t2, f2 - f1);
    if (only_first) return 0;
  }
  {
    int failed = 0, dishonest = 0;
    double w8 = stress_matrix(1e-8, reps, INFINITY, &failed, &dishonest);
    double w10 = stress_matrix(1e-10, reps, INFINITY, &failed, &dishonest);
    double w12 = stress_matrix(1e-12, reps, 1e2, &failed, &dishonest);
    printf("# stress matrix: largest warm time %.3f ms (tol 1e-8), %.3f ms (1e-10), %.3f ms (1e-12, beta0 <= "
           "1e2); %d failed, %d with estimate below the error\n", 1e3 * w8, 1e3 * w10, 1e3 * w12, failed,
           dishonest);
  }
  const double alphas[] = {0.05, 0.1, 0.25, 0.5, 1, 2}, betas[] = {0.5, 1, 2, 5};
  const double tols[] = {1e-6, 1e-8, 1e-10};
  char text[512];
  printf("# time to tolerance (median of %d in-process runs; paper: 1 run, tol 1e-6 only)\n", reps);
  printf("# default method (auto, by predicted cost at each tol): e = enriched, m = mapped, s = spectral\n");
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

  full_table(reps);
  /* The asymmetric contact (src/problem/asymmetric.c): the tilted default cylinder to tolerance,
   * against the centred one (the same answer shifted by R tilt), and the moment-loaded flat. */
  const char *tilted = "[material]\nE=210e9\nnu=0.3\n[punch]\nR=0.01\ntilt=%g\n[load]\nP=1e5\n[surface]\n"
                       "profile=sine\namplitude=1e-6\nperiod=1e-5\nH=1e-4\n[solver]\ntol=%g\n";
  const char *centred = "[material]\nE=210e9\nnu=0.3\n[punch]\nR=0.01\n[load]\nP=1e5\n[surface]\n"
                        "profile=sine\namplitude=1e-6\nperiod=1e-5\nH=1e-4\n[solver]\ntol=%g\n";
  printf("# asymmetric contact: tilted default cylinder (tilt 0.002) against the centred one, medians of %d\n", reps);
  static const double atols[] = {1e-4, 1e-6, 1e-8};
  for (size_t q = 0; q < sizeof atols / sizeof *atols; q++) {
    double lam, na, nc;
    int st;
    snprintf(text, sizeof text, tilted, 0.002, atols[q]);
    double ta = median_time(text, reps, &lam, &na, &st);
    snprintf(text, sizeof text, centred, atols[q]);
    double tc = median_time(text, reps, &lam, &nc, &st);
    printf("tol %-6g tilted %8.2f ms (n = %3.0f)  centred %8.2f ms (n = %3.0f, %s)  ratio %.0f\n", atols[q], 1e3 * ta, na,
           1e3 * tc, nc, last_method, ta / tc);
  }
  {
    double lam, na;
    int st;
    const char *flat = "[material]\nE=210e9\nnu=0.3\n[punch]\nprofile=flat\nflat_halfwidth=5e-5\nR=0.01\n"
                       "[load]\nP=1e5\nM=5\n[surface]\nprofile=sine\namplitude=1e-6\nperiod=1e-5\nH=1e-4\n"
                       "[solver]\ntol=1e-4\n";
    double tf = median_time(flat, reps, &lam, &na, &st);
    printf("moment-loaded flat (examples/moment-flat.scene, tol 1e-4): %8.2f ms (n = %3.0f)\n", 1e3 * tf, na);
  }
  return 0;
}
