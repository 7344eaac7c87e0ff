/* src/study/sweep.c — parameter sweeps: the grid of all combinations of the sweep axes,
 * solved in order, each point warm-started from its predecessor (continuation in
 * the swept parameter), written as one table once every point has succeeded. */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output/record.h"
#include "result/result.h"
#include "util/util.h"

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

/* One point's plan, executed warm-started from its neighbour's answer when there is one. */
static int solve_point(const ic_plan *p, const ic_hint *hint, ic_result **r) {
  int st = ic_plan_execute(p, hint, r);
  if (st && st != IC_ENOMEM && hint) { /* the neighbour's start may mislead: start afresh */
    ic_result_free(*r);
    *r = NULL;
    st = ic_plan_execute(p, NULL, r);
  }
  return st;
}

/* Sweep point idx solved from its plan into *out (the caller frees it); the hint then
 * starts the next point from it.  prep_s: the time its plan took, part of the point's
 * time_s. */
static int solve_sweep_point(const ic_plan *p, double prep_s, const char *where, size_t idx, ic_hint *hint,
                             int have_hint, ic_result **out, char *msg, size_t msglen) {
  ic_result *r = NULL;
  int st = solve_point(p, have_hint ? hint : NULL, &r);
  if (st) {
    snprintf(msg, msglen, "sweep point %zu (%s): %s", idx + 1, where, r ? ic_result_message(r) : "out of memory");
    ic_result_free(r);
    return st;
  }
  r->time_s += prep_s;
  hint->rho = r->rho;
  hint->n = r->have_level ? r->n_prev : 0; /* one step below: n may also decrease */
  hint->disc = r->scheme;
  *out = r;
  return IC_OK;
}

/* Every point's scene and plan, before any solve: an input that one point makes invalid
 * (2A > H at point 3) is refused at once, naming every such point, rather than after the
 * points before it were solved and then discarded.  The plans take the tables (and, where
 * the surface is unchanged, the averages) from the sweep's cache. */
typedef struct {
  ic_plan **plans;
  double *prep_s;
  char (*where)[256];
} sweep_points;

static int prepare_points(const ic_scene *sc, ic_plan_cache *cache, size_t total, double *swept,
                          sweep_points *pts, char *msg, size_t msglen) {
  size_t bad = 0, na = sc->nsweeps;
  char list[160] = "";
  size_t ll = 0;
  int first_st = IC_OK;
  for (size_t i = 0; i < total; i++) {
    char why[sizeof((ic_result *)0)->msg] = "";
    ic_scene *c = NULL;
    double t0 = ic_clock();
    int st = point_scene(sc, i, swept + i * na, pts->where[i], sizeof pts->where[i], &c);
    if (st && c) snprintf(why, sizeof why, "%s", ic_scene_message(c));
    if (!st) st = ic_plan_prepare(c, cache, 0, &pts->plans[i], NULL, why, sizeof why);
    pts->prep_s[i] = ic_clock() - t0;
    ic_scene_free(c);
    if (st == IC_ENOMEM) return st;
    if (!st) continue;
    if (!bad++) {
      first_st = st;
      snprintf(msg, msglen, "sweep point %zu (%s): %s", i + 1, pts->where[i], why[0] ? why : ic_strerror(st));
    }
    if (ll < sizeof list - 16) ll += (size_t)snprintf(list + ll, sizeof list - ll, "%s%zu", bad > 1 ? ", " : "", i + 1);
  }
  if (!bad) return IC_OK;
  size_t len = strlen(msg);
  if (ll >= sizeof list - 16) snprintf(list + ll, sizeof list - ll, ", ...");
  snprintf(msg + len, msglen - len,
           "; %zu of %zu sweep points are invalid (point%s %s) and none was solved: narrow the sweep axis, "
           "or solve the points as a batch (--batch), which reports each invalid line and solves the others",
           bad, total, bad > 1 ? "s" : "", list);
  return first_st;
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

/* The number of grid points of sc's axes (the product of their counts). */
static size_t sweep_total(const ic_scene *sc) {
  size_t total = 1;
  for (size_t a = 0; a < sc->nsweeps; a++) total *= sc->sweeps[a].count;
  return total;
}

/* Every point of the grid, its plan prepared first (prepare_points), then solved in order from
 * its predecessor's answer and handed to each (the result is freed after); swept (total x
 * axes) receives the points' swept values.  Stops at the first failure, of a solve or of each. */
typedef int (*sweep_each_fn)(void *data, size_t i, size_t total, const ic_result *r);

static int sweep_each(const ic_scene *sc, ic_plan_cache *cache, double *swept, sweep_each_fn each, void *data,
                      char *msg, size_t msglen) {
  size_t total = sweep_total(sc);
  sweep_points pts = {calloc(total, sizeof *pts.plans), calloc(total, sizeof *pts.prep_s),
                      calloc(total, sizeof *pts.where)};
  int st = pts.plans && pts.prep_s && pts.where ? IC_OK : IC_ENOMEM;
  if (st == IC_OK) st = prepare_points(sc, cache, total, swept, &pts, msg, msglen);
  ic_hint hint = {0};
  for (size_t i = 0; i < total && st == IC_OK; i++) {
    ic_result *r = NULL;
    st = solve_sweep_point(pts.plans[i], pts.prep_s[i], pts.where[i], i, &hint, i > 0, &r, msg, msglen);
    ic_plan_unref(pts.plans[i]); /* the result holds its own reference */
    pts.plans[i] = NULL;
    if (st == IC_OK) {
      st = each(data, i, total, r);
      ic_result_free(r);
    }
  }
  for (size_t i = 0; pts.plans && i < total; i++) ic_plan_unref(pts.plans[i]);
  free(pts.plans);
  free(pts.prep_s);
  free(pts.where);
  return st;
}

/* ic_sweep_write's point: its record, and the progress callback. */
typedef struct {
  ic_record *recs;
  ic_progress_fn progress;
  void *data;
} record_points;

static int record_point(void *data, size_t i, size_t total, const ic_result *r) {
  record_points *rp = data;
  int st = ic_record_make(r, 0, &rp->recs[i]);
  if (st == IC_OK && rp->progress) rp->progress(i + 1, total, rp->data);
  return st;
}

int ic_sweep_write_with(const ic_scene *sc, ic_plan_cache *cache, FILE *f, ic_format format,
                        ic_progress_fn progress, void *data, char *msg, size_t msglen) {
  if (sc->nsweeps == 0) {
    snprintf(msg, msglen, "no sweep axes: give --sweep section.key=LIST or a [sweep] section");
    return IC_EINVAL;
  }
  size_t total = sweep_total(sc), na = sc->nsweeps;
  ic_record *recs = calloc(total, sizeof *recs);
  double *swept = calloc(total * na, sizeof *swept);
  record_points rp = {recs, progress, data};
  int st = recs && swept ? sweep_each(sc, cache, swept, record_point, &rp, msg, msglen) : IC_ENOMEM;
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

/* ic_sweep_run's point: the caller's callback. */
typedef struct {
  ic_sweep_point_fn fn;
  void *data;
} user_points;

static int user_point(void *data, size_t i, size_t total, const ic_result *r) {
  user_points *up = data;
  return up->fn(up->data, i, total, r);
}

/* The same points, plans and warm starts as ic_sweep_write_with, each result handed to fn. */
int ic_sweep_run(const ic_scene *sc, ic_sweep_point_fn fn, void *data, char *msg, size_t msglen) {
  if (!fn || msglen == 0) return IC_EINVAL;
  msg[0] = '\0';
  if (sc->nsweeps == 0) {
    snprintf(msg, msglen, "no sweep axes: give --sweep section.key=LIST or a [sweep] section");
    return IC_EINVAL;
  }
  ic_plan_cache *cache = NULL;
  int st = ic_plan_cache_new(&cache);
  double *swept = calloc(sweep_total(sc) * sc->nsweeps, sizeof *swept);
  user_points up = {fn, data};
  if (st == IC_OK) st = swept ? sweep_each(sc, cache, swept, user_point, &up, msg, msglen) : IC_ENOMEM;
  if (st && !msg[0]) snprintf(msg, msglen, "%s", ic_strerror(st));
  free(swept);
  if (cache) ic_plan_cache_unref(cache);
  return st;
}
