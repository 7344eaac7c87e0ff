/* bench/explicit.c — the explicit solver's speed and memory (issue #30): a steel scene with
 * `periods` undulation periods across the Hertz contact width at 64 points per period, solved
 * by ic_explicit_solve; the median wall time of `runs` solves, the unknowns (the finest
 * grid's cells) and the peak resident memory the solve added, per unknown (getrusage).
 *
 *   bench/explicit PERIODS [RUNS [JOBS]]   e.g. 200 (about 2^14 unknowns), 13300 (2^20)
 *
 * JOBS: FFTW threads per transform (ic_explicit_options.jobs; default 1).  The first run also
 * prints each level's cells and CG iterations (from the progress callback) and the process's
 * CPU time, which on a shared machine says more than the wall time.
 *
 * The window holds the contact (2.2 a_H with the explicit solution's widening) and a
 * margin: about 1.3 a_H + 2 l on each side; the peak memory is the process's, taken in a
 * fresh process before and after the first solve. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <time.h>

#include "impcontact.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static long maxrss_kb(void) {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;
}

static double cpu_s(void) {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec + (double)ru.ru_stime.tv_sec +
         1e-6 * (double)ru.ru_stime.tv_usec;
}

/* Each level's last iteration count, printed when the next level starts. */
typedef struct {
  size_t level, cells, iteration;
} levels_seen;

static void on_progress(const ic_explicit_progress *pg, void *data) {
  levels_seen *s = data;
  if (pg->level != s->level && s->level) printf(" %zu:%zu", s->cells, s->iteration);
  s->level = pg->level, s->cells = pg->cells, s->iteration = pg->iteration;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s PERIODS [RUNS]\n", argv[0]);
    return 2;
  }
  double periods = atof(argv[1]);
  int runs = argc > 2 ? atoi(argv[2]) : 5;
  if (runs < 1 || runs > 99) runs = 5;
  int jobs = argc > 3 ? atoi(argv[3]) : 1;
  ic_scene *sc;
  ic_scene_new(&sc);
  ic_scene_load_default(sc);
  /* the default steel scene's contact: 2 a = 2 * 8.0e-5 m explicitly (a_H = 7.43e-5 m) */
  double l = 2 * 8.0e-5 / periods;
  char buf[64];
  snprintf(buf, sizeof buf, "%.10g", l);
  ic_scene_set(sc, "surface.period", buf);
  snprintf(buf, sizeof buf, "%.10g", 0.1 * l); /* A/l = 0.1 as on the default scene */
  ic_scene_set(sc, "surface.amplitude", buf);
  long before = maxrss_kb();
  double t[99];
  double n = 0, a0 = 0, est = 0, spots = 0, it = 0;
  for (int r = 0; r < runs; r++) {
    ic_explicit *e = NULL;
    levels_seen seen = {0};
    ic_explicit_options opt = {jobs, r == 0 ? on_progress : NULL, &seen};
    if (r == 0) printf("levels (cells:iterations):");
    double t0 = now(), c0 = cpu_s();
    int st = ic_explicit_solve_with(sc, &opt, &e);
    t[r] = now() - t0;
    if (r == 0) printf(" %zu:%zu\nfirst run: %.3f s wall, %.3f s CPU (jobs %d)\n", seen.cells, seen.iteration, t[r],
                       cpu_s() - c0, jobs);
    if (st) {
      fprintf(stderr, "explicit: %s\n", ic_explicit_message(e));
      return 1;
    }
    ic_explicit_get(e, "grid_points", &n);
    ic_explicit_get(e, "a0", &a0);
    ic_explicit_get(e, "error_estimate.a0", &est);
    ic_explicit_get(e, "spots", &spots);
    ic_explicit_get(e, "iterations", &it);
    ic_explicit_free(e);
    if (r == 0) {
      long after = maxrss_kb();
      printf("peak RSS added by the first solve: %.1f MB, %.1f bytes per unknown\n",
             (double)(after - before) / 1024.0, (double)(after - before) * 1024.0 / n);
    }
  }
  qsort(t, (size_t)runs, sizeof *t, cmp);
  printf("periods %.0f (l = %.4g m): %.0f unknowns (2^%.2f), %.0f spots, a0 = %.8g m (estimate %.2g), "
         "%.0f CG iterations over the levels\n", periods, l, n, __builtin_log2(n), spots, a0, est, it);
  printf("time: median %.3f s of %d runs (min %.3f, max %.3f)\n", t[runs / 2], runs, t[0], t[runs - 1]);
  ic_scene_free(sc);
  return 0;
}
