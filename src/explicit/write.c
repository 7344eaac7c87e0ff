/* src/explicit/write.c — ic_explicit_write: the comparison report of the model and the
 * explicit solution, through the model's own writers (record.h) and the same number
 * formatter. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "impcontact.h"
#include "output/record.h"
#include "util/util.h"
#include "explicit/explicit_object.h"

static void num(FILE *f, double v) { ic_put_number(f, v, 0, "null"); }

static double rel_diff(double model, double expl) {
  return isfinite(model) && isfinite(expl) && expl != 0.0 ? (model - expl) / expl : NAN;
}

static double model_value(const ic_result *r, const char *name) {
  double v;
  return ic_result_get(r, name, &v) == IC_OK ? v : NAN;
}

/* The quantities the comparison sets side by side: (name, unit, model's, explicit's). */
typedef struct {
  const char *name, *unit;
  double model, expl, est;
} row;

static size_t rows_of(const ic_result *m, const ic_explicit *e, row *r) {
  size_t n = 0;
  r[n++] = (row){"a0", "m", model_value(m, "a0"), e->q[0].v[XQ_A0], e->est[XQ_A0]};
  r[n++] = (row){"a_moment", "m", model_value(m, "a_moment"), e->q[0].v[XQ_MOMENT], e->est[XQ_MOMENT]};
  /* the model's p is the counterpart of the pressure averaged over a period */
  r[n++] = (row){"p_max", "Pa", model_value(m, "p_max"), e->profiled ? e->q[0].v[XQ_PPERIOD] : e->q[0].v[XQ_PMAX],
                 e->profiled ? e->est[XQ_PPERIOD] : e->est[XQ_PMAX]};
  return n;
}

static void json_explicit(FILE *f, const ic_explicit *e) {
  ic_named v[64];
  size_t nv = ic_explicit_collect(e, v, 64);
  fputs(",\n  \"explicit\": {", f);
  int first = 1;
  for (size_t i = 0; i < nv; i++) {
    if (!v[i].present || strchr(v[i].name, '.')) continue;
    fprintf(f, "%s\"%s\": ", first ? "" : ", ", v[i].name);
    num(f, v[i].value);
    first = 0;
  }
  fputs(", \"error_estimate\": {", f);
  first = 1;
  for (size_t i = 0; i < nv; i++)
    if (v[i].present && !strncmp(v[i].name, "error_estimate.", 15)) {
      fprintf(f, "%s\"%s\": ", first ? "" : ", ", v[i].name + 15);
      ic_put_number(f, v[i].value, 3, "null");
      first = 0;
    }
  fputs("}, \"order\": {", f);
  for (int k = 0; k < XQ_N; k++) {
    fprintf(f, "%s\"%s\": ", k ? ", " : "", ic_explicit_quantity_name(k));
    ic_put_number(f, e->order[k], 3, "null");
  }
  fputs("}, \"spot_list\": [", f);
  for (size_t i = 0; i < e->nspots; i++) {
    fputs(i ? ", [" : "[", f);
    num(f, e->spots[2 * i]);
    fputs(", ", f);
    num(f, e->spots[2 * i + 1]);
    fputc(']', f);
  }
  fputs("]}", f);
}

static void json_comparison(FILE *f, const ic_result *m, const ic_explicit *e) {
  row r[8];
  size_t n = rows_of(m, e, r);
  fputs(",\n  \"comparison\": {", f);
  for (size_t i = 0; i < n; i++) {
    fprintf(f, "%s\"%s\": {\"model\": ", i ? ", " : "", r[i].name);
    num(f, r[i].model);
    fputs(", \"explicit\": ", f);
    num(f, r[i].expl);
    fputs(", \"difference\": ", f);
    ic_put_number(f, rel_diff(r[i].model, r[i].expl), 6, "null");
    fputc('}', f);
  }
  if (e->have_model) {
    fputs(", \"H_range\": [", f);
    num(f, e->H_lo);
    fputs(", ", f);
    num(f, e->H_hi);
    fputc(']', f);
  }
  fputs(", \"load_curve\": [", f);
  static const char *const cn[XC_N] = {"P", "a0_model", "a0", "a_moment_model", "a_moment", "p_max_model", "p_period_max"};
  for (size_t k = 0; k < e->ncurve; k++) {
    fputs(k ? ", {" : "{", f);
    for (int c = 0; c < XC_N; c++) {
      fprintf(f, "%s\"%s\": ", c ? ", " : "", cn[c]);
      num(f, e->curve[k * XC_N + c]);
    }
    fputc('}', f);
  }
  fputs("]}", f);
}

static void text_report(FILE *f, const ic_result *m, const ic_explicit *e) {
  fprintf(f, "\nexplicit solution  the same body, undulations drawn on the grid (no layer model)\n");
  if (e->profiled)
    fprintf(f, "  grid             %zu cells of %.4g m (%zu per period), %zu CG iterations\n", e->n, e->dx, e->m,
            e->iterations);
  else
    fprintf(f, "  grid             %zu cells of %.4g m (%zu per a_H: plane boundary), %zu CG iterations\n", e->n,
            e->dx, e->cpw, e->iterations);
  fprintf(f, "  contact          %zu spot%s from %.10g m to %.10g m, contact fraction %.6g\n", e->nspots,
          e->nspots == 1 ? "" : "s", e->q[0].v[XQ_LEFT], e->q[0].v[XQ_RIGHT], e->q[0].v[XQ_FRACTION]);
  fprintf(f, "  half-width       a0 = %.10g m (outermost ends), a_moment = %.10g m\n", e->q[0].v[XQ_A0],
          e->q[0].v[XQ_MOMENT]);
  if (isfinite(e->a0_extrapolated))
    fprintf(f, "                   a0 extrapolated %.10g m (observed order %.3g)\n", e->a0_extrapolated, e->order[XQ_A0]);
  fprintf(f, "  peak pressure    p_max = %.10g Pa (local)", e->q[0].v[XQ_PMAX]);
  if (e->profiled) fprintf(f, ", %.10g Pa (averaged over a period)", e->q[0].v[XQ_PPERIOD]);
  fprintf(f, "\n  approach         %.10g m (displacement datum at %.4g m from a line load)\n", e->approach, e->L_ref);
  fprintf(f, "  error estimate   %.2g (a0), %.2g (a_moment), ", e->est[XQ_A0], e->est[XQ_MOMENT]);
  if (isfinite(e->est[XQ_PMAX])) fprintf(f, "%.2g (p_max)", e->est[XQ_PMAX]);
  else fputs("none (p_max: log-singular under the corners)", f);
  if (e->profiled) fprintf(f, ", %.2g (p_period_max)", e->est[XQ_PPERIOD]);
  fputs(", relative, from the grids of half and a quarter of the points\n", f);
  fprintf(f, "  time             %.3g s\n", e->time_s);
  row r[8];
  size_t n = rows_of(m, e, r);
  fprintf(f, "\ncomparison         model           explicit        model - explicit (relative)\n");
  for (size_t i = 0; i < n; i++)
    fprintf(f, "  %-16s %-15.9g %-15.9g %+.4g\n", r[i].name, r[i].model, r[i].expl, rel_diff(r[i].model, r[i].expl));
  if (e->have_match)
    fprintf(f, "  H_match          %.6g m: the layer depth at which the model's a_moment is the explicit one\n", e->H_match);
  else if (e->have_model)
    fprintf(f, "  H_match          none: no layer depth in [%.3g, %.3g] m gives the explicit a_moment\n", e->H_lo, e->H_hi);
  if (e->ncurve) {
    fprintf(f, "\nload curve         P (N/m)        a0 model       a0 explicit    a_moment model a_moment expl.\n");
    for (size_t k = 0; k < e->ncurve; k++) {
      const double *c = e->curve + k * XC_N;
      fprintf(f, "                   %-14.6g %-14.8g %-14.8g %-14.8g %.8g\n", c[XC_P], c[XC_A0_MODEL], c[XC_A0],
              c[XC_MOMENT_MODEL], c[XC_MOMENT]);
    }
  }
}

static void tsv_report(FILE *f, const ic_result *m, const ic_explicit *e, int pressure) {
  if (pressure) { /* the figure's table: every cell of the window */
    double a0 = model_value(m, "a0"), P = model_value(m, "P");
    fputs("x_m\tp_Pa\tp_period_Pa\tp_model_Pa\n", f);
    for (size_t i = 0; i < e->n; i++) {
      double x = e->x0 + ((double)i + 0.5) * e->dx, p, pp = NAN, ps = 0.0;
      ic_explicit_pressure(e, x, &p, e->profiled ? &pp : NULL);
      if (fabs(x) < a0) ic_result_pressure(m, x / a0, &ps);
      ic_put_number(f, x, 10, "NA");
      fputc('\t', f);
      ic_put_number(f, p, 10, "NA");
      fputc('\t', f);
      ic_put_number(f, pp, 10, "NA");
      fputc('\t', f);
      ic_put_number(f, ps * P / a0, 10, "NA");
      fputc('\n', f);
    }
    return;
  }
  row r[8];
  size_t n = rows_of(m, e, r);
  fputs("quantity\tunit\tmodel\texplicit\tdifference\terror_estimate\n", f);
  for (size_t i = 0; i < n; i++) {
    fprintf(f, "%s\t%s\t", r[i].name, r[i].unit);
    ic_put_number(f, r[i].model, 0, "NA");
    fputc('\t', f);
    ic_put_number(f, r[i].expl, 0, "NA");
    fputc('\t', f);
    ic_put_number(f, rel_diff(r[i].model, r[i].expl), 6, "NA");
    fputc('\t', f);
    ic_put_number(f, r[i].est, 3, "NA");
    fputc('\n', f);
  }
  static const struct {
    const char *name, *unit;
    int q;
  } more[] = {{"contact_left", "m", XQ_LEFT}, {"contact_right", "m", XQ_RIGHT}, {"spots", "", XQ_SPOTS},
              {"contact_fraction", "", XQ_FRACTION}, {"p_local_max", "Pa", XQ_PMAX}};
  for (size_t i = 0; i < sizeof more / sizeof *more; i++) {
    fprintf(f, "%s\t%s\tNA\t", more[i].name, more[i].unit);
    ic_put_number(f, e->q[0].v[more[i].q], 0, "NA");
    fputs("\tNA\t", f);
    ic_put_number(f, e->est[more[i].q], 3, "NA");
    fputc('\n', f);
  }
  fputs("H_match\tm\t", f);
  ic_put_number(f, e->have_match ? e->H_match : NAN, 0, "NA");
  fputs("\tNA\tNA\tNA\n", f);
}

int ic_explicit_write(const ic_result *model, const ic_explicit *e, FILE *f, ic_format format) {
  if (!model || !e || !f) return IC_EINVAL;
  if (e->status) return e->status;
  ic_record rec;
  int st = ic_record_make(model, 0, &rec);
  if (st) return st;
  switch (format) {
  case IC_FORMAT_JSON:
    ic_json_report(f, &rec, &(ic_json_layout){"{\n  ", ",\n  ", ""});
    json_explicit(f, e);
    json_comparison(f, model, e);
    fputs("\n}\n", f);
    break;
  case IC_FORMAT_TSV: tsv_report(f, model, e, rec.pressure); break;
  default:
    ic_writer_text.report(f, &rec);
    text_report(f, model, e);
    break;
  }
  ic_record_free(&rec);
  return ferror(f) ? IC_EIO : IC_OK;
}
