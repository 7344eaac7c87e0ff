/* src/cli/progress.c — progress on standard error for the command-line tool.
 * The library is not involved beyond the sweep's progress callback. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>
#include <time.h>

#include "cli/cli.h"
#include "cli/progress.h"

void show_progress(size_t done, size_t total, void *data) {
  (void)data;
  int width = 40, filled = (int)((double)width * (double)done / (double)total);
  fprintf(stderr, "\r%s: [%.*s%*s] %zu/%zu", prog, filled, "########################################",
          width - filled, "", done, total);
  if (done == total) fputc('\n', stderr);
  fflush(stderr);
}

static double since(const struct timespec *t0) {
  struct timespec t;
  timespec_get(&t, TIME_UTC);
  return (double)(t.tv_sec - t0->tv_sec) + 1e-9 * (double)(t.tv_nsec - t0->tv_nsec);
}

static int watch_main(void *arg) {
  watch *w = arg;
  struct timespec t0;
  timespec_get(&t0, TIME_UTC);
  int shown = 0;
  double next = w->delay;
  mtx_lock(&w->m);
  while (!w->done) {
    double whole = floor(next);
    struct timespec until = t0;
    until.tv_sec += (time_t)whole;
    until.tv_nsec += (long)((next - whole) * 1e9);
    if (until.tv_nsec >= 1000000000L) until.tv_sec++, until.tv_nsec -= 1000000000L;
    if (cnd_timedwait(&w->c, &w->m, &until) != thrd_timedout || w->done) continue;
    double t = since(&t0);
    int len = fprintf(stderr, "\r%s: solving %s%s ... %.1f s", prog, w->what, w->detail, t);
    if (len < shown) fprintf(stderr, "%*s", shown - len, ""); /* a shorter line than the last */
    if (len > shown) shown = len;
    fflush(stderr);
    next = t + 0.2;
  }
  mtx_unlock(&w->m);
  if (shown) fprintf(stderr, "\r%*s\r", shown, ""), fflush(stderr);
  return 0;
}

int watch_start(watch *w, const char *scene) {
  memset(w, 0, sizeof *w);
  w->delay = 1.0;
  /* For the tests: a solve long enough to see the line would slow them down. */
  const char *d = getenv("IMPCONTACT_PROGRESS_DELAY");
  if (d && *d) w->delay = fmax(0.0, atof(d));
  w->what = scene && strcmp(scene, "-") ? scene : scene ? "the scene" : "the default scene";
  if (mtx_init(&w->m, mtx_plain) != thrd_success) return 0;
  if (cnd_init(&w->c) != thrd_success) {
    mtx_destroy(&w->m);
    return 0;
  }
  if (thrd_create(&w->t, watch_main, w) != thrd_success) {
    cnd_destroy(&w->c);
    mtx_destroy(&w->m);
    return 0;
  }
  return 1;
}

void watch_stop(watch *w) {
  mtx_lock(&w->m);
  w->done = 1;
  cnd_signal(&w->c);
  mtx_unlock(&w->m);
  thrd_join(w->t, NULL);
  cnd_destroy(&w->c);
  mtx_destroy(&w->m);
}

void watch_explicit(const ic_explicit_progress *pg, void *data) {
  watch *w = data;
  mtx_lock(&w->m);
  snprintf(w->detail, sizeof w->detail, " (explicit: level %zu/%zu, %zu cells, iteration %zu, %.0f %%)", pg->level,
           pg->levels, pg->cells, pg->iteration, 100.0 * pg->done);
  mtx_unlock(&w->m);
}

void watch_note(watch *w, const char *detail) {
  mtx_lock(&w->m);
  snprintf(w->detail, sizeof w->detail, "%s", detail);
  mtx_unlock(&w->m);
}
