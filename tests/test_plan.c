/* tests/test_plan.c — the prepared plan: immutable under execution, shared tables read once
 * per sweep, averages reused while the surface is unchanged, and the scheme tables
 * self-consistent (their sequences, estimators and study rows). */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "result/result.h"
#include "tap.h"

static const char *srcdir = ".";

static ic_scene *scene(const char *file, const char **sets, size_t nsets) {
  ic_scene *sc;
  ic_scene_new(&sc);
  int st;
  if (file) {
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", srcdir, file);
    st = ic_scene_read_file(sc, path);
  } else
    st = ic_scene_load_default(sc);
  for (size_t i = 0; st == IC_OK && i < nsets; i += 2) st = ic_scene_set(sc, sets[i], sets[i + 1]);
  if (st) {
    printf("# scene: %s\n", ic_scene_message(sc));
    ic_scene_free(sc);
    return NULL;
  }
  return sc;
}

/* A sweep's tables are read once, and its averages computed once while only the load
 * changes; a change of surface computes them again. */
static void sweep_reads(void) {
  const char *sw[] = {"load.P", "2e4,5e4,1e5,2e5,4e5"};
  ic_scene *sc = scene("examples/measured.scene", NULL, 0);
  if (sc) ic_scene_add_sweep(sc, sw[0], sw[1]);
  ic_plan_cache *cache = NULL;
  ic_plan_cache_new(&cache);
  char msg[1024] = "";
  FILE *f = fopen("/dev/null", "w");
  int st = sc && f ? ic_sweep_write_with(sc, cache, f, IC_FORMAT_TSV, NULL, NULL, msg, sizeof msg) : -1;
  tap_ok(st == IC_OK && ic_plan_cache_reads(cache) == 1 && ic_plan_cache_averagings(cache) == 1,
         "5-point load sweep of a table surface: the table read %zu time(s), averages computed %zu "
         "time(s) (%s)",
         ic_plan_cache_reads(cache), ic_plan_cache_averagings(cache), msg);
  ic_plan_cache_unref(cache);
  ic_scene_free(sc);

  sc = scene("tests/corpus/two-tables.scene", NULL, 0);
  if (sc) ic_scene_add_sweep(sc, "load.P", "5e4,1e5,2e5");
  if (sc) ic_scene_add_sweep(sc, "surface.H", "1e-4,2e-4");
  ic_plan_cache_new(&cache);
  st = sc && f ? ic_sweep_write_with(sc, cache, f, IC_FORMAT_JSON, NULL, NULL, msg, sizeof msg) : -1;
  tap_ok(st == IC_OK && ic_plan_cache_reads(cache) == 2 && ic_plan_cache_averagings(cache) == 6,
         "6-point grid over load and depth, two tables: %zu reads (2), %zu averagings (6: the "
         "depth changes fastest) (%s)",
         ic_plan_cache_reads(cache), ic_plan_cache_averagings(cache), msg);
  ic_plan_cache_unref(cache);
  ic_scene_free(sc);
  if (f) fclose(f);
}

/* Executing a plan leaves it as it was, and executes the same way every time. */
static void immutable(void) {
  ic_scene *sc = scene(NULL, NULL, 0);
  ic_plan *p = NULL;
  char msg[1024];
  int st = sc ? ic_plan_prepare(sc, NULL, 0, &p, NULL, msg, sizeof msg) : -1;
  tap_ok(st == IC_OK, "default scene: plan prepared");
  if (st) return;
  ic_plan before = *p;
  ic_result *r[3] = {NULL};
  ic_hint warm = {.rho = 1.3, .n = 23, .disc = &ic_disc_enriched};
  for (int i = 0; i < 3; i++) ic_plan_execute(p, i == 1 ? &warm : NULL, &r[i]);
  for (int i = 0; i < 3; i++) ic_result_free(r[i]), r[i] = NULL;
  tap_ok(!memcmp(&before, p, sizeof before), "three executions (one warm-started) leave the plan unchanged");
  ic_plan_execute(p, NULL, &r[0]);
  ic_plan_execute(p, NULL, &r[1]);
  tap_ok(r[0] && r[1] && !r[0]->status && r[0]->rho == r[1]->rho && r[0]->n == r[1]->n &&
             r[0]->est_a0 == r[1]->est_a0,
         "two executions give the same a0 to the last bit (%.17g)", r[0] ? r[0]->rho : NAN);
  ic_plan_unref(p); /* the results keep it alive */
  tap_ok(r[0]->plan->problem == IC_PROBLEM_FULL && r[1]->plan == r[0]->plan,
         "results hold their plan after the caller has let it go");
  ic_result_free(r[0]);
  ic_result_free(r[1]);
  ic_scene_free(sc);
}

/* A convergence row (the plan copied with a scheme and n) is the scene solved with that
 * solver.method and solver.n. */
static void with_scheme(void) {
  const char *nd[] = {"model.alpha0", "0.3", "model.beta0", "2"};
  const char *fixed[] = {"model.alpha0", "0.3", "model.beta0", "2", "solver.method", "spectral", "solver.n", "41"};
  ic_scene *a = scene(NULL, nd, 4), *b = scene(NULL, fixed, 8);
  ic_plan *p = NULL, *q = NULL;
  char msg[1024];
  ic_result *ra = NULL, *rb = NULL;
  int st = a && b ? ic_plan_prepare(a, NULL, 0, &p, NULL, msg, sizeof msg) : -1;
  if (!st) st = ic_plan_with_scheme(p, &ic_disc_spectral, 41, &q, msg, sizeof msg);
  if (!st) st = ic_plan_execute(q, NULL, &ra);
  if (!st) st = ic_solve(b, &rb);
  tap_ok(!st && ra->lam == rb->lam && ra->est_lam == rb->est_lam && ra->n == 41,
         "plan with spectral, n = 41 equals the scene with solver.method = spectral, solver.n = 41 "
         "(lam %.17g)", ra ? ra->lam : NAN);
  ic_plan *w = NULL;
  int sw = p ? ic_plan_with_scheme(p, &ic_disc_enriched, 60, &w, msg, sizeof msg) : -1;
  tap_ok(sw == IC_EINVAL && strstr(msg, "out of range for the enriched scheme"), "n = 60 refused for the enriched scheme (%s)", msg);
  ic_result_free(ra), ic_result_free(rb);
  ic_plan_unref(q), ic_plan_unref(p);
  ic_scene_free(a), ic_scene_free(b);
}

/* Every table's sequence rises, its partners lie below, its study rows are in range. */
static void tables(void) {
  size_t count = 0;
  for (size_t k = 0; ic_schemes[k]; k++, count++) {
    const ic_disc_type *t = ic_schemes[k];
    int ok = t->estimate && t->next_n && t->coarse_n && t->ratio && t->rate > 0 && t->margin > 0 &&
             t->cap > 1 && (t->levels == 2 || t->levels == 3) && t->models &&
             t->n_first >= t->n_min && t->n_first <= t->n_max && ic_scheme_by_name(t->name) == t;
    for (size_t n = t->n_first; ok && n < 2000 && n <= t->n_max; n = t->next_n(n)) {
      size_t up = t->next_n(n), c = t->coarse_n(up);
      ok = up > n && c < up && t->ratio(up, c > t->n_min ? c : t->n_min) > 1.0;
    }
    for (size_t i = 0; ok && t->study_n && t->study_n[i]; i++)
      ok = t->study_n[i] >= t->n_min && t->study_n[i] <= t->n_max;
    if (t->winkler_form) ok = ok && (t->winkler_form->models & IC_DISC_WINKLER);
    tap_ok(ok, "scheme %s: its table is consistent (sequence, partners, estimator, study rows)", t->name);
  }
  tap_ok(count >= 4 && !ic_scheme_by_name("no-such-scheme"), "%zu schemes listed; an unknown name is none", count);
}

int main(void) {
  const char *s = getenv("srcdir");
  if (s && *s) srcdir = s;
  sweep_reads();
  immutable();
  with_scheme();
  tables();
  return tap_done();
}
