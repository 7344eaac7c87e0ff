/* src/report.c — the last pipeline stage: named values, text, JSON and TSV reports. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "result.h"
#include "util.h"
#include "batch.h"

static const char *problem_name(const ic_result *r) {
  return r->plan->problem == IC_PROBLEM_FULL ? "full" : "simplified";
}

static const char *model_name(const ic_result *r) {
  switch (r->plan->model) {
  case IC_MODEL_HERTZ: return "hertz";
  case IC_MODEL_WINKLER: return "winkler";
  default: return "two-parameter";
  }
}

static const char *method_name(const ic_result *r) { return ic_result_method(r); }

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

typedef ic_named named;

/* Every scalar a result can carry, with whether this scene produced it. */
static size_t collect(const ic_result *r, named *out) {
  static const ic_plan unplanned; /* a result without a plan: the names, nothing present */
  const ic_plan *p = r->plan ? r->plan : &unplanned;
  int phys = p->physical, full = p->problem == IC_PROBLEM_FULL;
  int disc = r->have_level, layer2 = p->model == IC_MODEL_TWO_PARAMETER;
  int tk = phys && p->model != IC_MODEL_HERTZ;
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
  PUT("R", p->R, phys);
  PUT("time_microgeometry_s", r->time_microgeometry_s, p->averaging);
  PUT("error_estimate.lam", r->est_lam, r->have_estimate);
  PUT("error_estimate.a0", r->est_a0, r->have_estimate && full);
  PUT("error_estimate.p_max", r->est_pmax, r->have_estimate);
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

static void json_num(FILE *f, double v) {
  char buf[32];
  if (isfinite(v))
    fputs(ic_format_double(buf, sizeof buf, v), f);
  else
    fputs("null", f);
}


static void pressure_point(const ic_result *r, size_t i, double *s, double *ps) {
  size_t npts = r->plan->points;
  *s = -1.0 + 2.0 * (double)i / (double)(npts - 1);
  ic_result_pressure(r, *s, ps);
}

static void write_json(const ic_result *r, FILE *f) {
  named v[40];
  size_t n = collect(r, v);
  fprintf(f, "{\n  \"problem\": \"%s\",\n  \"model\": \"%s\",\n  \"method\": \"%s\"",
          problem_name(r), model_name(r), method_name(r));
  for (size_t i = 0; i < n; i++) {
    if (!v[i].present || strchr(v[i].name, '.')) continue;
    fprintf(f, ",\n  \"%s\": ", v[i].name);
    if (!strcmp(v[i].name, "n"))
      fprintf(f, "%zu", r->n);
    else
      json_num(f, v[i].value);
  }
  if (!r->have_level) fputs(",\n  \"n\": null", f);
  fputs(",\n  \"error_estimate\": ", f);
  if (r->have_estimate) {
    fputs("{\"lam\": ", f);
    json_num(f, r->est_lam);
    if (r->plan->problem == IC_PROBLEM_FULL) {
      fputs(", \"a0\": ", f);
      json_num(f, r->est_a0);
    }
    fputs(", \"p_max\": ", f);
    json_num(f, r->est_pmax);
    fputs("}", f);
  } else
    fputs("null", f);
  if (r->plan->averaging)
    fprintf(f, ",\n  \"averages\": {\"a\": %.17g, \"a_hp\": %.17g, \"a_hp2\": %.17g, \"a33\": %.17g}",
            r->avg.a, r->avg.a_hp, r->avg.a_hp2, r->avg.a33);
  if (r->have_nonlinear && !r->plan->bracket)
    fprintf(f,
            ",\n  \"kinsol\": {\"nonlinear_iterations\": %ld, \"linear_iterations\": %ld, "
            "\"preconditioner_setups\": %ld, \"function_evaluations\": %ld, \"residual_norm\": "
            "%.6g, \"flag\": %d, \"continuation\": %s, \"continuation_steps\": %d, "
            "\"brent_polish\": %s}",
            r->nl.nni, r->nl.nli, r->nl.npe, r->nl.nfe, r->nl.fnorm, r->nl.flag,
            r->nl.continuation_steps ? "true" : "false", r->nl.continuation_steps,
            r->nl.polished ? "true" : "false");
  if (r->have_nonlinear && r->plan->bracket)
    fprintf(f, ",\n  \"bracket\": {\"iterations\": %d}", r->nl.bracket_iterations);
  fputs(",\n  \"stages\": [", f);
  int first = 1;
  for (size_t i = 0; i < sizeof stage_names / sizeof *stage_names; i++)
    if (r->stages & stage_names[i].bit) {
      fprintf(f, "%s\"%s\"", first ? "" : ", ", stage_names[i].name);
      first = 0;
    }
  fputs("],\n  \"warnings\": [", f);
  for (size_t i = 0; i < r->nwarnings; i++) {
    if (i) fputs(", ", f);
    ic_json_string(f, r->warnings[i]);
  }
  fputs("]", f);
  if (r->plan->pressure) {
    fputs(",\n  \"pressure\": [", f);
    for (size_t i = 0; i < r->plan->points; i++) {
      double s, ps;
      pressure_point(r, i, &s, &ps);
      fprintf(f, "%s[%.17g, %.17g]", i ? ", " : "", s, ps);
    }
    fputs("]", f);
    if (r->plan->physical) { /* the same points in SI units, as the TSV table gives them */
      fputs(",\n  \"pressure_physical\": {\"x_m\": [", f);
      for (size_t i = 0; i < r->plan->points; i++) {
        double s, ps;
        pressure_point(r, i, &s, &ps);
        fputs(i ? ", " : "", f);
        json_num(f, s * r->a0);
      }
      fputs("], \"p_Pa\": [", f);
      for (size_t i = 0; i < r->plan->points; i++) {
        double s, ps;
        pressure_point(r, i, &s, &ps);
        fputs(i ? ", " : "", f);
        json_num(f, ps * r->P / r->a0);
      }
      fputs("]}", f);
    }
  }
  fputs("\n}\n", f);
}

static void write_tsv(const ic_result *r, FILE *f) {
  int phys = r->plan->physical;
  /* the third column: Hertz's pressure for the same load, beside it */
  fputs(phys ? "x_m\tp_Pa\tp_hertz_Pa\n" : "s\tp_star\tp_star_hertz\n", f);
  for (size_t i = 0; i < r->plan->points; i++) {
    double s, ps;
    pressure_point(r, i, &s, &ps);
    if (phys) {
      double x = s * r->a0, u = x / r->aH_load;
      fprintf(f, "%.10g\t%.10g\t%.10g\n", x, ps * r->P / r->a0,
              fabs(u) < 1 ? r->p_H_max * sqrt(1.0 - u * u) : 0.0);
    } else
      fprintf(f, "%.10g\t%.10g\t%.10g\n", s, ps, 2.0 / M_PI * sqrt(fmax(0.0, 1.0 - s * s)));
  }
}

static void write_text(const ic_result *r, FILE *f) {
  const ic_plan *p = r->plan;
  fprintf(f, "impcontact: %s problem, %s model", problem_name(r), model_name(r));
  if (r->have_level) fprintf(f, ", %s scheme, n = %zu", method_name(r), r->n);
  fputc('\n', f);
  if (p->averaging)
    fprintf(f, "  micro-geometry   t = %.6g N/m, k = %.6g Pa/m, ell = %.6g m\n", p->t, p->k, r->ell);
  else if (p->physical && p->model != IC_MODEL_HERTZ)
    fprintf(f, "  layer            t = %.6g N/m, k = %.6g Pa/m (given)\n", p->t, p->k);
  if (p->model == IC_MODEL_WINKLER)
    fprintf(f, "  parameters       kappa = %.10g\n", r->kappa);
  else if (p->model == IC_MODEL_TWO_PARAMETER)
    fprintf(f, "  parameters       alpha0 = %.10g, beta0 = %.10g\n", r->alpha0, r->beta0);
  if (p->physical && p->problem == IC_PROBLEM_FULL) {
    fprintf(f, "  load             P = %.6g N/m\n", r->P);
    fprintf(f, "  half-width       a0 = %.10g m     (Hertz a_H = %.10g m)\n", r->a0, r->a_H);
    fprintf(f, "  a0/a_H           %.12f\n", r->rho);
    fprintf(f, "  peak pressure    p_max = %.10g Pa (Hertz %.10g Pa)\n", r->p_max, r->p_H_max);
  } else if (p->physical) {
    fprintf(f, "  half-width       a0 = %.10g m (prescribed)\n", r->a0);
    fprintf(f, "  load             P = %.10g N/m   (Hertz P_H = %.10g N/m)\n", r->P, r->P_H);
    fprintf(f, "  P/P_H            %.12f\n", 1.0 / r->lam);
    fprintf(f, "  peak pressure    p_max = %.10g Pa (Hertz %.10g Pa for the same load)\n", r->p_max,
            r->p_H_max);
  } else {
    fprintf(f, "  lam = P_H/P      %.12f\n", r->lam);
    fprintf(f, "  P/P_H            %.12f\n", 1.0 / r->lam);
    fprintf(f, "  max p*           %.12f at s = %.6f\n", r->pstar_max,
            fabs(r->s_max) < 5e-7 ? 0.0 : r->s_max); /* no "-0.000000" */
  }
  if (r->have_estimate && r->have_level) {
    fprintf(f, "  error estimate   %.2g (lam)", r->est_lam);
    if (p->problem == IC_PROBLEM_FULL) fprintf(f, ", %.2g (a0)", r->est_a0);
    fprintf(f, ", %.2g (p_max), relative; tolerance %g\n", r->est_pmax, p->tol);
  } else if (!r->have_level)
    fprintf(f, "  exact            closed-form Hertz solution\n");
  if (r->have_nonlinear && !p->bracket)
    fprintf(f, "  KINSOL           %ld Newton, %ld Krylov iterations%s%s\n", r->nl.nni, r->nl.nli,
            r->nl.continuation_steps ? " (with continuation in load)" : "",
            r->nl.polished ? " (last digits by Brent)" : "");
  if (r->have_nonlinear && p->bracket)
    fprintf(f, "  Brent            %d iterations\n", r->nl.bracket_iterations);
  fprintf(f, "  time             %.3g s\n", r->time_s);
  /* the report stands on its own: a file written with -o keeps what stderr showed */
  for (size_t i = 0; i < r->nwarnings; i++) fprintf(f, "  warning          %s\n", r->warnings[i]);
  if (p->pressure) {
    fputs(p->physical ? "  x (m)             p (Pa)\n" : "  s                 p*\n", f);
    for (size_t i = 0; i < p->points; i++) {
      double s, ps;
      pressure_point(r, i, &s, &ps);
      if (p->physical)
        fprintf(f, "  %-16.8g  %.8g\n", s * r->a0, ps * r->P / r->a0);
      else
        fprintf(f, "  %-16.8g  %.10f\n", s, ps);
    }
  }
}

int ic_result_write(const ic_result *r, FILE *f, ic_format format) {
  if (r->status) return r->status;
  switch (format) {
  case IC_FORMAT_JSON: write_json(r, f); break;
  case IC_FORMAT_TSV: write_tsv(r, f); break;
  default: write_text(r, f); break;
  }
  return ferror(f) ? IC_EIO : IC_OK;
}

/* Batch mode's output line: write_json's report, its layout newlines dropped
 * (strings hold none: ic_json_string escapes them), so every key and value is
 * exactly that of --format=json. */
int ic_report_json_line(const ic_result *r, FILE *f, const char *lead) {
  if (r->status) return r->status;
  char *buf = NULL;
  size_t len = 0;
  FILE *m = open_memstream(&buf, &len);
  if (!m) return IC_ENOMEM;
  write_json(r, m);
  if (fclose(m) != 0 || len < 4) {
    free(buf);
    return IC_ENOMEM;
  }
  size_t i = 1, o = 0; /* compacted in place: the text only shrinks */
  while (i < len && (buf[i] == '\n' || buf[i] == ' ')) i++; /* write_json's "{\n  " */
  for (int instr = 0, prev = 0; i < len; prev = buf[i++]) {
    char c = buf[i];
    if (instr) {
      if (c == '\\') buf[o++] = c, c = buf[++i]; /* the escaped character, even a quote */
      else if (c == '"') instr = 0;
    } else if (c == '"')
      instr = 1;
    else if (c == '\n') { /* ",\n  " becomes ", " */
      if (prev == ',') buf[o++] = ' ';
      while (i + 1 < len && buf[i + 1] == ' ') i++;
      continue;
    }
    buf[o++] = c;
  }
  fprintf(f, "{%s, ", lead);
  fwrite(buf, 1, o, f);
  fputc('\n', f);
  free(buf);
  return ferror(f) ? IC_EIO : IC_OK;
}
