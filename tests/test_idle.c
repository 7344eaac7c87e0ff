/* tests/test_idle.c — after a solve nothing keeps running, and the BLAS's thread count is the
 * program's again.  Linked against the shared library, as a program of a user's would be; it
 * sets nothing itself, so the library's default (one BLAS thread per solve) is what is tested.
 *
 * UMFPACK's BLAS (libblas.so.3: OpenBLAS once PETSc's or hypre's packages are installed, as
 * libsundials-dev does on Debian) wakes its worker pool for a large front, and the workers
 * then spin before they sleep.  The check: the CPU time the whole process (every thread)
 * spends while the main thread sleeps half a second after the solves is under 5 ms.  With the
 * reference BLAS this holds trivially; with OpenBLAS it is what ic_set_blas_threads is for
 * (the diagnostic line shows the same sleep after a solve with the BLAS's own count).
 * TAP output. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <sys/resource.h>
#include <time.h>

#include "solve.h"
#include "tap.h"

static double cpu_seconds(void) {
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return (double)u.ru_utime.tv_sec + 1e-6 * (double)u.ru_utime.tv_usec + (double)u.ru_stime.tv_sec +
         1e-6 * (double)u.ru_stime.tv_usec;
}

/* CPU seconds of the process during a sleep of s seconds */
static double cpu_while_sleeping(double s) {
  struct timespec ts = {(time_t)s, (long)((s - (double)(time_t)s) * 1e9)};
  double c0 = cpu_seconds();
  while (nanosleep(&ts, &ts) != 0) {}
  return cpu_seconds() - c0;
}

/* The default physical scene (full problem, KINSOL), the stiff cell (mapped scheme, K = 64),
 * and the paper's scheme at n = 511: a front of 512, which a threaded BLAS splits. */
static const char *const stiff[] = {"model.alpha0", "1", "model.beta0", "1e5", "solver.tol", "1e-8", NULL};
static const char *const paper[] = {"model.alpha0", "0.5", "model.beta0", "2", "solver.method", "paper",
                                    "solver.n", "511", NULL};

static int solve_all(void) {
  const char *const *sets[] = {NULL, stiff, paper};
  int failed = 0;
  for (size_t i = 0; i < 3; i++) {
    ic_result *r = NULL;
    const char *const *lists[] = {sets[i]};
    int st = i == 0 ? test_solve_default(NULL, &r) : test_solve(0, lists, 1, &r);
    failed += st != IC_OK;
    ic_result_free(r);
  }
  return failed;
}

int main(void) {
  int before, after;
  const char *name = ic_blas_name(&before);
  printf("# BLAS under UMFPACK: %s, %d thread(s) for the program\n", name, before);

  tap_ok(solve_all() == 0, "the default scene, the stiff cell (1, 1e5) and the paper's scheme at n = 511 solve");
  double spent = cpu_while_sleeping(0.5);
  tap_ok(spent < 5e-3, "after the solves, half a second of sleep costs %.2f ms of CPU (< 5 ms: nothing spins)",
         1e3 * spent);
  ic_blas_name(&after);
  tap_ok(after == before, "the BLAS's thread count is the program's again (%d, was %d)", after, before);

  tap_ok(ic_set_blas_threads(-1) == -1, "ic_set_blas_threads(-1) is refused");
  tap_ok(ic_set_blas_threads(0) == 1, "one BLAS thread per solve is the default");
  /* the same with the BLAS's own count: what the default prevents (no assertion: it depends on
   * the BLAS and the machine) */
  solve_all();
  printf("# with the BLAS's own count (ic_set_blas_threads(0)): %.2f ms of CPU in the same sleep\n",
         1e3 * cpu_while_sleeping(0.5));
  tap_ok(ic_set_blas_threads(1) == 0, "ic_set_blas_threads returns the previous count");
  return tap_done();
}
