/* src/study/convergence.c — convergence study: n, error estimate, error against the finest
 * solve, and time, for every method (impcontact --convergence).
 *
 * The scene's plan is prepared once (tables read and averages computed once); each row
 * executes a copy of it with one scheme at one fixed n.  Rows: every scheme in ic_schemes
 * that solves the scene's model, on the n of its table's study_n (the enriched scheme on
 * 11, 15, ..., 47, its whole valid range; the plain spectral one; the paper's; for the
 * Winkler model only the winkler scheme).  Each row is labelled with the scheme that ran. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output/record.h"
#include "result/kind.h"
#include "result/result.h"

/* One solve of the study: the prepared plan executed. */
static int solve_point(const ic_plan *p, ic_result **r) { return ic_plan_execute(p, NULL, r); }

/* Sub-millisecond solves are timed again (up to 10 runs, 10 ms in all) and the shortest
 * run is reported, so that one-time costs of the process (the enriched scheme's integrals,
 * first touches of memory) and scheduling noise do not distort the comparison; the answer
 * is the same every run. */
static double best_time(const ic_plan *p, double first) {
  double total = first, best = first;
  for (int k = 1; k < 10 && total < 0.01; k++) {
    ic_result *again = NULL;
    int st = solve_point(p, &again);
    if (st == IC_OK) {
      total += again->time_s;
      if (again->time_s < best) best = again->time_s;
    }
    ic_result_free(again);
    if (st) break;
  }
  return best;
}

/* The row of scheme t at n: the study's quantity (a0/a_H for the full problem, lam for
 * the simplified one), its error estimate and the time. */
static int solve_at(const ic_plan *base, const ic_disc_type *t, size_t n, ic_convergence_row *rw,
                    char *msg, size_t msglen) {
  ic_plan *p;
  int st = ic_plan_with_scheme(base, t, n, &p, msg, msglen);
  if (st) return st;
  ic_result *r = NULL;
  st = solve_point(p, &r);
  if (st == IC_OK) {
    int full = p->problem == IC_PROBLEM_FULL;
    ic_result_get(r, full ? "a0_over_aH" : "lam", &rw->value);
    if (ic_result_get(r, full ? "error_estimate.a0" : "error_estimate.lam", &rw->estimate))
      rw->estimate = NAN;
    snprintf(rw->method, sizeof rw->method, "%s", ic_result_method(r));
    rw->n = n;
    rw->time = best_time(p, r->time_s);
  } else
    snprintf(msg, msglen, "%s", r ? ic_result_message(r) : "out of memory");
  ic_result_free(r);
  ic_plan_unref(p);
  return st;
}

enum { MAX_ROWS = 64 };

/* The rows of every scheme that solves the plan's model, each on its study ladder. */
static int solve_rows(const ic_plan *p, ic_convergence_row *rows, size_t *nr, char *msg, size_t msglen) {
  unsigned want = p->model == IC_MODEL_WINKLER ? IC_DISC_WINKLER : IC_DISC_KERNEL;
  for (size_t k = 0; ic_schemes[k]; k++) {
    const ic_disc_type *t = ic_schemes[k];
    if (!(t->models & want) || !t->study_n) continue;
    for (size_t i = 0; t->study_n[i] && *nr < MAX_ROWS; i++) {
      int st = solve_at(p, t, t->study_n[i], &rows[*nr], msg, msglen);
      if (st) return st;
      ++*nr;
    }
  }
  return IC_OK;
}

/* The reference: a scheme far beyond the rows' finest n (the first scheme whose table names
 * a reference resolution: the plain spectral one, or its Winkler form). */
static int solve_reference(const ic_plan *p, ic_convergence_row *ref, char *msg, size_t msglen) {
  for (size_t k = 0; ic_schemes[k]; k++)
    if (ic_schemes[k]->study_reference_n)
      return solve_at(p, ic_schemes[k], ic_schemes[k]->study_reference_n, ref, msg, msglen);
  snprintf(msg, msglen, "no scheme offers a reference solve");
  return IC_EUNSUP;
}

int ic_convergence_write(const ic_scene *sc, FILE *f, ic_format format, char *msg, size_t msglen) {
  ic_convergence_row rows[MAX_ROWS];
  ic_convergence_table t = {.rows = rows};
  ic_plan *p;
  int st = ic_plan_prepare(sc, NULL, 0, &p, NULL, msg, msglen);
  if (st) return st;
  if (p->model == IC_MODEL_HERTZ && ic_punch_plane_closed_form(&p->punch)) { /* other punches are solved */
    snprintf(msg, msglen, "the scene is solved in closed form (Hertz); nothing converges");
    st = IC_EUNSUP;
  } else if (ic_plan_kind(p)->no_study) { /* the study compares the schemes, which do not solve it */
    snprintf(msg, msglen, "%s", ic_plan_kind(p)->no_study);
    st = IC_EUNSUP;
  }
  if (!st) st = solve_reference(p, &t.reference, msg, msglen);
  if (!st) st = solve_rows(p, rows, &t.nrows, msg, msglen);
  ic_plan_unref(p);
  if (st) return st;
  for (size_t i = 0; i < t.nrows; i++)
    rows[i].error = fabs(rows[i].value - t.reference.value) / fabs(t.reference.value);
  ic_writer_for(format)->convergence(f, &t);
  return ferror(f) ? IC_EIO : IC_OK;
}
