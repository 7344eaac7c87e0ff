/* src/output/record.c — the named values of a result (ic_result_get), the record of a solve's
 * outputs built from it in one place (record.h), and the primitives the writers share. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output/record.h"
#include "result/kind.h"
#include "result/result.h"
#include "util/util.h"

typedef ic_named named;

/* out holds IC_RESULT_NVALUES: a name beyond it is dropped, never written past the end */
#define PUT(nm, v, pr) ((void)(n < IC_RESULT_NVALUES ? (out[n++] = (named){nm, (double)(v), (pr)}, 0) : 0))

/* The groups of values r's kind reports (a blank result: the centred kind's). */
static unsigned reports_of(const ic_result *r) { return r->kind ? r->kind->reports : IC_REPORTS_PEAK; }

/* The values only some punches or kinds have, after the common ones (collect). */
static size_t collect_kinds(const ic_result *r, const ic_plan *p, named *out, size_t n) {
  int phys = p->physical;
  unsigned kind = reports_of(r);
  int peak = !!(kind & IC_REPORTS_PEAK), edge = !!(kind & IC_REPORTS_EDGE), as = !!(kind & IC_REPORTS_ENDS);
  /* another punch than the cylinder: its plane-boundary reference under the names of the
   * general punch (the a_H names stay, in the same meaning: the plane width of the load) */
  int plane = phys && p->punch.type && !ic_punch_plane_closed_form(&p->punch);
  /* Listed always, present only for their punches: the batch TSV's columns are those of a
   * blank result (one header for every line), so a flat or power punch's line fills these
   * columns and a cylinder's says NA (its plane references are a_H and p_H_max).  A plane
   * reference that could not be solved (the asymmetric contact's, problem/asymmetric.c) is absent. */
  PUT("a_plane", r->a_plane, plane && !isnan(r->a_plane));
  PUT("p_plane_max", r->p_plane_max, plane && peak && !isnan(r->p_plane_max));
  /* complete contact (a flat with sharp corners): the edge coefficient
   * C = lim sqrt(b^2 - x^2) p(x) (C/P = 1/pi on a plane boundary) and the centre pressure */
  const ic_complete *k = &r->complete;
  PUT("edge_coefficient", k->edge * r->P, edge);
  PUT("edge_coefficient_star", k->edge, edge);
  PUT("p_centre", edge ? k->centre * r->P / r->a0 : NAN, edge);
  PUT("pstar_centre", k->centre, edge);
  PUT("error_estimate.edge_coefficient", k->est_edge, edge && k->have_estimate);
  PUT("error_estimate.p_centre", k->est_centre, edge && k->have_estimate);
  /* the asymmetric contact (punch.tilt, load.M or load.eccentricity, an asymmetric table): its
   * ends, centre, the tilt (given or solved) and the moment about x = 0; listed always, like
   * the plane references above, so batch lines of mixed scenes share one header */
  PUT("contact_left", r->centre - r->a0, as);
  PUT("contact_right", r->centre + r->a0, as);
  PUT("centre", r->centre, as);
  PUT("tilt", r->tilt, as);
  PUT("M", r->moment, as);
  /* the plane-boundary contact for the same punch and load (the same solver, layer off) */
  PUT("contact_left_plane", r->plane_centre - r->plane_a, as && phys && r->plane_known);
  PUT("contact_right_plane", r->plane_centre + r->plane_a, as && phys && r->plane_known);
  PUT("error_estimate.centre", r->est_centre, as && r->have_estimate);
  PUT("error_estimate.tilt", r->est_tilt, as && r->have_estimate && p->moment_given);
  /* an elastic punch (punch.E, punch.nu): its constants and the composite plane-strain
   * modulus that Hertz, the plane references and the Cauchy term take */
  PUT("E_punch", p->E_punch, phys && p->elastic_punch);
  PUT("nu_punch", p->nu_punch, phys && p->elastic_punch);
  PUT("E_composite", p->E_composite, phys && p->elastic_punch);
  /* the wedge's log-singular apex (p_max infinite): p* ~ C* ln(1/|s|), p ~ C ln(1/|x|); last,
   * so that the batch TSV's earlier columns keep their places */
  PUT("pstar_log_coefficient", r->pstar_log, r->have_log);
  PUT("p_log_coefficient", r->p_log, r->have_log && phys);
  return n;
}

/* Every scalar a result can carry, with whether this scene produced it. */
static size_t collect(const ic_result *r, named *out) {
  static const ic_plan unplanned; /* a blank result (the names alone): nothing present */
  const ic_plan *p = r->plan ? r->plan : &unplanned;
  int phys = p->physical, full = p->problem == IC_PROBLEM_FULL;
  int peak = !!(reports_of(r) & IC_REPORTS_PEAK);
  int disc = r->have_level || r->have_complete, layer2 = p->model == IC_MODEL_TWO_PARAMETER;
  int tk = phys && p->model != IC_MODEL_HERTZ;
  size_t n = 0;
  PUT("alpha0", r->alpha0, p->model != IC_MODEL_WINKLER);
  PUT("beta0", r->beta0, p->model != IC_MODEL_WINKLER);
  PUT("kappa", r->kappa, p->model == IC_MODEL_WINKLER);
  PUT("lam", r->lam, !r->no_lam);
  PUT("P_over_PH", 1.0 / r->lam, !r->no_lam);
  PUT("a0_over_aH", r->rho, 1);
  PUT("pstar_max", r->pstar_max, peak);
  PUT("n", r->n, disc);
  PUT("time_s", r->time_s, 1);
  PUT("rcond", r->rcond, r->have_level);
  PUT("a0", r->a0, phys);
  PUT("a_H", r->a_H, phys);
  PUT("P", r->P, phys);
  PUT("P_H", r->P_H, phys && !isnan(r->P_H));
  PUT("p_max", r->p_max, phys && peak);
  PUT("p_H_max", r->p_H_max, phys && peak);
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
  PUT("error_estimate.p_max", r->est_pmax, r->have_estimate && peak);
  PUT("a0_flat_layer", r->a0_flat, r->have_flat);
  PUT("a_moment", r->a_moment, r->have_a_moment);
  return collect_kinds(r, p, out, n);
}
#undef PUT

size_t ic_result_collect(const ic_result *r, ic_named *out, size_t cap) {
  named v[IC_RESULT_NVALUES];
  size_t n = collect(r, v);
  if (n > cap) n = cap;
  for (size_t i = 0; i < n; i++) out[i] = v[i];
  return n;
}

int ic_result_get(const ic_result *r, const char *name, double *value) {
  named v[IC_RESULT_NVALUES];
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

size_t ic_result_value_count(const ic_result *r) {
  named v[IC_RESULT_NVALUES];
  static const ic_result blank;
  (void)r; /* the names are those of a blank result, the same for every result */
  return collect(&blank, v);
}

int ic_result_value(const ic_result *r, size_t i, const char **name, double *value) {
  named v[IC_RESULT_NVALUES];
  static const ic_result blank;
  if (!r) r = &blank; /* the names alone */
  size_t n = collect(r, v);
  if (i >= n) {
    *name = NULL;
    return IC_EINVAL;
  }
  *name = v[i].name;
  if (!v[i].present) return IC_ENOTFOUND;
  /* A failed solve: only the tolerance's failure leaves a solved level behind, and of it only
   * the level's own values (the physical ones are derived after a success, by finish()). */
  static const char *const partial[] = {"lam", "P_over_PH", "n", "time_s", "error_estimate.lam",
                                        "error_estimate.a0", "error_estimate.p_max"};
  if (r->status) {
    size_t k = 0, nk = sizeof partial / sizeof *partial;
    if (r->status != IC_ETOL || !r->have_estimate) return IC_ENOTFOUND;
    while (k < nk && strcmp(partial[k], v[i].name)) k++;
    if (k == nk) return IC_ENOTFOUND;
  }
  *value = v[i].value;
  return IC_OK;
}

const char *ic_result_unit(const char *name) {
  size_t l = strlen(name);
  if (l >= 2 && !strcmp(name + l - 2, "_s")) return "s"; /* time_s, time_microgeometry_s */
  return ic_value_unit(name);
}

/* SI units of the named values (the rest are dimensionless or carry theirs: time_s). */
const char *ic_value_unit(const char *name) {
  static const struct {
    const char *name, *unit;
  } u[] = {{"a0", "m"},      {"a0_flat_layer", "m"}, {"a_moment", "m"}, {"a_H", "m"},       {"P", "N/m"},     {"P_H", "N/m"},
           {"p_max", "Pa"},  {"p_H_max", "Pa"},  {"t", "N/m"},     {"k", "Pa/m"},
           {"ell", "m"},     {"mu", "Pa"},       {"lambda", "Pa"}, {"E", "Pa"},
           {"R", "m"},       {"a_plane", "m"},   {"p_plane_max", "Pa"},
           {"edge_coefficient", "N/m"},          {"p_centre", "Pa"},
           {"p_log_coefficient", "Pa"},
           {"contact_left", "m"}, {"contact_right", "m"}, {"centre", "m"}, {"tilt", "rad"},
           {"M", "N"}, {"contact_left_plane", "m"}, {"contact_right_plane", "m"}, {"error_estimate.centre", ""},
           {"E_punch", "Pa"}, {"E_composite", "Pa"}};
  for (size_t i = 0; i < sizeof u / sizeof *u; i++)
    if (!strcmp(u[i].name, name)) return u[i].unit;
  return "";
}

static const char *model_name(int model) {
  switch (model) {
  case IC_MODEL_HERTZ: return "hertz";
  case IC_MODEL_WINKLER: return "winkler";
  default: return "two-parameter";
  }
}

static int sample_pressure(const ic_result *r, ic_pressure_samples *ps) {
  size_t np = r->plan->points;
  double *buf = malloc(5 * np * sizeof(double));
  if (!buf) return IC_ENOMEM;
  ps->count = np;
  ps->s = buf, ps->pstar = buf + np, ps->x = buf + 2 * np, ps->p = buf + 3 * np;
  ps->p_plane = buf + 4 * np;
  for (size_t i = 0; i < np; i++) {
    double s = -1.0 + 2.0 * (double)i / (double)(np - 1), pstar;
    ic_result_pressure(r, s, &pstar);
    ps->s[i] = s;
    ps->pstar[i] = pstar;
    ps->x[i] = r->kind->abscissa(r, s);
    ps->p[i] = r->plan->physical ? pstar * r->P / r->a0 : pstar;
    ps->p_plane[i] = r->kind->plane_pressure(r, s);
  }
  return IC_OK;
}

static int copy_warnings(const ic_result *r, ic_record *rec) {
  if (!r->nwarnings) return IC_OK;
  if (!(rec->warnings = calloc(r->nwarnings, sizeof *rec->warnings))) return IC_ENOMEM;
  for (size_t i = 0; i < r->nwarnings; i++, rec->nwarnings++)
    if (!(rec->warnings[i] = ic_strdup(r->warnings[i]))) return IC_ENOMEM;
  return IC_OK;
}

int ic_record_make(const ic_result *r, int samples, ic_record *rec) {
  const ic_plan *p = r->plan;
  memset(rec, 0, sizeof *rec);
  rec->model_id = p->model;
  rec->full = p->problem == IC_PROBLEM_FULL;
  rec->problem = rec->full ? "full" : "simplified";
  rec->model = model_name(p->model);
  snprintf(rec->method, sizeof rec->method, "%s", ic_result_method(r));
  rec->physical = p->physical, rec->averaging = p->averaging;
  rec->plane_label = ic_punch_plane_label(&p->punch);
  ic_named v[IC_RECORD_MAX_VALUES];
  rec->nvalues = ic_result_collect(r, v, IC_RECORD_MAX_VALUES);
  for (size_t i = 0; i < rec->nvalues; i++)
    rec->values[i] = (ic_field){v[i].name, ic_value_unit(v[i].name), v[i].value, v[i].present};
  rec->have_level = r->have_level || r->have_complete, rec->have_estimate = r->have_estimate;
  rec->contact = r->kind ? r->kind->contact : NULL;
  rec->n = r->n;
  rec->s_max = r->s_max, rec->tol = p->tol;
  rec->stages = r->stages;
  rec->avg = r->avg;
  rec->kinsol = r->have_nonlinear && !p->bracket;
  rec->bracket = r->have_nonlinear && p->bracket;
  rec->nl = r->nl;
  rec->pressure = p->pressure;
  int st = copy_warnings(r, rec);
  if (st == IC_OK && (p->pressure || samples)) st = sample_pressure(r, &rec->samples);
  if (st) ic_record_free(rec);
  return st;
}

void ic_record_free(ic_record *rec) {
  for (size_t i = 0; i < rec->nwarnings; i++) free(rec->warnings[i]);
  free(rec->warnings);
  free(rec->samples.s);
  memset(rec, 0, sizeof *rec);
}

double ic_record_value(const ic_record *rec, const char *name) {
  for (size_t i = 0; i < rec->nvalues; i++)
    if (!strcmp(rec->values[i].name, name)) return rec->values[i].present ? rec->values[i].value : NAN;
  return NAN;
}

char *ic_record_warnings_joined(const ic_record *rec) {
  if (!rec->nwarnings) return NULL;
  size_t len = 1;
  for (size_t w = 0; w < rec->nwarnings; w++) len += strlen(rec->warnings[w]) + 2;
  char *s = malloc(len);
  if (!s) return NULL;
  s[0] = '\0';
  for (size_t w = 0; w < rec->nwarnings; w++) {
    if (w) strcat(s, "; ");
    strcat(s, rec->warnings[w]);
  }
  return s;
}

void ic_put_number(FILE *f, double v, int digits, const char *missing) {
  char buf[32];
  if (!isfinite(v))
    fputs(missing, f);
  else if (digits)
    fprintf(f, "%.*g", digits, v);
  else
    fputs(ic_format_double(buf, sizeof buf, v), f);
}

const char *ic_header_name(const char *name, const char *unit, char *buf, size_t len) {
  size_t n = (size_t)snprintf(buf, len, "%s", name);
  if (!*unit) return buf;
  const char *u = unit;
  if (!strncmp(u, "1/", 2)) u++; /* "1/m": "_per_m" */
  else if (n < len) n += (size_t)snprintf(buf + n, len - n, "_");
  for (; *u && n < len; u++)
    n += (size_t)snprintf(buf + n, len - n, "%s", *u == '/' ? "_per_" : (char[]){*u, '\0'});
  return buf;
}

const char *ic_swept_text(const ic_sweep_axis *ax, double v, char *buf, size_t len) {
  if (ax->choice) {
    const char *w = ic_scene_choice_name(ax->key, (int)v);
    snprintf(buf, len, "%s", w ? w : "?");
  } else
    ic_format_double(buf, len, v);
  return buf;
}

const ic_writer *const ic_writers[] = {&ic_writer_text, &ic_writer_json, &ic_writer_tsv, NULL};

const ic_writer *ic_writer_for(ic_format format) {
  for (size_t i = 0; ic_writers[i]; i++)
    if (ic_writers[i]->format == format) return ic_writers[i];
  return &ic_writer_text;
}

int ic_format_from_name(const char *name, ic_format *format) {
  for (size_t i = 0; name && ic_writers[i]; i++)
    if (!strcmp(ic_writers[i]->name, name)) {
      *format = ic_writers[i]->format;
      return IC_OK;
    }
  return IC_EINVAL;
}

const char *ic_format_name(ic_format format) {
  for (size_t i = 0; ic_writers[i]; i++)
    if (ic_writers[i]->format == format) return ic_writers[i]->name;
  return NULL;
}
