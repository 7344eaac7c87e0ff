/* tests/test_record.c — the result record and the writers (src/output/record.h): the record holds
 * ic_result_get's values with their units; its plane-boundary (Hertz) column is Hertz's law;
 * a warning's control characters and quotes come out escaped the same way in a report, a
 * batch line and a sweep table (one escaper); a batch line is the report in one line; a
 * sweep's TSV samples are the single report's. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "batch/batch.h"
#include "output/record.h"
#include "tap.h"

static ic_result *solve(const char *const *kv) {
  ic_scene *sc;
  ic_result *r = NULL;
  if (ic_scene_new(&sc)) return NULL;
  if (ic_scene_load_default(sc)) {
    ic_scene_free(sc);
    return NULL;
  }
  for (; *kv; kv += 2) ic_scene_set(sc, kv[0], kv[1]);
  if (ic_solve(sc, &r)) {
    ic_result_free(r);
    r = NULL;
  }
  ic_scene_free(sc);
  return r;
}

static char *write_mem(void (*fn)(FILE *, const void *), const void *arg) {
  char *buf = NULL;
  size_t len = 0;
  FILE *m = open_memstream(&buf, &len);
  if (!m) return NULL;
  fn(m, arg);
  fclose(m);
  return buf;
}

static void report_json(FILE *f, const void *rec) { ic_writer_json.report(f, rec); }
static void report_tsv(FILE *f, const void *rec) { ic_writer_tsv.report(f, rec); }
static void sweep_json(FILE *f, const void *t) { ic_writer_json.sweep(f, t); }
static void sweep_tsv(FILE *f, const void *t) { ic_writer_tsv.sweep(f, t); }

static void check_values(const ic_result *r, const ic_record *rec, const char *what) {
  int same = rec->nvalues > 0;
  for (size_t i = 0; i < rec->nvalues; i++) {
    double v;
    const ic_field *fl = &rec->values[i];
    int got = ic_result_get(r, fl->name, &v) == IC_OK;
    if (got != fl->present || (got && v != fl->value)) same = 0;
  }
  tap_ok(same, "%s: the record's values are ic_result_get's", what);
}

static void check_plane_column(const ic_record *rec, int physical, const char *what) {
  double worst = 0;
  const ic_pressure_samples *ps = &rec->samples;
  double aH = ic_record_value(rec, "a_H"), pH = ic_record_value(rec, "p_H_max");
  for (size_t i = 0; i < ps->count; i++) {
    double u = physical ? ps->x[i] / aH : ps->s[i];
    double want = (physical ? pH : 2.0 / M_PI) * sqrt(fmax(0.0, 1.0 - u * u));
    double scale = physical ? pH : 1.0;
    worst = fmax(worst, fabs(ps->p_plane[i] - want) / scale);
  }
  tap_ok(ps->count > 2 && worst < 1e-14, "%s: plane-boundary column is Hertz's law (%zu samples, %.1e)",
         what, ps->count, worst);
}

/* "{\n  a,\n  b\n}\n" with the lead: "{lead, a, b}\n" */
static int is_one_line_of(const char *line, const char *report, const char *lead) {
  size_t n = strlen(report) + strlen(lead) + 8, o = 0;
  char *want = malloc(n);
  if (!want) return 0;
  o += (size_t)snprintf(want, n, "{%s, ", lead);
  for (const char *p = report + 4; *p; p++) {
    if (!strncmp(p, ",\n  ", 4)) want[o++] = ',', want[o++] = ' ', p += 3;
    else if (!strcmp(p, "\n}\n")) break;
    else want[o++] = *p;
  }
  want[o++] = '}', want[o++] = '\n', want[o] = '\0';
  int same = !strcmp(line, want);
  free(want);
  return same;
}

int main(void) {
  static const char *const nd[] = {"model.alpha0", "0.3", "model.beta0", "2", "output.pressure",
                                   "yes", "output.points", "9", NULL};
  static const char *const ph[] = {"output.pressure", "yes", "output.points", "7", NULL};
  ic_result *rn = solve(nd), *rp = solve(ph);
  tap_ok(rn && rp, "the nondimensional and the physical scene solve");
  if (!rn || !rp) return tap_done();
  {
    /* a blank result lists every name (the batch header): fewer than the bound, or the last
     * names would be dropped */
    ic_named v[IC_RESULT_NVALUES];
    ic_result *blank = calloc(1, sizeof *blank);
    size_t nb = blank ? ic_result_collect(blank, v, IC_RESULT_NVALUES) : 0;
    free(blank);
    tap_ok(nb > 0 && nb < IC_RESULT_NVALUES, "a result lists %zu names, below IC_RESULT_NVALUES = %d", nb,
           (int)IC_RESULT_NVALUES);
  }
  ic_result_warn(rn, "tab\there \"quoted\" \\ and \x01");
  ic_record a, b;
  tap_ok(!ic_record_make(rn, 0, &a) && !ic_record_make(rp, 0, &b), "records made");
  check_values(rn, &a, "nondimensional");
  check_values(rp, &b, "physical");
  const char *a0_unit = "?";
  for (size_t i = 0; i < b.nvalues; i++)
    if (!strcmp(b.values[i].name, "a0")) a0_unit = b.values[i].unit;
  tap_ok(!strcmp(ic_value_unit("k"), "Pa/m") && !strcmp(a0_unit, "m"), "units: k in Pa/m, a0 in m");
  check_plane_column(&a, 0, "nondimensional");
  check_plane_column(&b, 1, "physical");

  static const char escaped[] = "\"tab\\u0009here \\\"quoted\\\" \\\\ and \\u0001\"";
  char *report = write_mem(report_json, &a), *line = NULL, *sweep = NULL;
  size_t len = 0;
  FILE *m = open_memstream(&line, &len);
  if (m) ic_report_json_line(rn, m, "\"id\": 7", NULL), fclose(m);
  ic_sweep_axis ax = {.key = 0, .count = 1};
  double swept = 1;
  int used[IC_RECORD_MAX_VALUES];
  for (size_t i = 0; i < IC_RECORD_MAX_VALUES; i++) used[i] = i < a.nvalues && a.values[i].present;
  ic_sweep_table t = {&ax, 1, 1, &swept, &a, used};
  sweep = write_mem(sweep_json, &t);
  tap_ok(report && strstr(report, escaped), "report: the warning escaped");
  tap_ok(line && strstr(line, escaped), "batch line: the warning escaped the same way");
  tap_ok(sweep && strstr(sweep, escaped + 1) && strstr(sweep, "\"warning\": \"tab\\u0009"),
         "sweep table: the warning escaped the same way");
  tap_ok(report && line && is_one_line_of(line, report, "\"id\": 7"), "a batch line is the report in one line");

  char *single = write_mem(report_tsv, &b), *table;
  ic_sweep_table tb = {&ax, 1, 1, &swept, &b, used};
  table = write_mem(sweep_tsv, &tb);
  int same = single && table;
  const char *p = single, *q = table;
  size_t lines = 0;
  for (; same && (p = strchr(p, '\n')) && (q = strchr(q, '\n')); lines++) {
    p++, q++;
    if (!*p) break;
    size_t pl = strcspn(p, "\n"), ql = strcspn(q, "\n");
    same = ql > pl && !strncmp(q + ql - pl, p, pl) && q[ql - pl - 1] == '\t';
  }
  tap_ok(same && lines == b.samples.count, "sweep TSV samples (with the Hertz column) are the single report's");
  free(report), free(line), free(sweep), free(single), free(table);
  ic_record_free(&a), ic_record_free(&b);
  ic_result_free(rn), ic_result_free(rp);
  return tap_done();
}
