/* src/util/util.c — small helpers shared by the pipeline stages (strings, files, clocks). */
#include "config.h"

#include <errno.h>
#include <sched.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <threads.h>
#include <time.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "impcontact.h"
#include "util/util.h"

char *ic_strdup(const char *s) {
  size_t n = strlen(s) + 1;
  char *d = malloc(n);
  if (d) memcpy(d, s, n);
  return d;
}

char *ic_dirname(const char *path) {
  const char *slash = strrchr(path, '/');
  if (!slash) return ic_strdup(".");
  if (slash == path) return ic_strdup("/");
  size_t n = (size_t)(slash - path);
  char *d = malloc(n + 1);
  if (!d) return NULL;
  memcpy(d, path, n);
  d[n] = '\0';
  return d;
}

char *ic_path_join(const char *dir, const char *path) {
  if (path[0] == '/' || !dir || !*dir) return ic_strdup(path);
  size_t n = strlen(dir) + strlen(path) + 2;
  char *d = malloc(n);
  if (d) snprintf(d, n, "%s/%s", dir, path);
  return d;
}

int ic_read_whole_file(const char *path, char **buf, size_t *len, size_t max, char *msg,
                       size_t msglen) {
  int is_stdin = strcmp(path, "-") == 0;
  FILE *f = is_stdin ? stdin : fopen(path, "rb");
  *buf = NULL;
  *len = 0;
  if (!f) {
    snprintf(msg, msglen, "%s: cannot open: %s", path, strerror(errno));
    return IC_EIO;
  }
  if (!is_stdin) {
    struct stat st;
    if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
      snprintf(msg, msglen, "%s: is a directory (expected a file)", path);
      fclose(f);
      return IC_EIO;
    }
  }
  size_t cap = 4096, n = 0;
  char *b = malloc(cap + 1);
  if (!b) {
    if (!is_stdin) fclose(f);
    return IC_ENOMEM;
  }
  for (;;) {
    if (n == cap) {
      if (cap > max) { /* one byte beyond max was read: the file is larger */
        snprintf(msg, msglen, "%s: file larger than %zu bytes", path, max);
        free(b);
        if (!is_stdin) fclose(f);
        return IC_EINVAL;
      }
      cap = cap * 2 > max ? max + 1 : cap * 2;
      char *nb = realloc(b, cap + 1);
      if (!nb) {
        free(b);
        if (!is_stdin) fclose(f);
        return IC_ENOMEM;
      }
      b = nb;
    }
    size_t got = fread(b + n, 1, cap - n, f);
    n += got;
    if (got == 0) break;
  }
  int err = ferror(f);
  if (!is_stdin) fclose(f);
  if (err) {
    snprintf(msg, msglen, "%s: read error", path);
    free(b);
    return IC_EIO;
  }
  b[n] = '\0';
  *buf = b;
  *len = n;
  return IC_OK;
}

double ic_tol_passing(double estimate) {
  if (!(estimate > 0) || !isfinite(estimate)) return NAN;
  double d = pow(10.0, floor(log10(estimate)));
  static const double steps[] = {1.0, 2.0, 5.0, 10.0};
  for (size_t i = 0; i < 4; i++)
    if (steps[i] * d >= estimate * (1.0 - 1e-12)) return steps[i] * d;
  return 10.0 * d;
}

double ic_clock(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

char *ic_format_double(char *buf, size_t len, double v) {
  for (int prec = 15; prec <= 17; prec++) {
    snprintf(buf, len, "%.*g", prec, v);
    if (prec == 17 || !isfinite(v) || strtod(buf, NULL) == v) break;
  }
  return buf;
}

void ic_json_string(FILE *f, const char *s) {
  fputc('"', f);
  for (; *s; s++) {
    unsigned char c = (unsigned char)*s;
    if (c == '"' || c == '\\')
      fprintf(f, "\\%c", c);
    else if (c < 0x20)
      fprintf(f, "\\u%04x", c);
    else
      fputc(c, f);
  }
  fputc('"', f);
}

/* GSL's error handler is one process-global pointer: switch it off once, not on every call
 * (an unsynchronised write that races with the solves of other threads).  Library errors
 * then come back as codes, never abort(). */
static once_flag gsl_once = ONCE_FLAG_INIT;
static void gsl_off(void) { gsl_set_error_handler_off(); }
void ic_gsl_quiet(void) { call_once(&gsl_once, gsl_off); }

void ic_warning_add(char **list, size_t *n, size_t cap, const char *text) {
  if (*n >= cap) return;
  char *w = ic_strdup(text);
  if (w) list[(*n)++] = w;
}

/* The cores this process may run on: its affinity mask (what taskset, a Slurm or cgroup
 * cpuset leaves it), not the machine's online count, which on a 64-core node running a
 * 4-core job would start 64 solve threads on 4 cores. */
long ic_available_cores(void) {
#ifdef CPU_COUNT
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) return CPU_COUNT(&set);
#endif
  long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n < 1 ? 1 : n;
}
