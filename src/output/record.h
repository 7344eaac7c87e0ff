/* src/output/record.h — the record of a solve's outputs (record.c) and the writers of its formats
 * (output/text.c, output/json.c, output/tsv.c).
 *
 * A record is built once from an ic_result and holds everything a report prints: the named
 * values in report order with their units, the method, the warnings, the pressure samples
 * with the plane-boundary (Hertz) pressure beside them, and the solver's counters.  It owns
 * its memory, so a sweep keeps one per point after freeing the results.  Single solves,
 * sweeps, the convergence study and batch lines all print through the writers below: one
 * writer per format, one number formatter (ic_put_number), one JSON escaper (ic_json_string).
 */
#ifndef IC_RECORD_H
#define IC_RECORD_H

#include <stddef.h>
#include <stdio.h>

#include "result/result.h"

enum { IC_RECORD_MAX_VALUES = IC_RESULT_NVALUES };

typedef struct {
  const char *name; /* ic_result_get's name */
  const char *unit; /* SI unit ("" for dimensionless values and for time_s, which carries it) */
  double value;
  int present; /* this scene produced it */
} ic_field;

/* Pressure samples at points equally spaced over the contact, s = x/a0 in [-1, 1]. */
typedef struct {
  size_t count;
  double *s, *pstar; /* nondimensional: s and p* = p a0 / P */
  /* the tables' units: x (m) and p (Pa) for a physical scene, else s and p*; p_plane is the
   * plane-boundary (Hertz) pressure for the same load in the same units */
  double *x, *p, *p_plane;
} ic_pressure_samples;

typedef struct {
  const char *problem, *model; /* "full"/"simplified"; "hertz"/"winkler"/"two-parameter" */
  char method[16];             /* the scheme that ran (ic_result_method) */
  int model_id;                /* IC_MODEL_* */
  int full, physical, averaging;
  const char *contact; /* NULL, or the kind of contact the reports name ("complete") */
  const char *plane_label; /* "Hertz" for the cylinder, "plane" for another punch (a_H's meaning) */
  ic_field values[IC_RECORD_MAX_VALUES];
  size_t nvalues;
  /* the discretised solve (have_level) and its error estimate */
  int have_level, have_estimate;
  size_t n;
  double s_max, tol; /* where p* peaks; the tolerance asked for */
  unsigned stages;
  mg_averages avg;
  int kinsol, bracket; /* which nonlinear counters nl holds */
  ic_nonlinear_stats nl;
  char **warnings;
  size_t nwarnings;
  int pressure; /* output.pressure: the reports list the samples */
  ic_pressure_samples samples;
} ic_record;

/* The record of a successful result (r->status == IC_OK), with its pressure samples when
 * output.pressure asks for them or `samples` does (the TSV report is the pressure table);
 * IC_ENOMEM leaves it empty. */
int ic_record_make(const ic_result *r, int samples, ic_record *rec);
void ic_record_free(ic_record *rec);
/* A named value the scene produced (NAN: no such name, or not produced by this scene). */
double ic_record_value(const ic_record *rec, const char *name);
/* The SI unit of a named value ("" if it has none). */
const char *ic_value_unit(const char *name);
/* "; "-joined warnings, malloc'd (NULL: none or out of memory). */
char *ic_record_warnings_joined(const ic_record *rec);

/* ------------------------------------------------------------------ shared primitives */

/* The one number formatter: v with `digits` significant digits, or (digits == 0) the
 * shortest decimal that reads back as the same double; `missing` for NaN and infinities. */
void ic_put_number(FILE *f, double v, int digits, const char *missing);
/* A column header: the name with its unit appended, "/" spelt "_per_" so that the header
 * stays one word for awk, gnuplot and R ("P_N_per_m", "k_Pa_per_m"). */
const char *ic_header_name(const char *name, const char *unit, char *buf, size_t len);

/* A sweep: every point's swept values (row-major, naxes per point) and record. */
typedef struct {
  const ic_sweep_axis *axes;
  size_t naxes, npoints;
  const double *swept;
  const ic_record *points;
  const int *used; /* per value of the first record: present in any point */
} ic_sweep_table;
/* A swept value as the user would write it: a choice's word, or the shortest decimal that
 * reads back as the same number. */
const char *ic_swept_text(const ic_sweep_axis *ax, double v, char *buf, size_t len);

/* One row of the convergence study: the quantity at one method and n. */
typedef struct {
  char method[16];
  size_t n;
  double value, estimate, error, time;
} ic_convergence_row;
typedef struct {
  ic_convergence_row reference;
  const ic_convergence_row *rows;
  size_t nrows;
} ic_convergence_table;

/* ------------------------------------------------------------------ the writers */

/* One writer per format, GSL-style: adding a format is adding an output/<format>.c with its
 * table and a line in ic_writers (record.c). */
typedef struct {
  const char *name; /* the format's name (--format's word, ic_format_from_name) */
  ic_format format;
  int samples; /* its report lists the pressure samples even without output.pressure */
  void (*report)(FILE *f, const ic_record *rec);
  void (*sweep)(FILE *f, const ic_sweep_table *t);
  void (*convergence)(FILE *f, const ic_convergence_table *t);
} ic_writer;
extern const ic_writer ic_writer_text, ic_writer_json, ic_writer_tsv;
/* Every writer, NULL-terminated; the writer of a format (the text writer for an unknown one). */
extern const ic_writer *const ic_writers[];
const ic_writer *ic_writer_for(ic_format format);

/* JSON: the layout of a report: "{\n  ", ",\n  ", "\n}\n" for --format=json, and for a batch
 * line "{<the caller's members>, ", ", ", "}\n". */
typedef struct {
  const char *open, *sep, *close;
} ic_json_layout;
void ic_json_report(FILE *f, const ic_record *rec, const ic_json_layout *layout);

/* Batch TSV: the header, and one line's values (the fields of every result kind). */
void ic_tsv_batch_header(FILE *f);
void ic_tsv_batch_values(FILE *f, const ic_record *rec);
size_t ic_tsv_batch_columns(void);

/* The --format=json report of a successful solve as one line: "{", lead (the
 * caller's first members, e.g. "\"id\": 7"), the report's members, "}\n". */
int ic_report_json_line(const ic_result *r, FILE *f, const char *lead, const char *tail);

#endif
