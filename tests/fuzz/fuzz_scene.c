/* tests/fuzz/fuzz_scene.c — libFuzzer harness: arbitrary bytes as scene text.
 *
 * Each input is parsed with ic_scene_read_string; if it parses, it is solved with
 * ic_solve under a cheap cap (solver.n_max = 32, a fixed solver.n clamped to <= 48)
 * so that every input runs in milliseconds, and everything is freed.  Relative
 * table paths resolve against FUZZ_TABLE_DIR (tests/fuzz/tables), as a scene
 * file's would against its directory.
 *
 * Build (what `make fuzz` does):
 *   clang -g -O1 -fsanitize=fuzzer,address,undefined -I. -Iinclude -Isrc \
 *         tests/fuzz/fuzz_scene.c src/(every .c but impcontact.c and cli_*.c) -l... -o fuzz_scene
 */
#include "config.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "impcontact.h"
#include "scene.h"
#include "util.h"

#ifndef FUZZ_TABLE_DIR
#define FUZZ_TABLE_DIR "tests/fuzz/tables"
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  /* ic_scene_read_string wants NUL-terminated text. */
  char *text = malloc(size + 1);
  if (!text) return 0;
  memcpy(text, data, size);
  text[size] = '\0';

  ic_scene *sc = NULL;
  if (ic_scene_new(&sc) != IC_OK) {
    free(text);
    return 0;
  }
  /* What ic_scene_read_file does for a file in FUZZ_TABLE_DIR. */
  sc->dir = ic_strdup(FUZZ_TABLE_DIR);
  int st = ic_scene_read_string(sc, text, "<fuzz>");
  (void)ic_scene_message(sc);
  if (st == IC_OK) {
    /* Keep each solve cheap; these overrides are ordinary user input. */
    st = ic_scene_set(sc, "solver.n_max", "32");
    if (st == IC_OK && ic_scene_user_set(sc, IC_K_SOLVER_N) && ic_scene_num(sc, IC_K_SOLVER_N) > 48)
      st = ic_scene_set(sc, "solver.n", "48");
    if (st == IC_OK) {
      ic_result *r = NULL;
      st = ic_solve(sc, &r);
      if (r) {
        (void)ic_result_message(r);
        if (st == IC_OK) {
          double v, p;
          (void)ic_result_get(r, "lam", &v);
          (void)ic_result_get(r, "a0", &v);
          (void)ic_result_pressure(r, 0.5, &p);
          for (size_t i = 0; i < ic_result_warning_count(r); i++) (void)ic_result_warning(r, i);
          /* The report path too (to a null stream), in every format. */
          FILE *devnull = fopen("/dev/null", "w");
          if (devnull) {
            ic_result_write(r, devnull, IC_FORMAT_TEXT);
            ic_result_write(r, devnull, IC_FORMAT_JSON);
            ic_result_write(r, devnull, IC_FORMAT_TSV);
            fclose(devnull);
          }
        }
        ic_result_free(r);
      }
    }
  }
  ic_scene_free(sc);
  free(text);
  return 0;
}
