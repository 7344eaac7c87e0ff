/* src/output/text.c — the text writer: a solve's report for people, a sweep's table and the
 * convergence study.  Fixed formats per value, so that columns line up. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output/record.h"
#include "util/util.h"

#define V(name) ic_record_value(rec, name)

/* The layer's parameters and the model's: averaged from the micro-geometry, or given. */
static void put_parameters(FILE *f, const ic_record *rec) {
  if (!isnan(V("E_composite")))
    fprintf(f, "  bodies           elastic punch E = %.6g Pa, nu = %.6g: composite E* = %.10g Pa\n"
               "                   (a rigid punch's %.10g Pa; the layer is the half-space's)\n",
            V("E_punch"), V("nu_punch"), V("E_composite"), V("E") / (1.0 - V("nu") * V("nu")));
  if (rec->averaging)
    fprintf(f, "  micro-geometry   t = %.6g N/m, k = %.6g Pa/m, ell = %.6g m\n", V("t"), V("k"),
            V("ell"));
  else if (rec->physical && rec->model_id != IC_MODEL_HERTZ)
    fprintf(f, "  layer            t = %.6g N/m, k = %.6g Pa/m (given)\n", V("t"), V("k"));
  if (rec->model_id == IC_MODEL_WINKLER)
    fprintf(f, "  parameters       kappa = %.10g\n", V("kappa"));
  else if (rec->model_id == IC_MODEL_TWO_PARAMETER)
    fprintf(f, "  parameters       alpha0 = %.10g, beta0 = %.10g\n", V("alpha0"), V("beta0"));
}

static const char *plane_label(const ic_record *rec) { return rec->plane_label ? rec->plane_label : "Hertz"; }

static int rec_present(const ic_record *rec, const char *name) {
  for (size_t i = 0; i < rec->nvalues; i++)
    if (!strcmp(rec->values[i].name, name)) return rec->values[i].present;
  return 0;
}

/* The wedge's apex, where the pressure is log-singular: its coefficient instead of a peak. */
static int put_log_apex(FILE *f, const ic_record *rec) {
  if (!rec_present(rec, "p_log_coefficient")) return 0;
  fprintf(f, "  peak pressure    p_max = inf: log-singular at the apex, p ~ C ln(1/|x|), C = %.10g Pa\n",
          V("p_log_coefficient"));
  return 1;
}

/* The answer: load, half-width and peak pressure beside Hertz's, or the nondimensional lam. */
static void put_answer(FILE *f, const ic_record *rec) {
  if (rec_present(rec, "edge_coefficient")) { /* complete contact */
    fprintf(f, "  load             P = %.6g N/m\n", V("P"));
    fprintf(f, "  contact          complete: the whole flat, half-width a0 = b = %.10g m, with "
               "square-root singular edges\n", V("a0"));
    fprintf(f, "  edge coefficient C = lim sqrt(b^2 - x^2) p = %.10g N/m (C/P = %.10f; plane P/pi)\n",
            V("edge_coefficient"), V("edge_coefficient_star"));
    fprintf(f, "  centre pressure  p(0) = %.10g Pa (plane %.10g Pa)\n", V("p_centre"),
            V("P") / (3.14159265358979323846 * V("a0")));
    return;
  }
  if (rec->physical && rec->full) {
    fprintf(f, "  load             P = %.6g N/m\n", V("P"));
    /* an asymmetric punch other than the cylinder: beside a0 the tilted plane contact's
     * half-width (a_plane), not the centred one's a_H */
    int tilted_plane = !isnan(V("centre")) && !isnan(V("a_plane"));
    if (tilted_plane)
      fprintf(f, "  half-width       a0 = %.10g m     (plane %.10g m)\n", V("a0"), V("a_plane"));
    else
      fprintf(f, "  half-width       a0 = %.10g m     (%s a_H = %.10g m)\n", V("a0"), plane_label(rec), V("a_H"));
    fprintf(f, "  a0/a_H           %.12f\n", V("a0_over_aH"));
    if (!isnan(V("a0_flat_layer"))) {
      double und = V("a0") / V("a0_flat_layer") - 1.0, lay = V("a0_flat_layer") / V("a_H") - 1.0;
      fprintf(f, "  flat layer       a0 = %.10g m: the same layer of depth H under a flat boundary (the\n"
                 "                   undulations move a0 by %+.3g %%, the layer alone %+.3g %% from Hertz)\n",
              V("a0_flat_layer"), 100.0 * und, 100.0 * lay);
      if (fabs(und) < fabs(lay))
        fprintf(f, "                   so surface.H and surface.decay, not the undulations, make most of\n"
                   "                   this answer (impcontact(5), output.flat_layer)\n");
    }
    if (!put_log_apex(f, rec))
      fprintf(f, "  peak pressure    p_max = %.10g Pa (%s %.10g Pa)\n", V("p_max"), plane_label(rec),
              V(tilted_plane ? "p_plane_max" : "p_H_max"));
  } else if (rec->physical) {
    fprintf(f, "  half-width       a0 = %.10g m (prescribed)\n", V("a0"));
    fprintf(f, "  load             P = %.10g N/m   (%s P_H = %.10g N/m)\n", V("P"), plane_label(rec), V("P_H"));
    fprintf(f, "  P/P_H            %.12f\n", V("P_over_PH"));
    if (!put_log_apex(f, rec))
      fprintf(f, "  peak pressure    p_max = %.10g Pa (%s %.10g Pa for the same load)\n", V("p_max"),
              plane_label(rec), V("p_H_max"));
  }
  if (rec->physical && !isnan(V("centre"))) { /* the asymmetric contact */
    fprintf(f, "  contact          %.10g m .. %.10g m, centre %.10g m\n", V("contact_left"),
            V("contact_right"), V("centre"));
    if (!isnan(V("contact_left_plane")))
      fprintf(f, "  plane contact    %.10g m .. %.10g m (the same punch and load on the plane boundary)\n",
              V("contact_left_plane"), V("contact_right_plane"));
    fprintf(f, "  tilt, moment     tilt = %.10g rad, M = %.10g N (about x = 0)\n", V("tilt"), V("M"));
  }
  if (!rec->physical) {
    fprintf(f, "  lam = P_H/P      %.12f\n", V("lam"));
    fprintf(f, "  P/P_H            %.12f\n", V("P_over_PH"));
    fprintf(f, "  max p*           %.12f at s = %.6f\n", V("pstar_max"),
            fabs(rec->s_max) < 5e-7 ? 0.0 : rec->s_max); /* no "-0.000000" */
  }
}

/* How the answer was found: its error estimate, the iterations, the time. */
static void put_solve(FILE *f, const ic_record *rec) {
  if (rec->have_estimate && rec->have_level) {
    /* the estimates the kind reports, in the record's order; one of exactly 0 is of a value
     * the kind knows exactly (complete contact's width and load), not listed here */
    static const char *const label[][2] = {{"edge_coefficient", "edge coefficient"}, {"p_centre", "p(0)"}};
    const char *pre = "error_estimate.", *sep = "  error estimate   ";
    for (size_t i = 0; i < rec->nvalues; i++) {
      const ic_field *v = &rec->values[i];
      if (!v->present || v->value == 0.0 || strncmp(v->name, pre, strlen(pre))) continue;
      const char *name = v->name + strlen(pre);
      for (size_t j = 0; j < sizeof label / sizeof *label; j++)
        if (!strcmp(name, label[j][0])) name = label[j][1];
      fprintf(f, "%s%.2g (%s)", sep, v->value, name);
      sep = ", ";
    }
    if (*sep == ',') fprintf(f, ", relative; tolerance %g\n", rec->tol);
  } else if (!rec->have_level)
    fprintf(f, "  exact            closed-form Hertz solution\n");
  if (rec->kinsol)
    fprintf(f, "  KINSOL           %ld Newton, %ld Krylov iterations%s%s\n", rec->nl.nni,
            rec->nl.nli, rec->nl.continuation_steps ? " (with continuation in load)" : "",
            rec->nl.polished ? " (last digits by Brent)" : "");
  if (rec->bracket) fprintf(f, "  Brent            %d iterations\n", rec->nl.bracket_iterations);
  fprintf(f, "  time             %.3g s\n", V("time_s"));
}

static void write_report(FILE *f, const ic_record *rec) {
  fprintf(f, "impcontact: %s problem, %s model", rec->problem, rec->model);
  if (rec->have_level) fprintf(f, ", %s scheme, n = %zu", rec->method, rec->n);
  fputc('\n', f);
  put_parameters(f, rec);
  put_answer(f, rec);
  put_solve(f, rec);
  /* the report stands on its own: a file written with -o keeps what stderr showed */
  for (size_t i = 0; i < rec->nwarnings; i++) fprintf(f, "  warning          %s\n", rec->warnings[i]);
  if (!rec->pressure) return;
  const ic_pressure_samples *ps = &rec->samples;
  fputs(rec->physical ? "  x (m)             p (Pa)\n" : "  s                 p*\n", f);
  for (size_t i = 0; i < ps->count; i++)
    if (rec->physical)
      fprintf(f, "  %-16.8g  %.8g\n", ps->x[i], ps->p[i]);
    else
      fprintf(f, "  %-16.8g  %.10f\n", ps->s[i], ps->pstar[i]);
}

/* ------------------------------------------------------------------ sweeps */

/* One format per column: fixed decimals for the ratios, a fixed number of significant
 * digits in exponent form for dimensional values, estimates and times. */
static const struct {
  const char *name, *fmt;
  int width;
} sweep_columns[] = {
    {"lam", "%-16.12f ", 16},         {"P_over_PH", "%-16.12f ", 16},
    {"a0_over_aH", "%-16.12f ", 16},  {"a0", "%-18.10e ", 18},
    {"p_max", "%-18.10e ", 18},       {"n", "%-5.0f ", 5},
    {"centre", "%-18.10e ", 18},      {"tilt", "%-18.10e ", 18}, /* the asymmetric contact */
    {"error_estimate.lam", "%-18.1e ", 18}, {"time_s", "%-8.2e ", 8},
};
enum { N_SWEEP_COLUMNS = sizeof sweep_columns / sizeof *sweep_columns };

/* The value index of each shown column in the records (-1: not shown, no point has it). */
static void shown_columns(const ic_sweep_table *t, long col[N_SWEEP_COLUMNS]) {
  const ic_record *first = &t->points[0];
  for (size_t k = 0; k < N_SWEEP_COLUMNS; k++) {
    col[k] = -1;
    for (size_t c = 0; c < first->nvalues; c++)
      if (t->used[c] && !strcmp(first->values[c].name, sweep_columns[k].name)) col[k] = (long)c;
  }
}

static const char *axis_header(const ic_sweep_axis *ax, char *buf, size_t len) {
  return ic_header_name(ic_scene_name(ax->key), ic_scene_key_unit((size_t)ax->key), buf, len);
}

static void put_sweep_header(FILE *f, const ic_sweep_table *t, const size_t *aw, const long *col) {
  char hb[96];
  fprintf(f, "impcontact: sweep of %zu points, %s problem\n", t->npoints, t->points[0].problem);
  for (size_t a = 0; a < t->naxes; a++)
    fprintf(f, "%-*s ", (int)aw[a], axis_header(&t->axes[a], hb, sizeof hb));
  for (size_t k = 0; k < N_SWEEP_COLUMNS; k++)
    if (col[k] >= 0)
      fprintf(f, "%-*s ", sweep_columns[k].width,
              ic_header_name(sweep_columns[k].name, ic_value_unit(sweep_columns[k].name), hb,
                             sizeof hb));
  fputs("method\n", f);
}

static void write_sweep(FILE *f, const ic_sweep_table *t) {
  char hb[96], vb[64];
  size_t aw[IC_MAX_SWEEPS];
  long col[N_SWEEP_COLUMNS];
  shown_columns(t, col);
  for (size_t a = 0; a < t->naxes; a++) { /* swept columns as wide as their longest entry */
    aw[a] = strlen(axis_header(&t->axes[a], hb, sizeof hb));
    for (size_t i = 0; i < t->npoints; i++) {
      size_t l = strlen(ic_swept_text(&t->axes[a], t->swept[i * t->naxes + a], vb, sizeof vb));
      if (l > aw[a]) aw[a] = l;
    }
  }
  put_sweep_header(f, t, aw, col);
  for (size_t i = 0; i < t->npoints; i++) {
    const ic_record *rec = &t->points[i];
    for (size_t a = 0; a < t->naxes; a++)
      fprintf(f, "%-*s ", (int)aw[a], ic_swept_text(&t->axes[a], t->swept[i * t->naxes + a], vb, sizeof vb));
    for (size_t k = 0; k < N_SWEEP_COLUMNS; k++) {
      if (col[k] < 0) continue;
      const ic_field *v = (size_t)col[k] < rec->nvalues ? &rec->values[col[k]] : NULL;
      if (!v || !v->present)
        fprintf(f, "%-*s ", sweep_columns[k].width, "-");
      else
        fprintf(f, sweep_columns[k].fmt, v->value);
    }
    fprintf(f, "%s\n", rec->method);
  }
}

/* ------------------------------------------------------------------ convergence study */

static void write_convergence(FILE *f, const ic_convergence_table *t) {
  fprintf(f, "%-9s %6s  %-19s %-10s %-10s %s\n", "method", "n", "value", "estimate", "error",
          "time (s)");
  for (size_t i = 0; i < t->nrows; i++) {
    const ic_convergence_row *r = &t->rows[i];
    fprintf(f, "%-9s %6zu  %.15f %-10.3g %-10.3g %.3g\n", r->method, r->n, r->value, r->estimate,
            r->error, r->time);
  }
}

const ic_writer ic_writer_text = {"text", IC_FORMAT_TEXT, 0, write_report, write_sweep, write_convergence};
