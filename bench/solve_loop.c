/* bench/solve_loop.c — the cost of one solve through the C API, as impcontact.solve() makes it
 * (a fresh scene, the default scene loaded, the keys set, ic_solve, one value read, both freed),
 * for bench/python_bench.py to compare the Python call with (not a test).
 *
 *   bench/solve_loop N REPEATS SECTION.KEY=VALUE...
 *
 * Prints "median_us MIN_US MAX_US" of the per-call CPU time over REPEATS runs of N calls each
 * (after one warm-up run). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "impcontact.h"

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t); /* CPU time: the cores are shared */
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int main(int argc, char **argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: %s N REPEATS SECTION.KEY=VALUE...\n", argv[0]);
    return 2;
  }
  long n = atol(argv[1]), reps = atol(argv[2]);
  int nk = argc - 3;
  char **keys = calloc((size_t)nk + 1, sizeof *keys), **vals = calloc((size_t)nk + 1, sizeof *vals);
  if (n < 1 || reps < 1 || !keys || !vals) return 2;
  for (int i = 0; i < nk; i++) {
    keys[i] = strdup(argv[3 + i]);
    char *eq = keys[i] ? strchr(keys[i], '=') : NULL;
    if (!eq) return 2;
    *eq = '\0';
    vals[i] = eq + 1;
  }
  double *t = calloc((size_t)reps, sizeof *t), sink = 0.0;
  for (long r = -1; r < reps; r++) {
    double t0 = now();
    for (long i = 0; i < n; i++) {
      ic_scene *sc;
      ic_result *res = NULL;
      double v = 0.0;
      if (ic_scene_new(&sc) || ic_scene_load_default(sc)) return 1;
      for (int k = 0; k < nk; k++)
        if (ic_scene_set_origin(sc, keys[k], vals[k], "solve()")) {
          fprintf(stderr, "%s\n", ic_scene_message(sc));
          return 1;
        }
      if (ic_solve(sc, &res) || ic_result_get(res, "lam", &v)) return 1;
      sink += v;
      ic_result_free(res);
      ic_scene_free(sc);
    }
    if (r >= 0) t[r] = (now() - t0) / (double)n * 1e6;
  }
  qsort(t, (size_t)reps, sizeof *t, cmp);
  printf("%.3f %.3f %.3f\n", t[reps / 2], t[0], t[reps - 1]);
  return sink == 0.0;
}
