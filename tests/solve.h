/* tests/solve.h — what the C test programs that drive whole solves share: a scene, the
 * built-in default one or an empty one, with lists of key/value pairs applied and solved; a
 * named value of a result, or NAN. */
#ifndef IC_TEST_SOLVE_H
#define IC_TEST_SOLVE_H

#include <math.h>
#include <stddef.h>

#include "impcontact.h"

/* Solve the default scene (from_default) or an empty one with the NULL-terminated key, value
 * pairs of lists[0..nlists) applied in order (a NULL list is skipped).  The first failing
 * status; *r is NULL where a key fails, and holds the failed result where the solve does. */
static inline int test_solve(int from_default, const char *const *const *lists, size_t nlists, ic_result **r) {
  ic_scene *sc;
  *r = NULL;
  if (ic_scene_new(&sc)) return IC_ENOMEM;
  int st = from_default ? ic_scene_load_default(sc) : IC_OK;
  for (size_t l = 0; l < nlists; l++)
    for (size_t i = 0; st == IC_OK && lists[l] && lists[l][i]; i += 2) st = ic_scene_set(sc, lists[l][i], lists[l][i + 1]);
  if (st == IC_OK) st = ic_solve(sc, r);
  ic_scene_free(sc);
  return st;
}

/* The default scene with one list of settings. */
static inline int test_solve_default(const char *const *sets, ic_result **r) {
  const char *const *lists[] = {sets};
  return test_solve(1, lists, 1, r);
}

/* A named value of r, NAN where r is NULL or has none. */
static inline double test_get(const ic_result *r, const char *name) {
  double v = NAN;
  return r && ic_result_get(r, name, &v) == IC_OK ? v : NAN;
}

#endif
