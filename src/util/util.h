/* src/util/util.h — small helpers shared by the pipeline stages (strings, files, clocks). */
#ifndef IC_UTIL_H
#define IC_UTIL_H

#include <stddef.h>
#include <stdio.h>

char *ic_strdup(const char *s);
/* Directory part of path ("." if none); malloc'd. */
char *ic_dirname(const char *path);
/* Join dir and a relative path (absolute paths are returned as they are); malloc'd. */
char *ic_path_join(const char *dir, const char *path);
/* Read a whole file ("-" is stdin) of at most max bytes; NUL-terminated buffer. */
int ic_read_whole_file(const char *path, char **buf, size_t *len, size_t max, char *msg,
                       size_t msglen);
/* Monotonic clock in seconds. */
double ic_clock(void);
/* The tolerance a refusal can offer: the smallest of 1, 2, 5 times a power of ten at or
 * above the estimate reached (2e-05 for 1.94e-05); NAN for an estimate that is not finite. */
double ic_tol_passing(double estimate);
/* The shortest of %.15g, %.16g, %.17g that reads back as the same double (0.05, not
 * 0.050000000000000003); "nan"/"inf" as printf writes them.  Returns buf. */
char *ic_format_double(char *buf, size_t len, double v);
/* s as a JSON string, quotes included: '"' and '\\' escaped, control characters as \\u00XX.
 * The one escaper of every JSON writer (reports, sweeps, batch lines). */
void ic_json_string(FILE *f, const char *s);
/* Append a copy of text to list (of *n, at most cap; beyond, and out of memory, dropped). */
void ic_warning_add(char **list, size_t *n, size_t cap, const char *text);
/* Switch GSL's abort-on-error handler off, once per process (thread-safe). */
void ic_gsl_quiet(void);

/* The cores the calling thread may run on (its affinity mask), what jobs = 0 takes. */
long ic_available_cores(void);

#endif
