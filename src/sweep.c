/* src/sweep.c — parameter sweeps: the grid of all combinations of the sweep axes,
 * solved in order, each point warm-started from its predecessor (continuation in
 * the swept parameter), written as one table once every point has succeeded. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "result.h"
#include "util.h"

enum { MAX_COLS = 40 };

typedef struct {
  double swept[IC_MAX_SWEEPS];
  ic_named vals[MAX_COLS];
  size_t nvals;
  double *s, *p; /* pressure samples (plan.pressure), physical or nondimensional */
  double *ph;    /* Hertz pressure beside it (physical) */
  char *warnings; /* the point's warnings, "; "-joined (NULL: none) */
  size_t nwarnings;
  char method[16]; /* the scheme that produced the row (solver.method = auto decides per point) */
} row;

static void free_rows(row *rows, size_t n) {
  for (size_t i = 0; i < n; i++) free(rows[i].s), free(rows[i].p), free(rows[i].ph), free(rows[i].warnings);
  free(rows);
}

/* A swept value as the user would write it: a choice's word, or the shortest decimal
 * that reads back as the same number. */
static const char *swept_text(const ic_sweep_axis *ax, double v, char *buf, size_t len) {
  if (ax->choice) {
    const char *w = ic_scene_choice_name(ax->key, (int)v);
    snprintf(buf, len, "%s", w ? w : "?");
  } else
    ic_format_double(buf, len, v);
  return buf;
}

/* SI units of the named values (the rest are dimensionless or carry theirs: time_s). */
static const char *value_unit(const char *name) {
  static const struct {
    const char *name, *unit;
  } u[] = {{"a0", "m"},      {"a_H", "m"},       {"P", "N/m"},     {"P_H", "N/m"},
           {"p_max", "Pa"},  {"p_H_max", "Pa"},  {"t", "N/m"},     {"k", "Pa/m"},
           {"ell", "m"},     {"mu", "Pa"},       {"lambda", "Pa"}, {"E", "Pa"},
           {"R", "m"}};
  for (size_t i = 0; i < sizeof u / sizeof *u; i++)
    if (!strcmp(u[i].name, name)) return u[i].unit;
  return "";
}

/* A column header: the name with its unit appended, "/" spelt "_per_" so that the
 * header stays one word for awk, gnuplot and R ("P_N_per_m", "k_Pa_per_m"). */
static const char *header_name(const char *name, const char *unit, char *buf, size_t len) {
  size_t n = (size_t)snprintf(buf, len, "%s", name);
  if (!*unit) return buf;
  const char *u = unit;
  if (!strncmp(u, "1/", 2)) u++; /* "1/m": "_per_m" */
  else if (n < len) n += (size_t)snprintf(buf + n, len - n, "_");
  for (; *u && n < len; u++)
    n += (size_t)snprintf(buf + n, len - n, "%s", *u == '/' ? "_per_" : (char[]){*u, '\0'});
  return buf;
}

static const char *key_unit(ic_key k) { return ic_scene_key_unit((size_t)k); }

static int solve_point(const ic_scene *sc, size_t idx, const ic_hint *hint, row *rw,
                       ic_result **res, char *msg, size_t msglen) {
  ic_scene *c;
  int st = ic_scene_clone(sc, &c);
  if (st) return st;
  size_t rest = idx;
  char where[512] = "";
  size_t wl = 0;
  for (size_t a = sc->nsweeps; a-- > 0;) { /* the last axis runs fastest */
    const ic_sweep_axis *ax = &sc->sweeps[a];
    size_t i = rest % ax->count;
    rest /= ax->count;
    rw->swept[a] = ax->values[i];
  }
  for (size_t a = 0; a < sc->nsweeps && st == IC_OK; a++) {
    char text[64];
    swept_text(&sc->sweeps[a], rw->swept[a], text, sizeof text);
    st = ic_scene_set_origin(c, ic_scene_name(sc->sweeps[a].key), text, sc->sweeps[a].where);
    if (wl < sizeof where)
      wl += (size_t)snprintf(where + wl, sizeof where - wl, "%s%s = %s", a ? ", " : "",
                             ic_scene_name(sc->sweeps[a].key), text);
  }
  if (st) {
    snprintf(msg, msglen, "sweep point %zu (%s): %s", idx + 1, where, ic_scene_message(c));
    ic_scene_free(c);
    return st;
  }
  ic_result *r = NULL;
  st = ic_solve_hinted(c, hint, NULL, &r);
  if (st && st != IC_ENOMEM && hint) { /* the neighbour's start may mislead: start afresh */
    ic_result_free(r);
    r = NULL;
    st = ic_solve_hinted(c, NULL, NULL, &r);
  }
  ic_scene_free(c);
  if (st) {
    snprintf(msg, msglen, "sweep point %zu (%s): %s", idx + 1, where,
             r ? ic_result_message(r) : "out of memory");
    ic_result_free(r);
    return st;
  }
  rw->nvals = ic_result_collect(r, rw->vals, MAX_COLS);
  snprintf(rw->method, sizeof rw->method, "%s", ic_result_method(r));
  rw->nwarnings = ic_result_warning_count(r);
  if (rw->nwarnings) {
    size_t len = 1;
    for (size_t w = 0; w < rw->nwarnings; w++) len += strlen(ic_result_warning(r, w)) + 2;
    if ((rw->warnings = malloc(len))) {
      rw->warnings[0] = '\0';
      for (size_t w = 0; w < rw->nwarnings; w++) {
        if (w) strcat(rw->warnings, "; ");
        strcat(rw->warnings, ic_result_warning(r, w));
      }
    }
  }
  *res = r;
  return IC_OK;
}

static void sample_pressure(const ic_result *r, row *rw) {
  size_t np = r->plan->points;
  rw->s = malloc(np * sizeof(double));
  rw->p = malloc(np * sizeof(double));
  rw->ph = malloc(np * sizeof(double));
  if (!rw->s || !rw->p || !rw->ph) return;
  for (size_t i = 0; i < np; i++) {
    double s = -1.0 + 2.0 * (double)i / (double)(np - 1), ps;
    ic_result_pressure(r, s, &ps);
    if (r->plan->physical) {
      double x = s * r->a0, u = x / r->aH_load;
      rw->s[i] = x;
      rw->p[i] = ps * r->P / r->a0;
      rw->ph[i] = fabs(u) < 1 ? r->p_H_max * sqrt(1.0 - u * u) : 0.0;
    } else {
      rw->s[i] = s;
      rw->p[i] = ps;
      rw->ph[i] = fabs(s) < 1 ? 2.0 / M_PI * sqrt(1.0 - s * s) : 0.0;
    }
  }
}

static void put_num(FILE *f, double v, int json) {
  char buf[32];
  if (isfinite(v))
    fputs(ic_format_double(buf, sizeof buf, v), f);
  else
    fputs(json ? "null" : "NA", f);
}

static void put_swept(FILE *f, const ic_sweep_axis *ax, double v, int json) {
  char buf[64];
  if (ax->choice && json)
    fprintf(f, "\"%s\"", swept_text(ax, v, buf, sizeof buf));
  else if (ax->choice)
    fputs(swept_text(ax, v, buf, sizeof buf), f);
  else
    put_num(f, v, json);
}

int ic_sweep_write(const ic_scene *sc, FILE *f, ic_format format, ic_progress_fn progress,
                   void *data, char *msg, size_t msglen) {
  if (sc->nsweeps == 0) {
    snprintf(msg, msglen, "no sweep axes: give --sweep section.key=LIST or a [sweep] section");
    return IC_EINVAL;
  }
  size_t total = 1;
  for (size_t a = 0; a < sc->nsweeps; a++) total *= sc->sweeps[a].count;
  row *rows = calloc(total, sizeof *rows);
  if (!rows) return IC_ENOMEM;
  ic_hint hint = {0};
  int have_hint = 0, st = IC_OK, pressure = 0, physical = 0;
  char problem[16] = "", model[16] = "";
  size_t points = 0;
  for (size_t i = 0; i < total; i++) {
    ic_result *r = NULL;
    st = solve_point(sc, i, have_hint ? &hint : NULL, &rows[i], &r, msg, msglen);
    if (st) break;
    hint.rho = r->rho;
    hint.n = r->have_level ? r->n_prev : 0; /* one step below: n may also decrease */
    hint.disc = r->scheme;
    have_hint = 1;
    if (i == 0) {
      pressure = r->plan->pressure, physical = r->plan->physical, points = r->plan->points;
      snprintf(problem, sizeof problem, "%s", r->plan->problem == IC_PROBLEM_FULL ? "full" : "simplified");
    }
    snprintf(model, sizeof model, "%s",
             r->plan->model == IC_MODEL_HERTZ ? "hertz" : r->plan->model == IC_MODEL_WINKLER ? "winkler" : "two-parameter");
    if (pressure) sample_pressure(r, &rows[i]);
    ic_result_free(r);
    if (progress) progress(i + 1, total, data);
  }
  if (st) {
    free_rows(rows, total);
    return st;
  }
  /* columns: every named value present in any row, in report order */
  const ic_named *names = rows[0].vals;
  size_t ncols = rows[0].nvals;
  int used[MAX_COLS] = {0};
  for (size_t i = 0; i < total; i++)
    for (size_t c = 0; c < rows[i].nvals && c < ncols; c++) used[c] |= rows[i].vals[c].present;
  if (format == IC_FORMAT_JSON) {
    /* JSON keys stay the names of ic_result_get; their units are listed once */
    fprintf(f, "{\"problem\": \"%s\", \"units\": {", problem);
    int nu = 0;
    for (size_t a = 0; a < sc->nsweeps; a++)
      if (*key_unit(sc->sweeps[a].key))
        fprintf(f, "%s\"%s\": \"%s\"", nu++ ? ", " : "", ic_scene_name(sc->sweeps[a].key),
                key_unit(sc->sweeps[a].key));
    for (size_t c = 0; c < ncols; c++)
      if (used[c] && *value_unit(names[c].name))
        fprintf(f, "%s\"%s\": \"%s\"", nu++ ? ", " : "", names[c].name, value_unit(names[c].name));
    fputs("}, \"rows\": [\n", f);
    for (size_t i = 0; i < total; i++) {
      fputs("  {", f);
      for (size_t a = 0; a < sc->nsweeps; a++) {
        fprintf(f, "%s\"%s\": ", a ? ", " : "", ic_scene_name(sc->sweeps[a].key));
        put_swept(f, &sc->sweeps[a], rows[i].swept[a], 1);
      }
      for (size_t c = 0; c < ncols; c++)
        if (rows[i].vals[c].present) {
          fprintf(f, ", \"%s\": ", rows[i].vals[c].name);
          put_num(f, rows[i].vals[c].value, 1);
        }
      fprintf(f, ", \"method\": \"%s\", \"warnings\": %zu", rows[i].method, rows[i].nwarnings);
      if (rows[i].warnings) {
        fputs(", \"warning\": ", f);
        ic_json_string(f, rows[i].warnings);
      }
      if (pressure && rows[i].s) {
        fputs(", \"pressure\": [", f);
        for (size_t k = 0; k < points; k++) fprintf(f, "%s[%.17g, %.17g]", k ? ", " : "", rows[i].s[k], rows[i].p[k]);
        fputs("]", f);
      }
      fprintf(f, "}%s\n", i + 1 < total ? "," : "");
    }
    fputs("]}\n", f);
  } else if (format == IC_FORMAT_TSV) {
    char hb[96];
    for (size_t a = 0; a < sc->nsweeps; a++)
      fprintf(f, "%s%s", a ? "\t" : "",
              header_name(ic_scene_name(sc->sweeps[a].key), key_unit(sc->sweeps[a].key), hb, sizeof hb));
    for (size_t c = 0; c < ncols; c++)
      if (used[c]) fprintf(f, "\t%s", header_name(names[c].name, value_unit(names[c].name), hb, sizeof hb));
    fputs("\tmethod\twarnings", f);
    if (pressure) fputs(physical ? "\tx_m\tp_Pa\tp_hertz_Pa" : "\ts\tp_star\tp_star_hertz", f);
    fputc('\n', f);
    for (size_t i = 0; i < total; i++)
      for (size_t k = 0; k < (pressure ? points : 1); k++) {
        for (size_t a = 0; a < sc->nsweeps; a++) {
          if (a) fputc('\t', f);
          put_swept(f, &sc->sweeps[a], rows[i].swept[a], 0);
        }
        for (size_t c = 0; c < ncols; c++)
          if (used[c]) {
            fputc('\t', f);
            put_num(f, rows[i].vals[c].present ? rows[i].vals[c].value : NAN, 0);
          }
        fprintf(f, "\t%s\t%zu", rows[i].method, rows[i].nwarnings);
        if (pressure && rows[i].s) fprintf(f, "\t%.10g\t%.10g\t%.10g", rows[i].s[k], rows[i].p[k], rows[i].ph[k]);
        fputc('\n', f);
      }
  } else {
    /* one format per column: fixed decimals for the ratios, a fixed number of
     * significant digits in exponent form for dimensional values, estimates and times */
    static const struct {
      const char *name, *fmt;
    } show[] = {{"lam", "%-16.12f "},   {"P_over_PH", "%-16.12f "}, {"a0_over_aH", "%-16.12f "},
                {"a0", "%-18.10e "},    {"p_max", "%-18.10e "},     {"n", "%-5.0f "},
                {"error_estimate.lam", "%-18.1e "}, {"time_s", "%-8.2e "}};
    static const int width[] = {16, 16, 16, 18, 18, 5, 18, 8};
    char hb[96], vb[64];
    size_t aw[IC_MAX_SWEEPS];
    for (size_t a = 0; a < sc->nsweeps; a++) { /* swept columns as wide as their longest entry */
      aw[a] = strlen(header_name(ic_scene_name(sc->sweeps[a].key), key_unit(sc->sweeps[a].key), hb, sizeof hb));
      for (size_t i = 0; i < total; i++) {
        size_t l = strlen(swept_text(&sc->sweeps[a], rows[i].swept[a], vb, sizeof vb));
        if (l > aw[a]) aw[a] = l;
      }
    }
    fprintf(f, "impcontact: sweep of %zu points, %s problem\n", total, problem);
    for (size_t a = 0; a < sc->nsweeps; a++)
      fprintf(f, "%-*s ", (int)aw[a],
              header_name(ic_scene_name(sc->sweeps[a].key), key_unit(sc->sweeps[a].key), hb, sizeof hb));
    for (size_t k = 0; k < sizeof show / sizeof *show; k++)
      for (size_t c = 0; c < ncols; c++)
        if (used[c] && !strcmp(names[c].name, show[k].name))
          fprintf(f, "%-*s ", width[k], header_name(show[k].name, value_unit(show[k].name), hb, sizeof hb));
    fputs("method\n", f);
    for (size_t i = 0; i < total; i++) {
      for (size_t a = 0; a < sc->nsweeps; a++)
        fprintf(f, "%-*s ", (int)aw[a], swept_text(&sc->sweeps[a], rows[i].swept[a], vb, sizeof vb));
      for (size_t k = 0; k < sizeof show / sizeof *show; k++)
        for (size_t c = 0; c < ncols; c++)
          if (used[c] && !strcmp(names[c].name, show[k].name)) {
            if (!rows[i].vals[c].present)
              fprintf(f, "%-*s ", width[k], "-");
            else
              fprintf(f, show[k].fmt, rows[i].vals[c].value);
          }
      fprintf(f, "%s\n", rows[i].method);
    }
  }
  (void)model;
  /* on success msg summarises the warnings (the caller shows it unless quiet) */
  size_t warned = 0, first = 0;
  for (size_t i = total; i-- > 0;)
    if (rows[i].nwarnings) warned++, first = i;
  msg[0] = '\0';
  if (warned)
    snprintf(msg, msglen, "%zu of %zu sweep points raised warnings (see the warnings column); the first, point %zu: %s",
             warned, total, first + 1, rows[first].warnings ? rows[first].warnings : "");
  free_rows(rows, total);
  return ferror(f) ? IC_EIO : IC_OK;
}
