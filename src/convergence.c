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

#include "record.h"
#include "result.h"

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

/* One solve of the study: the scene at a method and n. */
static int solve_point(const ic_scene *c, ic_result **r) { return ic_solve(c, r); }

/* Sub-millisecond solves are timed again (up to 10 runs, 10 ms in all) and the shortest
 * run is reported, so that one-time costs of the process (the enriched scheme's integrals,
 * first touches of memory) and scheduling noise do not distort the comparison; the answer
 * is the same every run. */
static double best_time(const ic_scene *c, double first) {
  double total = first, best = first;
  for (int k = 1; k < 10 && total < 0.01; k++) {
    ic_result *again = NULL;
    int st = solve_point(c, &again);
    if (st == IC_OK) {
      total += again->time_s;
      if (again->time_s < best) best = again->time_s;
    }
    ic_result_free(again);
    if (st) break;
  }
  return best;
}

/* The row of one method and n: the study's quantity (a0/a_H for the full problem, lam for
 * the simplified one), its error estimate and the time. */
static int solve_at(const ic_scene *sc, const char *method, size_t n, ic_convergence_row *rw,
                    int *model, char *msg, size_t msglen) {
  ic_scene *c;
  int st = clone_with(sc, method, n, &c);
  if (st) return st;
  ic_result *r = NULL;
  st = solve_point(c, &r);
  if (st == IC_OK) {
    int full = r->plan.problem == IC_PROBLEM_FULL;
    ic_result_get(r, full ? "a0_over_aH" : "lam", &rw->value);
    if (ic_result_get(r, full ? "error_estimate.a0" : "error_estimate.lam", &rw->estimate))
      rw->estimate = NAN;
    snprintf(rw->method, sizeof rw->method, "%s", ic_result_method(r));
    rw->n = n;
    *model = r->plan.model;
    rw->time = best_time(c, r->time_s);
  } else
    snprintf(msg, msglen, "%s", r ? ic_result_message(r) : "out of memory");
  ic_scene_free(c);
  ic_result_free(r);
  return st;
}

static const size_t enriched_n[] = {11, 15, 19, 23, 27, 31, 35, 39, 43, 47};
static const size_t spectral_n[] = {8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256};
static const size_t paper_n[] = {15, 31, 63, 127, 255, 511, 1023};
#define COUNT(a) (sizeof a / sizeof *a)
enum { MAX_ROWS = COUNT(enriched_n) + COUNT(spectral_n) + COUNT(paper_n) };

/* The rows of one method's ladder, appended to rows[*nr]. */
static int solve_ladder(const ic_scene *sc, const char *method, const size_t *ns, size_t count,
                        ic_convergence_row *rows, size_t *nr, char *msg, size_t msglen) {
  int model;
  for (size_t i = 0; i < count; i++) {
    int st = solve_at(sc, method, ns[i], &rows[*nr], &model, msg, msglen);
    if (st) return st;
    ++*nr;
  }
  return IC_OK;
}

int ic_convergence_write(const ic_scene *sc, FILE *f, ic_format format, char *msg, size_t msglen) {
  ic_convergence_row rows[MAX_ROWS];
  ic_convergence_table t = {.rows = rows};
  int model = 0;
  /* The reference: the spectral scheme far beyond the rows' finest n. */
  int st = solve_at(sc, "spectral", 768, &t.reference, &model, msg, msglen);
  if (st) return st;
  if (model == IC_MODEL_HERTZ) {
    snprintf(msg, msglen, "the scene is solved in closed form (Hertz); nothing converges");
    return IC_EUNSUP;
  }
  int winkler = model == IC_MODEL_WINKLER;
  if (!winkler) st = solve_ladder(sc, "enriched", enriched_n, COUNT(enriched_n), rows, &t.nrows, msg, msglen);
  if (!st) st = solve_ladder(sc, "spectral", spectral_n, COUNT(spectral_n), rows, &t.nrows, msg, msglen);
  if (!st && !winkler) st = solve_ladder(sc, "paper", paper_n, COUNT(paper_n), rows, &t.nrows, msg, msglen);
  if (st) return st;
  for (size_t i = 0; i < t.nrows; i++)
    rows[i].error = fabs(rows[i].value - t.reference.value) / fabs(t.reference.value);
  ic_writer_for(format)->convergence(f, &t);
  return ferror(f) ? IC_EIO : IC_OK;
}
