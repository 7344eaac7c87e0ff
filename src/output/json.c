/* src/output/json.c — the JSON writer: a solve's report (--format=json, and as one line in
 * batch mode), a sweep's table and the convergence study.  Numbers: ic_put_number, null
 * where there is none; strings: ic_json_string. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output/record.h"
#include "util/util.h"

static const struct {
  unsigned bit;
  const char *name;
} stage_names[] = {
    {IC_STAGE_SCENE, "scene"},
    {IC_STAGE_MICROGEOMETRY, "microgeometry"},
    {IC_STAGE_PARAMETERS, "parameters"},
    {IC_STAGE_HERTZ, "hertz"},
    {IC_STAGE_DISCRETISATION, "discretisation"},
    {IC_STAGE_LINEAR, "linear-solve"},
    {IC_STAGE_NEWTON, "newton"},
    {IC_STAGE_BRACKET, "bracket"},
    {IC_STAGE_CHECKS, "checks"},
    {IC_STAGE_REPORT, "report"},
};

static void num(FILE *f, double v) { ic_put_number(f, v, 0, "null"); }

/* "key": value members of the scalar values; the dotted ones (error_estimate.lam) go
 * into their own object. */
static void put_values(FILE *f, const ic_record *rec, const char *sep) {
  for (size_t i = 0; i < rec->nvalues; i++) {
    const ic_field *v = &rec->values[i];
    if (!v->present || strchr(v->name, '.')) continue;
    fprintf(f, "%s\"%s\": ", sep, v->name);
    num(f, v->value);
  }
  if (!rec->have_level) fprintf(f, "%s\"n\": null", sep);
  if (rec->contact) fprintf(f, "%s\"contact\": \"%s\"", sep, rec->contact);
  fprintf(f, "%s\"error_estimate\": ", sep);
  if (!rec->have_estimate) {
    fputs("null", f);
    return;
  }
  /* the estimates the kind reports, in the record's order: lam, a0 (full problem), p_max or
   * complete contact's edge coefficient and p_centre, the asymmetric contact's centre and tilt */
  const char *pre = "error_estimate.", *open = "{";
  for (size_t i = 0; i < rec->nvalues; i++) {
    const ic_field *v = &rec->values[i];
    if (!v->present || strncmp(v->name, pre, strlen(pre))) continue;
    fprintf(f, "%s\"%s\": ", open, v->name + strlen(pre));
    num(f, v->value);
    open = ", ";
  }
  fputs(*open == '{' ? "{}" : "}", f);
}

static void put_solver(FILE *f, const ic_record *rec, const char *sep) {
  const ic_nonlinear_stats *nl = &rec->nl;
  if (rec->averaging) {
    fprintf(f, "%s\"averages\": {\"a\": ", sep);
    num(f, rec->avg.a);
    fputs(", \"a_hp\": ", f);
    num(f, rec->avg.a_hp);
    fputs(", \"a_hp2\": ", f);
    num(f, rec->avg.a_hp2);
    fputs(", \"a33\": ", f);
    num(f, rec->avg.a33);
    fputs("}", f);
  }
  if (rec->kinsol) {
    fprintf(f,
            "%s\"kinsol\": {\"nonlinear_iterations\": %ld, \"linear_iterations\": %ld, "
            "\"preconditioner_setups\": %ld, \"function_evaluations\": %ld, \"residual_norm\": ",
            sep, nl->nni, nl->nli, nl->npe, nl->nfe);
    ic_put_number(f, nl->fnorm, 6, "null");
    fprintf(f, ", \"flag\": %d, \"continuation\": %s, \"continuation_steps\": %d, "
            "\"brent_polish\": %s}", nl->flag, nl->continuation_steps ? "true" : "false",
            nl->continuation_steps, nl->polished ? "true" : "false");
  }
  if (rec->bracket) fprintf(f, "%s\"bracket\": {\"iterations\": %d}", sep, nl->bracket_iterations);
  fprintf(f, "%s\"stages\": [", sep);
  int first = 1;
  for (size_t i = 0; i < sizeof stage_names / sizeof *stage_names; i++)
    if (rec->stages & stage_names[i].bit) {
      fprintf(f, "%s\"%s\"", first ? "" : ", ", stage_names[i].name);
      first = 0;
    }
  fputs("]", f);
}

/* [[a0, b0], [a1, b1], ...] */
static void put_pairs(FILE *f, const double *a, const double *b, size_t n) {
  fputc('[', f);
  for (size_t i = 0; i < n; i++) {
    fputs(i ? ", [" : "[", f);
    num(f, a[i]);
    fputs(", ", f);
    num(f, b[i]);
    fputc(']', f);
  }
  fputc(']', f);
}

static void put_list(FILE *f, const double *a, size_t n) {
  fputc('[', f);
  for (size_t i = 0; i < n; i++) {
    fputs(i ? ", " : "", f);
    num(f, a[i]);
  }
  fputc(']', f);
}

/* Single solves give the nondimensional samples [s, p*], and for a physical scene the same
 * points in SI units, as the TSV table gives them. */
static void put_pressure(FILE *f, const ic_record *rec, const char *sep) {
  const ic_pressure_samples *ps = &rec->samples;
  fprintf(f, "%s\"pressure\": ", sep);
  put_pairs(f, ps->s, ps->pstar, ps->count);
  if (!rec->physical) return;
  fprintf(f, "%s\"pressure_physical\": {\"x_m\": ", sep);
  put_list(f, ps->x, ps->count);
  fputs(", \"p_Pa\": ", f);
  put_list(f, ps->p, ps->count);
  fputs("}", f);
}

void ic_json_report(FILE *f, const ic_record *rec, const ic_json_layout *layout) {
  const char *sep = layout->sep;
  fprintf(f, "%s\"problem\": \"%s\"%s\"model\": \"%s\"%s\"method\": ", layout->open,
          rec->problem, sep, rec->model, sep);
  ic_json_string(f, rec->method);
  put_values(f, rec, sep);
  put_solver(f, rec, sep);
  fprintf(f, "%s\"warnings\": [", sep);
  for (size_t i = 0; i < rec->nwarnings; i++) {
    if (i) fputs(", ", f);
    ic_json_string(f, rec->warnings[i]);
  }
  fputs("]", f);
  if (rec->pressure && rec->samples.count) put_pressure(f, rec, sep);
  fputs(layout->close, f);
}

/* ------------------------------------------------------------------ sweeps */

static void put_swept(FILE *f, const ic_sweep_axis *ax, double v) {
  char buf[64];
  if (ax->choice)
    ic_json_string(f, ic_swept_text(ax, v, buf, sizeof buf));
  else
    num(f, v);
}

/* JSON keys stay the names of ic_result_get; their units are listed once. */
static void put_units(FILE *f, const ic_sweep_table *t) {
  const ic_record *first = &t->points[0];
  int nu = 0;
  fputs("\"units\": {", f);
  for (size_t a = 0; a < t->naxes; a++) {
    const char *unit = ic_scene_key_unit((size_t)t->axes[a].key);
    if (*unit) fprintf(f, "%s\"%s\": \"%s\"", nu++ ? ", " : "", ic_scene_name(t->axes[a].key), unit);
  }
  for (size_t c = 0; c < first->nvalues; c++)
    if (t->used[c] && *first->values[c].unit)
      fprintf(f, "%s\"%s\": \"%s\"", nu++ ? ", " : "", first->values[c].name, first->values[c].unit);
  fputs("}", f);
}

/* A sweep point's pressure samples are in the table's units, [x, p]. */
static void put_sweep_point(FILE *f, const ic_sweep_table *t, size_t i) {
  const ic_record *rec = &t->points[i];
  fputs("  {", f);
  for (size_t a = 0; a < t->naxes; a++) {
    fprintf(f, "%s\"%s\": ", a ? ", " : "", ic_scene_name(t->axes[a].key));
    put_swept(f, &t->axes[a], t->swept[i * t->naxes + a]);
  }
  for (size_t c = 0; c < rec->nvalues; c++)
    if (rec->values[c].present) {
      fprintf(f, ", \"%s\": ", rec->values[c].name);
      num(f, rec->values[c].value);
    }
  fputs(", \"method\": ", f);
  ic_json_string(f, rec->method);
  fprintf(f, ", \"warnings\": %zu", rec->nwarnings);
  char *joined = ic_record_warnings_joined(rec);
  if (joined) {
    fputs(", \"warning\": ", f);
    ic_json_string(f, joined);
    free(joined);
  }
  if (t->points[0].pressure && rec->samples.count) {
    fputs(", \"pressure\": ", f);
    put_pairs(f, rec->samples.x, rec->samples.p, rec->samples.count);
  }
  fprintf(f, "}%s\n", i + 1 < t->npoints ? "," : "");
}

static void write_sweep(FILE *f, const ic_sweep_table *t) {
  fprintf(f, "{\"problem\": \"%s\", ", t->points[0].problem);
  put_units(f, t);
  fputs(", \"rows\": [\n", f);
  for (size_t i = 0; i < t->npoints; i++) put_sweep_point(f, t, i);
  fputs("]}\n", f);
}

/* ------------------------------------------------------------------ convergence study */

static void write_convergence(FILE *f, const ic_convergence_table *t) {
  fputs("{\"reference\": {\"method\": ", f);
  ic_json_string(f, t->reference.method);
  fprintf(f, ", \"n\": %zu, \"value\": ", t->reference.n);
  num(f, t->reference.value);
  fputs("},\n \"rows\": [\n", f);
  for (size_t i = 0; i < t->nrows; i++) {
    const ic_convergence_row *r = &t->rows[i];
    fputs("  {\"method\": ", f);
    ic_json_string(f, r->method);
    fprintf(f, ", \"n\": %zu, \"value\": ", r->n);
    num(f, r->value);
    /* an estimate the solve did not give is null (JSON has no NaN) */
    fputs(", \"estimate\": ", f);
    ic_put_number(f, r->estimate, 6, "null");
    fputs(", \"error\": ", f);
    ic_put_number(f, r->error, 6, "null");
    fputs(", \"time_s\": ", f);
    ic_put_number(f, r->time, 6, "null");
    fprintf(f, "}%s\n", i + 1 < t->nrows ? "," : "");
  }
  fputs(" ]}\n", f);
}

static void write_report(FILE *f, const ic_record *rec) {
  ic_json_report(f, rec, &(ic_json_layout){"{\n  ", ",\n  ", "\n}\n"});
}

const ic_writer ic_writer_json = {"json", IC_FORMAT_JSON, 0, write_report, write_sweep, write_convergence};
