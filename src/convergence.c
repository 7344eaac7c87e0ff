/* src/convergence.c — convergence study: n, error estimate, error against the finest
 * solve, and time, for every method (impcontact --convergence).
 *
 * Rows: the enriched scheme (the default) on its ladder 11, 15, ..., 47 (+4, its
 * whole valid range), then the plain spectral scheme, then the paper's.  Each row
 * is labelled with the scheme that actually ran (ic_result_method): for the
 * Winkler model every discretised method is the winkler scheme, so the enriched
 * rows (which would duplicate it) and the paper's rows are left out. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "result.h"
#include "util.h"

static int clone_with(const ic_scene *sc, const char *method, size_t n, ic_scene **out) {
  ic_scene *c;
  int st = ic_scene_clone(sc, &c);
  if (st) return st;
  char nb[32];
  snprintf(nb, sizeof nb, "%zu", n);
  if ((st = ic_scene_set(c, "solver.method", method)) || (st = ic_scene_set(c, "solver.n", nb))) {
    ic_scene_free(c);
    return st;
  }
  *out = c;
  return IC_OK;
}

typedef struct {
  char method[16];
  size_t n;
  double value, estimate, time;
} row;

static int solve_at(const ic_scene *sc, const char *method, size_t n, row *rw, int *model,
                    char *msg, size_t msglen) {
  ic_scene *c;
  int st = clone_with(sc, method, n, &c);
  if (st) return st;
  ic_result *r = NULL;
  st = ic_solve(c, &r);
  if (st == IC_OK) {
    const char *q = r->plan->problem == IC_PROBLEM_FULL ? "a0_over_aH" : "lam";
    const char *e = r->plan->problem == IC_PROBLEM_FULL ? "error_estimate.a0" : "error_estimate.lam";
    ic_result_get(r, q, &rw->value);
    if (ic_result_get(r, e, &rw->estimate)) rw->estimate = NAN;
    rw->time = r->time_s;
    snprintf(rw->method, sizeof rw->method, "%s", ic_result_method(r));
    rw->n = n;
    *model = r->plan->model;
    /* Sub-millisecond solves are timed again (up to 10 runs, 10 ms in all) and
     * the shortest run is reported, so that one-time costs of the process (the
     * enriched scheme's integrals, first touches of memory) and scheduling
     * noise do not distort the comparison; the answer is the same every run. */
    double total = r->time_s;
    for (int k = 1; k < 10 && total < 0.01; k++) {
      ic_result *again = NULL;
      int st2 = ic_solve(c, &again);
      if (st2 == IC_OK) {
        total += again->time_s;
        if (again->time_s < rw->time) rw->time = again->time_s;
      }
      ic_result_free(again);
      if (st2) break;
    }
  } else
    snprintf(msg, msglen, "%s", r ? ic_result_message(r) : "out of memory");
  ic_scene_free(c);
  ic_result_free(r);
  return st;
}

int ic_convergence_write(const ic_scene *sc, FILE *f, ic_format format, char *msg, size_t msglen) {
  static const size_t enriched_n[] = {11, 15, 19, 23, 27, 31, 35, 39, 43, 47};
  static const size_t spectral_n[] = {8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256};
  static const size_t paper_n[] = {15, 31, 63, 127, 255, 511, 1023};
  enum {
    NE = sizeof enriched_n / sizeof *enriched_n,
    NS = sizeof spectral_n / sizeof *spectral_n,
    NP = sizeof paper_n / sizeof *paper_n
  };
  row rows[NE + NS + NP], ref;
  int model = 0;
  /* The reference: the spectral scheme far beyond the rows' finest n. */
  int st = solve_at(sc, "spectral", 768, &ref, &model, msg, msglen);
  if (st) return st;
  if (model == IC_MODEL_HERTZ) {
    snprintf(msg, msglen, "the scene is solved in closed form (Hertz); nothing converges");
    return IC_EUNSUP;
  }
  int winkler = model == IC_MODEL_WINKLER;
  size_t nr = 0;
  if (!winkler)
    for (size_t i = 0; i < NE; i++)
      if ((st = solve_at(sc, "enriched", enriched_n[i], &rows[nr++], &model, msg, msglen))) return st;
  for (size_t i = 0; i < NS; i++)
    if ((st = solve_at(sc, "spectral", spectral_n[i], &rows[nr++], &model, msg, msglen))) return st;
  if (!winkler)
    for (size_t i = 0; i < NP; i++)
      if ((st = solve_at(sc, "paper", paper_n[i], &rows[nr++], &model, msg, msglen))) return st;
  if (format == IC_FORMAT_JSON) {
    fprintf(f, "{\"reference\": {\"method\": \"%s\", \"n\": 768, \"value\": %.17g},\n \"rows\": [\n",
            ref.method, ref.value);
    for (size_t i = 0; i < nr; i++)
      fprintf(f, "  {\"method\": \"%s\", \"n\": %zu, \"value\": %.17g, \"estimate\": %.6g, \"error\": %.6g, \"time_s\": %.6g}%s\n",
              rows[i].method, rows[i].n, rows[i].value, rows[i].estimate,
              fabs(rows[i].value - ref.value) / fabs(ref.value), rows[i].time, i + 1 < nr ? "," : "");
    fputs(" ]}\n", f);
  } else {
    if (format == IC_FORMAT_TSV)
      fputs("method\tn\tvalue\testimate\terror\ttime_s\n", f);
    else
      fprintf(f, "%-9s %6s  %-19s %-10s %-10s %s\n", "method", "n", "value", "estimate", "error", "time (s)");
    for (size_t i = 0; i < nr; i++) {
      double err = fabs(rows[i].value - ref.value) / fabs(ref.value);
      if (format == IC_FORMAT_TSV)
        fprintf(f, "%s\t%zu\t%.17g\t%.6g\t%.6g\t%.6g\n", rows[i].method, rows[i].n, rows[i].value,
                rows[i].estimate, err, rows[i].time);
      else
        fprintf(f, "%-9s %6zu  %.15f %-10.3g %-10.3g %.3g\n", rows[i].method, rows[i].n,
                rows[i].value, rows[i].estimate, err, rows[i].time);
    }
  }
  return ferror(f) ? IC_EIO : IC_OK;
}
