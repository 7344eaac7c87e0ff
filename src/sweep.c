/* src/sweep.c — parameter sweeps: the grid of all combinations of the sweep axes,
 * solved in order, each point warm-started from its predecessor (continuation in
 * the swept parameter), written as one table once every point has succeeded. */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "record.h"
#include "result.h"

/* The scene of sweep point idx: the swept values (the last axis runs fastest) set in a
 * clone of sc, with where the point is, "key = value, ..." for messages. */
static int point_scene(const ic_scene *sc, size_t idx, double *swept, char *where, size_t wlen,
                       ic_scene **out) {
  ic_scene *c;
  int st = ic_scene_clone(sc, &c);
  if (st) return st;
  size_t rest = idx, wl = 0;
  where[0] = '\0';
  for (size_t a = sc->nsweeps; a-- > 0;) {
    const ic_sweep_axis *ax = &sc->sweeps[a];
    swept[a] = ax->values[rest % ax->count];
    rest /= ax->count;
  }
  for (size_t a = 0; a < sc->nsweeps && st == IC_OK; a++) {
    char text[64];
    const char *key = ic_scene_name(sc->sweeps[a].key);
    ic_swept_text(&sc->sweeps[a], swept[a], text, sizeof text);
    st = ic_scene_set_origin(c, key, text, sc->sweeps[a].where);
    if (wl < wlen) wl += (size_t)snprintf(where + wl, wlen - wl, "%s%s = %s", a ? ", " : "", key, text);
  }
  *out = c;
  return st;
}

/* One point's solve, warm-started from its neighbour's answer when there is one; its plan
 * takes the tables (and, where the surface is unchanged, the averages) from the sweep's
 * cache. */
static int solve_point(const ic_scene *c, const ic_hint *hint, ic_plan_cache *cache, ic_result **r) {
  int st = ic_solve_hinted(c, hint, cache, r);
  if (st && st != IC_ENOMEM && hint) { /* the neighbour's start may mislead: start afresh */
    ic_result_free(*r);
    *r = NULL;
    st = ic_solve_hinted(c, NULL, cache, r);
  }
  return st;
}

/* Sweep point idx solved into *out (the caller frees it); the hint then starts the next
 * point from it. */
static int solve_sweep_point(const ic_scene *sc, size_t idx, ic_hint *hint, int have_hint, ic_plan_cache *cache,
                             double *swept, ic_result **out, char *msg, size_t msglen) {
  ic_scene *c = NULL;
  char where[512];
  int st = point_scene(sc, idx, swept, where, sizeof where, &c);
  if (st) {
    if (c) snprintf(msg, msglen, "sweep point %zu (%s): %s", idx + 1, where, ic_scene_message(c));
    ic_scene_free(c);
    return st;
  }
  ic_result *r = NULL;
  st = solve_point(c, have_hint ? hint : NULL, cache, &r);
  ic_scene_free(c);
  if (st) {
    snprintf(msg, msglen, "sweep point %zu (%s): %s", idx + 1, where,
             r ? ic_result_message(r) : "out of memory");
    ic_result_free(r);
    return st;
  }
  hint->rho = r->rho;
  hint->n = r->have_level ? r->n_prev : 0; /* one step below: n may also decrease */
  hint->disc = r->scheme;
  *out = r;
  return IC_OK;
}

/* Sweep point idx solved into its record. */
static int run_point(const ic_scene *sc, size_t idx, ic_hint *hint, int have_hint, ic_plan_cache *cache,
                     double *swept, ic_record *rec, char *msg, size_t msglen) {
  ic_result *r = NULL;
  int st = solve_sweep_point(sc, idx, hint, have_hint, cache, swept, &r, msg, msglen);
  if (st) return st;
  st = ic_record_make(r, 0, rec);
  ic_result_free(r);
  return st;
}

int ic_sweep_run(const ic_scene *sc, ic_sweep_point_fn fn, void *data, char *msg, size_t msglen) {
  if (!fn || msglen == 0) return IC_EINVAL;
  msg[0] = '\0';
  if (sc->nsweeps == 0) {
    snprintf(msg, msglen, "no sweep axes: give --sweep section.key=LIST or a [sweep] section");
    return IC_EINVAL;
  }
  size_t total = 1, na = sc->nsweeps;
  for (size_t a = 0; a < na; a++) total *= sc->sweeps[a].count;
  ic_plan_cache *cache = NULL;
  int st = ic_plan_cache_new(&cache);
  double *swept = st ? NULL : calloc(na, sizeof *swept);
  if (!st && !swept) st = IC_ENOMEM;
  ic_hint hint = {0};
  for (size_t i = 0; i < total && st == IC_OK; i++) {
    ic_result *r = NULL;
    st = solve_sweep_point(sc, i, &hint, i > 0, cache, swept, &r, msg, msglen);
    if (st == IC_OK) {
      st = fn(data, i, total, r);
      ic_result_free(r);
    }
  }
  if (st && !msg[0]) snprintf(msg, msglen, "%s", ic_strerror(st));
  free(swept);
  if (cache) ic_plan_cache_unref(cache);
  return st;
}

static void free_records(ic_record *recs, size_t n) {
  if (!recs) return;
  for (size_t i = 0; i < n; i++) ic_record_free(&recs[i]);
  free(recs);
}

/* On success msg summarises the warnings (the caller shows it unless quiet). */
static void summarise_warnings(const ic_record *recs, size_t total, ic_format format, char *msg, size_t msglen) {
  size_t warned = 0, first = 0;
  for (size_t i = total; i-- > 0;)
    if (recs[i].nwarnings) warned++, first = i;
  msg[0] = '\0';
  if (!warned) return;
  char *w = ic_record_warnings_joined(&recs[first]);
  /* where each point's own are: the text table has no room for them */
  const char *where = format == IC_FORMAT_TSV    ? "see the warnings column"
                      : format == IC_FORMAT_JSON ? "see each point's \"warnings\""
                                                 : "--format=json or tsv lists each point's";
  snprintf(msg, msglen, "%zu of %zu sweep points raised warnings (%s); the first, point %zu: %s", warned, total,
           where, first + 1, w ? w : "");
  free(w);
}

int ic_sweep_write(const ic_scene *sc, FILE *f, ic_format format, ic_progress_fn progress,
                   void *data, char *msg, size_t msglen) {
  ic_plan_cache *cache;
  int st = ic_plan_cache_new(&cache);
  if (!st) st = ic_sweep_write_with(sc, cache, f, format, progress, data, msg, msglen);
  ic_plan_cache_unref(cache);
  return st;
}

int ic_sweep_write_with(const ic_scene *sc, ic_plan_cache *cache, FILE *f, ic_format format,
                        ic_progress_fn progress, void *data, char *msg, size_t msglen) {
  if (sc->nsweeps == 0) {
    snprintf(msg, msglen, "no sweep axes: give --sweep section.key=LIST or a [sweep] section");
    return IC_EINVAL;
  }
  size_t total = 1, na = sc->nsweeps;
  for (size_t a = 0; a < na; a++) total *= sc->sweeps[a].count;
  ic_record *recs = calloc(total, sizeof *recs);
  double *swept = calloc(total * na, sizeof *swept);
  int st = recs && swept ? IC_OK : IC_ENOMEM;
  ic_hint hint = {0};
  for (size_t i = 0; i < total && st == IC_OK; i++) {
    st = run_point(sc, i, &hint, i > 0, cache, swept + i * na, &recs[i], msg, msglen);
    if (st == IC_OK && progress) progress(i + 1, total, data);
  }
  if (st == IC_OK) {
    /* columns: every named value present in any point, in report order */
    int used[IC_RECORD_MAX_VALUES] = {0};
    for (size_t i = 0; i < total; i++)
      for (size_t c = 0; c < recs[i].nvalues && c < recs[0].nvalues; c++)
        used[c] |= recs[i].values[c].present;
    ic_sweep_table t = {sc->sweeps, na, total, swept, recs, used};
    ic_writer_for(format)->sweep(f, &t);
    summarise_warnings(recs, total, format, msg, msglen);
    st = ferror(f) ? IC_EIO : IC_OK;
  }
  free_records(recs, total);
  free(swept);
  return st;
}
