/* tests/fuzz/fuzz_table.c — libFuzzer harness: arbitrary bytes as a profile table.
 *
 * mg_table_read takes a path, so each input is written to a per-process temporary file
 * under /tmp (nothing is added to the library for the fuzzer).  A table that reads is then
 * used as a profile table (with the layer depth set above its largest sample) and as a
 * shape table under a sine profile, through mg_surface_check and mg_averages_compute.
 */
#include "config.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "impcontact.h"
#include "microgeometry.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static char tmp_path[64];

static void remove_tmp(void) {
  if (tmp_path[0]) unlink(tmp_path);
}

static void use_surface(const mg_surface *s) {
  char msg[1024];
  mg_averages avg;
  if (mg_surface_check(s, msg, sizeof msg) != IC_OK) return;
  if (mg_averages_compute(s, &avg, msg, sizeof msg) != IC_OK) return;
  double t, k;
  (void)mg_parameters(&avg, 80e9, 120e9, &t, &k, msg, sizeof msg);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (!tmp_path[0]) {
    snprintf(tmp_path, sizeof tmp_path, "/tmp/fuzz_table.%ld.tab", (long)getpid());
    atexit(remove_tmp);
  }
  FILE *f = fopen(tmp_path, "wb");
  if (!f) abort(); /* the harness itself is broken: say so loudly */
  if (size && fwrite(data, 1, size, f) != size) abort();
  if (fclose(f) != 0) abort();

  mg_table t;
  char msg[1024];
  if (mg_table_read(tmp_path, &t, msg, sizeof msg) != IC_OK) return 0;

  double ymax = 0.0, ymin = 0.0;
  for (size_t i = 0; i < t.n; i++) {
    if (t.y[i] > ymax) ymax = t.y[i];
    if (t.y[i] < ymin) ymin = t.y[i];
  }
  /* As a profile table: H above the largest sample (the spline may overshoot it, which
   * mg_surface_check must then report), period from the table and as given. */
  mg_surface s = {.profile = MG_PROFILE_TABLE, .H = 2.0 * ymax + 1e-6, .shape = MG_SHAPE_SINE,
                  .decay = MG_DECAY_LINEAR, .profile_table = &t};
  use_surface(&s);
  s.decay = MG_DECAY_SINH;
  s.decay_gamma = 1.0 / s.H;
  s.shape = MG_SHAPE_SAWTOOTH;
  s.period = t.x[t.n - 1] - t.x[0];
  use_surface(&s);
  /* As a shape table (h, whose slope enters <a h'>) under a sine profile of that period. */
  mg_surface s2 = {.profile = MG_PROFILE_SINE, .amplitude = 1e-6, .H = 1e-4, .period = 0.0,
                   .shape = MG_SHAPE_TABLE, .decay = MG_DECAY_QUADRATIC, .shape_table = &t};
  s2.period = t.x[t.n - 1] - t.x[0];
  if (isfinite(s2.period) && s2.period > 0) use_surface(&s2);
  /* Both at once: the same table as profile and shape. */
  mg_surface s3 = {.profile = MG_PROFILE_TABLE, .H = 2.0 * ymax - ymin + 1.0, .shape = MG_SHAPE_TABLE,
                   .decay = MG_DECAY_LINEAR, .profile_table = &t, .shape_table = &t};
  use_surface(&s3);
  mg_table_free(&t);
  return 0;
}
