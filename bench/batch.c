/* bench/batch.c — batch-mode throughput (not a test): impcontact --batch on generated studies,
 * lines per second per thread for --jobs 1 and 2, their ratio, and the peak memory (maximum
 * resident set size of the process, from wait4) for 10,000 against 100,000 lines.
 *
 *   bench/batch IMPCONTACT STUDY_GENERATOR [LINES]     (make bench; LINES default 100000)
 *
 * Studies (examples/batch-study.sh, seeded): LINES nondimensional lines, alpha0 in [0.05, 2]
 * and beta0 in [0.5, 5] with solver.tol = 1e-8; LINES / 10 physical full-problem lines of the
 * default scene, load.P in [1e4, 3e5] N/m and surface.amplitude in [0.5, 1.5] um.
 * Targets: >= 2000 lines/s per thread, --jobs 2 >= 1.8x --jobs 1 (on two idle cores).  On a
 * shared machine the wall-clock ratio shows the cores other processes leave free; the CPU-time
 * figures (lines per CPU-second of the process) show what idle cores would give.
 */
#define _GNU_SOURCE
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

typedef struct {
  double wall, cpu;
  long maxrss_kb;
  int status;
} run_info;

/* One impcontact run, input from a file, output thrown away. */
static run_info run(const char *prog, const char *study, const char *jobs, int nondim) {
  run_info ri = {0};
  double t0 = now();
  pid_t pid = fork();
  if (pid == 0) {
    int in = open(study, O_RDONLY), out = open("/dev/null", O_WRONLY);
    if (in < 0 || out < 0) _exit(127);
    dup2(in, 0), dup2(out, 1);
    if (nondim)
      execl(prog, prog, "-q", "-s", "solver.tol=1e-8", "--batch", "-", "--jobs", jobs, (char *)NULL);
    else
      execl(prog, prog, "-q", "--batch", "-", "--jobs", jobs, (char *)NULL);
    _exit(127);
  }
  int st = 0;
  struct rusage ru;
  if (pid < 0 || wait4(pid, &st, 0, &ru) < 0) {
    ri.status = -1;
    return ri;
  }
  ri.wall = now() - t0;
  ri.cpu = (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec + (double)ru.ru_stime.tv_sec +
           1e-6 * (double)ru.ru_stime.tv_usec;
  ri.maxrss_kb = ru.ru_maxrss;
  ri.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return ri;
}

static int generate(const char *gen, const char *path, long lines, int seed, const char *keys) {
  char cmd[8192];
  snprintf(cmd, sizeof cmd, "sh '%s' %ld %d %s > '%s'", gen, lines, seed, keys, path);
  return system(cmd);
}

static void report(const char *what, long lines, const run_info *r, int threads) {
  printf("%-40s %7ld lines  %7.2f s  %7.0f lines/s  %7.0f lines/s/thread  cpu %6.2f s  max RSS %6ld KB%s\n",
         what, lines, r->wall, (double)lines / r->wall, (double)lines / r->wall / threads, r->cpu,
         r->maxrss_kb, r->status ? "  (FAILED)" : "");
  fflush(stdout);
}

int main(int argc, char **argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: %s IMPCONTACT STUDY_GENERATOR [LINES]\n", argv[0]);
    return 2;
  }
  const char *prog = argv[1], *gen = argv[2];
  long lines = argc > 3 ? atol(argv[3]) : 100000;
  if (lines < 100) lines = 100;
  char dir[] = "/tmp/impcontact-bench-XXXXXX";
  if (!mkdtemp(dir)) return 1;
  char nd[512], nd10[512], ph[512];
  snprintf(nd, sizeof nd, "%s/nondim.jsonl", dir);
  snprintf(nd10, sizeof nd10, "%s/nondim-small.jsonl", dir);
  snprintf(ph, sizeof ph, "%s/physical.jsonl", dir);
  const char *ndkeys = "model.alpha0=0.05:2 model.beta0=0.5:5";
  const char *phkeys = "load.P=1e4:3e5 surface.amplitude=5e-7:1.5e-6";
  if (generate(gen, nd, lines, 1, ndkeys) || generate(gen, nd10, lines / 10, 1, ndkeys) ||
      generate(gen, ph, lines / 10, 2, phkeys)) {
    fprintf(stderr, "bench/batch: cannot write the studies with %s\n", gen);
    return 1;
  }
  long cores = sysconf(_SC_NPROCESSORS_ONLN);
  double load[3] = {0};
  if (getloadavg(load, 3) < 1) load[0] = -1;
  printf("# impcontact --batch throughput: %ld cores online, load average %.2f before the runs\n", cores, load[0]);
  printf("# (a shared machine disturbs the --jobs 2 ratio: compare cpu, the CPU time of the process)\n");

  run_info s = run(prog, nd10, "1", 1);
  report("nondimensional, --jobs 1 (memory check)", lines / 10, &s, 1);
  run_info a = run(prog, nd, "1", 1);
  report("nondimensional, --jobs 1", lines, &a, 1);
  run_info s2 = run(prog, nd10, "2", 1);
  report("nondimensional, --jobs 2 (memory check)", lines / 10, &s2, 2);
  run_info b = run(prog, nd, "2", 1);
  report("nondimensional, --jobs 2", lines, &b, 2);
  printf("# nondimensional: --jobs 2 / --jobs 1 = %.2fx (target >= 1.8x); per thread %.0f lines/s at "
         "--jobs 1 (target >= 2000); max RSS %ld KB for %ld lines, %ld KB for %ld lines (--jobs 1), "
         "%ld and %ld KB (--jobs 2)\n",
         a.wall / b.wall, (double)lines / a.wall, s.maxrss_kb, lines / 10, a.maxrss_kb, lines,
         s2.maxrss_kb, b.maxrss_kb);
  printf("# nondimensional by CPU time (what idle cores would give): %.0f lines per CPU-second at --jobs 1, "
         "%.0f per thread at --jobs 2, ratio 2 x %.2f = %.2fx\n",
         (double)lines / a.cpu, (double)lines / b.cpu, a.cpu / b.cpu, 2 * a.cpu / b.cpu);
  run_info c = run(prog, ph, "1", 0);
  report("physical full problem, --jobs 1", lines / 10, &c, 1);
  run_info d = run(prog, ph, "2", 0);
  report("physical full problem, --jobs 2", lines / 10, &d, 2);
  printf("# physical: --jobs 2 / --jobs 1 = %.2fx (target >= 1.8x); per thread %.0f lines/s at --jobs 1 "
         "(target >= 2000)\n",
         c.wall / d.wall, (double)(lines / 10) / c.wall);
  printf("# physical by CPU time: %.0f lines per CPU-second at --jobs 1, %.0f per thread at --jobs 2, "
         "ratio 2 x %.2f = %.2fx\n",
         (double)(lines / 10) / c.cpu, (double)(lines / 10) / d.cpu, c.cpu / d.cpu, 2 * c.cpu / d.cpu);
  unlink(nd), unlink(nd10), unlink(ph), rmdir(dir);
  return a.status || b.status || c.status || d.status || s.status || s2.status;
}
