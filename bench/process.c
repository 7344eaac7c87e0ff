/* bench/process.c — the whole process of a command: wall and CPU time (user + system of the
 * child and every thread it ran), median, min and max over RUNS runs after one warm-up.
 * For what a shell loop, GNU parallel or a job array of single solves pays per solve:
 * the dynamic loader, the libraries' constructors, the solve and the exit.
 *
 *   bench/process RUNS LABEL COMMAND [ARG...]
 *
 * Prints "# process LABEL: wall median M ms (min, max), cpu median C ms (min, max), RUNS
 * runs"; the command's output goes to /dev/null. */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE 1 /* wait4 */
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* one run: wall and CPU seconds; -1 when it could not run or failed */
static int run(char **argv, double *wall, double *cpu) {
  double t0 = now();
  pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    int null = open("/dev/null", O_RDWR);
    if (null >= 0) dup2(null, 0), dup2(null, 1), dup2(null, 2);
    execvp(argv[0], argv);
    _exit(127);
  }
  int status;
  struct rusage u;
  if (wait4(pid, &status, 0, &u) != pid) return -1;
  *wall = now() - t0;
  *cpu = (double)u.ru_utime.tv_sec + 1e-6 * (double)u.ru_utime.tv_usec + (double)u.ru_stime.tv_sec +
         1e-6 * (double)u.ru_stime.tv_usec;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : -1;
}

int main(int argc, char **argv) {
  if (argc < 4 || atoi(argv[1]) < 1) {
    fprintf(stderr, "usage: %s RUNS LABEL COMMAND [ARG...]\n", argv[0]);
    return 2;
  }
  int n = atoi(argv[1]);
  double *w = malloc((size_t)n * sizeof *w), *c = malloc((size_t)n * sizeof *c), ww, cc;
  if (!w || !c) return 1;
  if (run(argv + 3, &ww, &cc) != 0) { /* the warm-up: the page cache, and a check */
    fprintf(stderr, "%s: %s failed\n", argv[0], argv[3]);
    return 1;
  }
  for (int i = 0; i < n; i++)
    if (run(argv + 3, &w[i], &c[i]) != 0) return 1;
  qsort(w, (size_t)n, sizeof *w, cmp);
  qsort(c, (size_t)n, sizeof *c, cmp);
  printf("# process %s: wall median %.1f ms (%.1f, %.1f), cpu median %.1f ms (%.1f, %.1f), %d runs\n", argv[2],
         1e3 * w[n / 2], 1e3 * w[0], 1e3 * w[n - 1], 1e3 * c[n / 2], 1e3 * c[0], 1e3 * c[n - 1], n);
  free(w), free(c);
  return 0;
}
