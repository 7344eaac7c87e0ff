/* src/output/tsv.c — the TSV writer: a solve's pressure table (--format=tsv), a sweep's table,
 * the convergence study and batch lines.  One header line of one-word column names (units
 * appended: ic_header_name), NA where a value is missing. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output/record.h"
#include "util/util.h"

static void num(FILE *f, double v) { ic_put_number(f, v, 0, "NA"); }

static const char *pressure_header(int physical) {
  return physical ? "x_m\tp_Pa\tp_hertz_Pa" : "s\tp_star\tp_star_hertz";
}

/* One sample: position, pressure and, beside it, the plane boundary's (Hertz) pressure for
 * the same load; ten significant digits, as plotting wants them. */
static void put_sample(FILE *f, const ic_pressure_samples *ps, size_t k) {
  ic_put_number(f, ps->x[k], 10, "nan");
  fputc('\t', f);
  ic_put_number(f, ps->p[k], 10, "nan");
  fputc('\t', f);
  ic_put_number(f, ps->p_plane[k], 10, "nan");
}

static void write_report(FILE *f, const ic_record *rec) {
  fprintf(f, "%s\n", pressure_header(rec->physical));
  for (size_t k = 0; k < rec->samples.count; k++) {
    put_sample(f, &rec->samples, k);
    fputc('\n', f);
  }
}

/* ------------------------------------------------------------------ sweeps */

static void put_sweep_header(FILE *f, const ic_sweep_table *t) {
  const ic_record *first = &t->points[0];
  char hb[96];
  for (size_t a = 0; a < t->naxes; a++)
    fprintf(f, "%s%s", a ? "\t" : "",
            ic_header_name(ic_scene_name(t->axes[a].key), ic_scene_key_unit((size_t)t->axes[a].key),
                           hb, sizeof hb));
  for (size_t c = 0; c < first->nvalues; c++)
    if (t->used[c])
      fprintf(f, "\t%s", ic_header_name(first->values[c].name, first->values[c].unit, hb, sizeof hb));
  fputs("\tmethod\twarnings", f);
  if (first->pressure) fprintf(f, "\t%s", pressure_header(first->physical));
  fputc('\n', f);
}

/* A point's line; with pressure samples one line per sample, the point's values repeated. */
static void put_sweep_line(FILE *f, const ic_sweep_table *t, size_t i, size_t k) {
  const ic_record *rec = &t->points[i];
  char vb[64];
  for (size_t a = 0; a < t->naxes; a++) {
    if (a) fputc('\t', f);
    const ic_sweep_axis *ax = &t->axes[a];
    double v = t->swept[i * t->naxes + a];
    if (ax->choice)
      fputs(ic_swept_text(ax, v, vb, sizeof vb), f);
    else
      num(f, v);
  }
  for (size_t c = 0; c < t->points[0].nvalues; c++)
    if (t->used[c]) {
      fputc('\t', f);
      num(f, c < rec->nvalues && rec->values[c].present ? rec->values[c].value : NAN);
    }
  fprintf(f, "\t%s\t%zu", rec->method, rec->nwarnings);
  if (t->points[0].pressure && k < rec->samples.count) {
    fputc('\t', f);
    put_sample(f, &rec->samples, k);
  }
  fputc('\n', f);
}

static void write_sweep(FILE *f, const ic_sweep_table *t) {
  const ic_record *first = &t->points[0];
  size_t lines = first->pressure ? first->samples.count : 1;
  put_sweep_header(f, t);
  for (size_t i = 0; i < t->npoints; i++)
    for (size_t k = 0; k < lines; k++) put_sweep_line(f, t, i, k);
}

/* ------------------------------------------------------------------ convergence study */

static void write_convergence(FILE *f, const ic_convergence_table *t) {
  fputs("method\tn\tvalue\testimate\terror\ttime_s\n", f);
  for (size_t i = 0; i < t->nrows; i++) {
    const ic_convergence_row *r = &t->rows[i];
    fprintf(f, "%s\t%zu\t", r->method, r->n);
    num(f, r->value);
    /* six digits: an estimate, an error and a time need no more */
    const double six[] = {r->estimate, r->error, r->time};
    for (size_t k = 0; k < 3; k++) {
      fputc('\t', f);
      ic_put_number(f, six[k], 6, "nan");
    }
    fputc('\n', f);
  }
}

/* The report is the pressure table, sampled whether or not output.pressure lists it. */
const ic_writer ic_writer_tsv = {"tsv", IC_FORMAT_TSV, 1, write_report, write_sweep, write_convergence};

/* ------------------------------------------------------------------ batch lines */

/* The named values of every result kind, so that one header fits every line: those a
 * blank result lists (ic_result_collect names them all, present or not). */
static size_t batch_names(ic_named *names, size_t cap) {
  ic_result *blank = calloc(1, sizeof *blank);
  if (!blank) return 0;
  size_t n = ic_result_collect(blank, names, cap);
  free(blank);
  return n;
}

size_t ic_tsv_batch_columns(void) {
  ic_named v[IC_RECORD_MAX_VALUES];
  return batch_names(v, IC_RECORD_MAX_VALUES);
}

void ic_tsv_batch_header(FILE *f) {
  ic_named v[IC_RECORD_MAX_VALUES];
  size_t n = batch_names(v, IC_RECORD_MAX_VALUES);
  fputs("problem\tmodel\tmethod", f);
  for (size_t i = 0; i < n; i++) fprintf(f, "\t%s", v[i].name);
  fputs("\twarnings", f);
}

/* problem, model, method, the values (NA where absent), the warning count */
void ic_tsv_batch_values(FILE *f, const ic_record *rec) {
  fprintf(f, "%s\t%s\t%s", rec->problem, rec->model, rec->method);
  for (size_t i = 0; i < rec->nvalues; i++) {
    fputc('\t', f);
    num(f, rec->values[i].present ? rec->values[i].value : NAN);
  }
  fprintf(f, "\t%zu", rec->nwarnings);
}
