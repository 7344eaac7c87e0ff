/* src/report.c — the last pipeline stage: the named values of a result (ic_result_get), and
 * its report, written from its record (record.h) by the writer of the format asked for. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "batch.h"
#include "record.h"
#include "result.h"

typedef ic_named named;

/* Every scalar a result can carry, with whether this scene produced it. */
static size_t collect(const ic_result *r, named *out) {
  static const ic_plan unplanned; /* a blank result (the names alone): nothing present */
  const ic_plan *p = r->plan ? r->plan : &unplanned;
  int phys = p->physical, full = p->problem == IC_PROBLEM_FULL;
  int disc = r->have_level, layer2 = p->model == IC_MODEL_TWO_PARAMETER;
  int tk = phys && p->model != IC_MODEL_HERTZ;
  /* another punch than the cylinder: its plane-boundary reference under the names of the
   * general punch (the a_H names stay, in the same meaning: the plane width of the load) */
  int plane = phys && p->punch.type && !ic_punch_is_cylinder(&p->punch);
  size_t n = 0;
#define PUT(nm, v, pr) (out[n++] = (named){nm, (double)(v), (pr)})
  PUT("alpha0", r->alpha0, p->model != IC_MODEL_WINKLER);
  PUT("beta0", r->beta0, p->model != IC_MODEL_WINKLER);
  PUT("kappa", r->kappa, p->model == IC_MODEL_WINKLER);
  PUT("lam", r->lam, 1);
  PUT("P_over_PH", 1.0 / r->lam, 1);
  PUT("a0_over_aH", r->rho, 1);
  PUT("pstar_max", r->pstar_max, 1);
  PUT("n", r->n, disc);
  PUT("time_s", r->time_s, 1);
  PUT("rcond", r->rcond, disc);
  PUT("a0", r->a0, phys);
  PUT("a_H", r->a_H, phys);
  PUT("P", r->P, phys);
  PUT("P_H", r->P_H, phys);
  PUT("p_max", r->p_max, phys);
  PUT("p_H_max", r->p_H_max, phys);
  PUT("t", p->t, tk);
  PUT("k", p->k, tk);
  PUT("ell", r->ell, tk && layer2);
  PUT("mu", p->mu, phys);
  PUT("lambda", p->lambda, phys);
  PUT("E", p->E, phys);
  PUT("nu", p->nu, phys);
  PUT("R", p->R, phys && !isnan(p->R));
  PUT("time_microgeometry_s", r->time_microgeometry_s, p->averaging);
  PUT("error_estimate.lam", r->est_lam, r->have_estimate);
  PUT("error_estimate.a0", r->est_a0, r->have_estimate && full);
  PUT("error_estimate.p_max", r->est_pmax, r->have_estimate);
  /* only where present: the batch TSV's columns are those of a blank result, a fixed
   * schema that the corpus records (adding columns there changes every batch table) */
  if (plane) {
    PUT("a_plane", r->aH_load, 1);
    PUT("p_plane_max", r->p_H_max, 1);
  }
#undef PUT
  return n;
}

size_t ic_result_collect(const ic_result *r, ic_named *out, size_t cap) {
  named v[40];
  size_t n = collect(r, v);
  if (n > cap) n = cap;
  for (size_t i = 0; i < n; i++) out[i] = v[i];
  return n;
}

int ic_result_get(const ic_result *r, const char *name, double *value) {
  named v[40];
  if (r->status) return r->status;
  size_t n = collect(r, v);
  for (size_t i = 0; i < n; i++)
    if (!strcmp(v[i].name, name)) {
      if (!v[i].present) return IC_ENOTFOUND;
      *value = v[i].value;
      return IC_OK;
    }
  if (!strcmp(name, "kinsol.nonlinear_iterations") && r->have_nonlinear && !r->plan->bracket) {
    *value = (double)r->nl.nni;
    return IC_OK;
  }
  return IC_ENOTFOUND;
}

int ic_result_write(const ic_result *r, FILE *f, ic_format format) {
  if (r->status) return r->status;
  const ic_writer *w = ic_writer_for(format);
  ic_record rec;
  if (ic_record_make(r, w->samples, &rec)) return IC_ENOMEM;
  w->report(f, &rec);
  ic_record_free(&rec);
  return ferror(f) ? IC_EIO : IC_OK;
}

/* Batch mode's output line: the --format=json report in one line, after the caller's
 * members (strings hold no newline: ic_json_string escapes them). */
int ic_report_json_line(const ic_result *r, FILE *f, const char *lead) {
  if (r->status) return r->status;
  ic_record rec;
  if (ic_record_make(r, 0, &rec)) return IC_ENOMEM;
  char open[300];
  snprintf(open, sizeof open, "{%s, ", lead);
  ic_json_report(f, &rec, &(ic_json_layout){open, ", ", "}\n"});
  ic_record_free(&rec);
  return ferror(f) ? IC_EIO : IC_OK;
}
