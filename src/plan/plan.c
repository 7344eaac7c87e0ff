/* src/plan/plan.c — the plan: which problem a scene poses, with which numbers, by which schemes.
 *
 * Cross-key rules live here (per-key rules are in scene.c): nondimensional
 * [model] keys against physical ones, load.a0 against load.P, [layer] t, k
 * against a [surface] description, E against mu.  Keys that came from the
 * built-in default scene give way to whatever the user set instead.
 *
 * FFTW's idea: the plan is prepared once — tables read (through a cache that a sweep
 * shares), cell averages and the layer parameters t, k computed (eq. 15), alpha0 and
 * beta0 (eq. 23) or the full problem's scaling derived, the candidate schemes chosen —
 * and then executed any number of times without being changed (pipeline.c).
 */
#include "config.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plan/plan.h"
#include "util/util.h"

/* The smallest relative width (a - b)/a of the rounded corners' band that the flat punch's
 * incomplete contact is solved at (below it: refused, complete contact suggested). */
#define IC_FLAT_BAND_MIN 1e-2

typedef struct {
  const ic_scene *sc;
  int user_model, user_a0, user_P, user_layer, user_mu, user_E, user_surface, user_physical;
  int punch_profile; /* punch.profile as set (IC_PUNCH_*) */
} ctx;

static int in_section(ic_key k, const char *sec) {
  const char *n = ic_scene_name(k);
  size_t l = strlen(sec);
  return !strncmp(n, sec, l) && n[l] == '.';
}

static int superseded(const ctx *c, ic_key k) {
  if (c->user_model && (in_section(k, "material") || in_section(k, "punch") ||
                        in_section(k, "load") || in_section(k, "layer") || in_section(k, "surface")))
    return 1;
  if (k == IC_K_LOAD_P && c->user_a0) return 1;
  if (k == IC_K_LOAD_A0 && c->user_P) return 1;
  if (in_section(k, "surface") && c->user_layer) return 1;
  if (k == IC_K_MATERIAL_E && c->user_mu) return 1;
  if (k == IC_K_MATERIAL_MU && c->user_E) return 1;
  if (k == IC_K_PUNCH_R && (c->punch_profile == IC_PUNCH_POWER || c->punch_profile == IC_PUNCH_TABLE))
    return 1; /* the default R */
  return 0;
}

static int active(const ctx *c, ic_key k) {
  const ic_value *v = &c->sc->v[k];
  if (v->origin == IC_ORIGIN_UNSET) return 0;
  if (v->origin == IC_ORIGIN_DEFAULT && superseded(c, k)) return 0;
  return 1;
}

static int missing(const ic_scene *sc, char *msg, size_t len, ic_key k, const char *why) {
  return ic_scene_fail(sc, msg, len, k, "missing key (%s)", why);
}

/* Missing keys are gathered and reported in one message, so a scene missing several
 * is fixed in one round (one key keeps the single-key message). */
typedef struct {
  ic_key k[8];
  const char *why[8];
  int n;
} missing_set;

static void miss(missing_set *m, ic_key k, const char *why) {
  if (m->n < 8) m->k[m->n] = k, m->why[m->n++] = why;
}

static int report_missing(const ic_scene *sc, char *msg, size_t len, const missing_set *m) {
  if (m->n == 1) return missing(sc, msg, len, m->k[0], m->why[0]);
  size_t n = (size_t)snprintf(msg, len, "%s%smissing keys:", sc->name ? sc->name : "",
                              sc->name ? ": " : "");
  for (int i = 0; i < m->n && n < len; i++)
    n += (size_t)snprintf(msg + n, len - n, "%s %s (%s)", i ? ";" : "", ic_scene_name(m->k[i]),
                          m->why[i]);
  return IC_EINVAL;
}

static int conflict(const ic_scene *sc, char *msg, size_t len, ic_key k, ic_key other,
                    const char *why) {
  const ic_value *o = &sc->v[other];
  return ic_scene_fail(sc, msg, len, k, "conflicts with %s = %s at %s (%s)", ic_scene_name(other),
                       o->text ? o->text : "", o->where ? o->where : "?", why);
}

/* ---------------------------------------------------------------- the cache */

enum { CACHE_TABLES = 8 };

struct ic_plan_cache {
  atomic_int refs;
  struct {
    char *path;
    mg_table table;
    int periodic; /* read as a surface's (one closed period) or a punch's table */
    double fold;  /* a surface's scan folded into periods of this length (0: not folded) */
    int detrend;  /* ... with its trend removed */
  } tables[CACHE_TABLES];
  size_t ntables, reads, averagings;
  int have_avg; /* the averages of surface (tables compared by identity) */
  mg_surface surface;
  mg_averages avg;
  double time_s;
};

int ic_plan_cache_new(ic_plan_cache **out) {
  ic_plan_cache *c = calloc(1, sizeof *c);
  *out = c;
  if (!c) return IC_ENOMEM;
  atomic_init(&c->refs, 1);
  return IC_OK;
}

void ic_plan_cache_unref(ic_plan_cache *c) {
  if (!c || atomic_fetch_sub(&c->refs, 1) > 1) return;
  for (size_t i = 0; i < c->ntables; i++) {
    free(c->tables[i].path);
    mg_table_free(&c->tables[i].table);
  }
  free(c);
}

size_t ic_plan_cache_reads(const ic_plan_cache *c) { return c ? c->reads : 0; }
size_t ic_plan_cache_averagings(const ic_plan_cache *c) { return c ? c->averagings : 0; }

/* The table of key k, read once per cache (a full cache reads again, into a table the
 * plan then owns through the cache as well); periodic: a surface's, else a punch's (any ends). */
/* A table file through the cache: a punch's (periodic = 0), a surface's one period, or a
 * surface's scan made one period (fold > 0 or detrend: mg_table_condition). */
static int load_table_as(const ic_scene *sc, ic_key k, ic_plan_cache *c, const mg_table **t, int periodic,
                         double fold, int detrend, char *msg, size_t len) {
  char *path = ic_path_join(sc->dir, ic_scene_text(sc, k));
  if (!path) return IC_ENOMEM;
  for (size_t i = 0; i < c->ntables; i++)
    if (!strcmp(c->tables[i].path, path) && c->tables[i].periodic == periodic && c->tables[i].fold == fold &&
        c->tables[i].detrend == detrend) {
      free(path);
      *t = &c->tables[i].table;
      return IC_OK;
    }
  if (c->ntables == CACHE_TABLES) {
    free(path);
    return ic_scene_fail(sc, msg, len, k, "more than %d table files in one study", CACHE_TABLES);
  }
  char why[700];
  mg_table tab;
  int scan = periodic && (fold > 0.0 || detrend);
  int st = periodic && !scan ? mg_table_read(path, &tab, why, sizeof why) : mg_table_read_open(path, &tab, why, sizeof why);
  c->reads++;
  if (!st && scan) {
    mg_table raw = tab;
    st = mg_table_condition(&raw, fold, detrend, &tab, why, sizeof why);
    mg_table_free(&raw);
  }
  if (st) {
    free(path);
    return ic_scene_fail(sc, msg, len, k, "%s", why);
  }
  c->tables[c->ntables].path = path;
  c->tables[c->ntables].table = tab;
  c->tables[c->ntables].periodic = periodic;
  c->tables[c->ntables].fold = fold;
  c->tables[c->ntables].detrend = detrend;
  *t = &c->tables[c->ntables++].table;
  return IC_OK;
}

static int load_table(const ic_scene *sc, ic_key k, ic_plan_cache *c, const mg_table **t, int periodic,
                      char *msg, size_t len) {
  return load_table_as(sc, k, c, t, periodic, 0.0, 0, msg, len);
}

/* ---------------------------------------------------------------- scene -> plan */

static void solver_keys(const ctx *c, ic_plan *p) {
  const ic_scene *sc = c->sc;
  p->method = active(c, IC_K_SOLVER_METHOD) ? ic_scene_choice(sc, IC_K_SOLVER_METHOD) : IC_METHOD_AUTO;
  p->n_fixed = active(c, IC_K_SOLVER_N) ? (size_t)ic_scene_num(sc, IC_K_SOLVER_N) : 0;
  p->tol = active(c, IC_K_SOLVER_TOL) ? ic_scene_num(sc, IC_K_SOLVER_TOL) : 1e-8;
  const ic_disc_type *named =
      p->method == IC_METHOD_AUTO ? NULL : ic_scheme_by_name(ic_scene_choice_name(IC_K_SOLVER_METHOD, p->method));
  size_t n_max = named && named->n_max_default ? named->n_max_default : 2048;
  /* p->n_max stays the user's: the ladder applies each scheme's own limit */
  p->n_max = active(c, IC_K_SOLVER_N_MAX) ? (size_t)ic_scene_num(sc, IC_K_SOLVER_N_MAX) : n_max;
  p->bracket = active(c, IC_K_SOLVER_NONLINEAR) &&
               ic_scene_choice(sc, IC_K_SOLVER_NONLINEAR) == IC_NONLINEAR_BRACKET;
  p->pressure = active(c, IC_K_OUTPUT_PRESSURE) && ic_scene_num(sc, IC_K_OUTPUT_PRESSURE) != 0;
  p->points = active(c, IC_K_OUTPUT_POINTS) ? (size_t)ic_scene_num(sc, IC_K_OUTPUT_POINTS) : 41;
  p->flat_layer_set = active(c, IC_K_OUTPUT_FLAT_LAYER);
  p->flat_layer = !p->flat_layer_set || ic_scene_num(sc, IC_K_OUTPUT_FLAT_LAYER) != 0;
}

/* [model]: the nondimensional simplified problem. */
static int model_keys(const ctx *c, ic_plan *p, char *msg, size_t len) {
  const ic_scene *sc = c->sc;
  if (c->user_physical) {
    ic_key mk = IC_K_MODEL_ALPHA0; /* name the [model] key the user actually set */
    while (!ic_scene_user_set(sc, mk) && mk < IC_K_MODEL_KAPPA) mk = (ic_key)(mk + 1);
    return conflict(sc, msg, len, mk, (ic_key)(c->user_physical - 1),
                    "[model] gives the nondimensional problem; leave out the physical keys");
  }
  p->problem = IC_PROBLEM_SIMPLIFIED;
  if (active(c, IC_K_MODEL_KAPPA)) {
    if (active(c, IC_K_MODEL_ALPHA0) || active(c, IC_K_MODEL_BETA0))
      return conflict(sc, msg, len, IC_K_MODEL_KAPPA,
                      active(c, IC_K_MODEL_ALPHA0) ? IC_K_MODEL_ALPHA0 : IC_K_MODEL_BETA0,
                      "kappa selects the Winkler model, alpha0 and beta0 the two-parameter one");
    p->kappa = ic_scene_num(sc, IC_K_MODEL_KAPPA);
    p->model = p->kappa == 0 ? IC_MODEL_HERTZ : IC_MODEL_WINKLER;
    return IC_OK;
  }
  if (!active(c, IC_K_MODEL_ALPHA0))
    return missing(sc, msg, len, IC_K_MODEL_ALPHA0, "model.beta0 needs model.alpha0");
  if (!active(c, IC_K_MODEL_BETA0))
    return missing(sc, msg, len, IC_K_MODEL_BETA0, "model.alpha0 needs model.beta0");
  p->alpha0 = ic_scene_num(sc, IC_K_MODEL_ALPHA0);
  p->beta0 = ic_scene_num(sc, IC_K_MODEL_BETA0);
  /* beta0 = 0: no layer; alpha0 = 0: the layer term vanishes (doc/theory.md §2) */
  p->model = (p->beta0 == 0 || p->alpha0 == 0) ? IC_MODEL_HERTZ : IC_MODEL_TWO_PARAMETER;
  return IC_OK;
}

/* The keys punch.profile needs (into m). */
static void punch_missing(const ctx *c, missing_set *m) {
  switch (c->punch_profile) {
  case IC_PUNCH_POWER:
    if (!active(c, IC_K_PUNCH_EXPONENT)) miss(m, IC_K_PUNCH_EXPONENT, "profile = power needs its exponent");
    if (!active(c, IC_K_PUNCH_COEFFICIENT))
      miss(m, IC_K_PUNCH_COEFFICIENT, "profile = power needs its coefficient");
    break;
  case IC_PUNCH_FLAT:
    if (!active(c, IC_K_PUNCH_FLAT_HALFWIDTH))
      miss(m, IC_K_PUNCH_FLAT_HALFWIDTH, "profile = flat needs the half-width of its flat");
    if (!active(c, IC_K_PUNCH_R)) miss(m, IC_K_PUNCH_R, "profile = flat needs its corner radius R");
    break;
  case IC_PUNCH_TABLE:
    if (!active(c, IC_K_PUNCH_TABLE)) miss(m, IC_K_PUNCH_TABLE, "profile = table needs the table file");
    break;
  default:
    if (!active(c, IC_K_PUNCH_R)) miss(m, IC_K_PUNCH_R, "the cylinder radius is needed in physical units");
  }
}

/* [punch]: the shape (punch.h).  p->R is the cylinder's radius or the flat's corner radius,
 * NAN for a power law (the checks that compare a0 with R then stay silent). */
static int punch_keys(const ctx *c, ic_plan *p, char *msg, size_t len) {
  const ic_scene *sc = c->sc;
  p->tilt = active(c, IC_K_PUNCH_TILT) ? ic_scene_num(sc, IC_K_PUNCH_TILT) : 0.0;
  int no_R = c->punch_profile == IC_PUNCH_POWER || c->punch_profile == IC_PUNCH_TABLE;
  p->R = no_R ? NAN : ic_scene_num(sc, IC_K_PUNCH_R);
  switch (c->punch_profile) {
  case IC_PUNCH_POWER: {
    double k = ic_scene_num(sc, IC_K_PUNCH_EXPONENT);
    /* 0 < k < 1: the slope is infinite at the apex but integrable; the schemes collocate
     * f away from s = 0 and converge algebraically (a0 about like n^-1.5 at k = 0.5,
     * tests/test_punch_orders.c), the pressure is singular there like |x|^(k-1) */
    p->punch = ic_punch_power(ic_scene_num(sc, IC_K_PUNCH_COEFFICIENT), k);
    break;
  }
  case IC_PUNCH_FLAT:
    p->flat_b = ic_scene_num(sc, IC_K_PUNCH_FLAT_HALFWIDTH);
    p->punch = ic_punch_flat(p->flat_b, p->R);
    if (p->R == 0) {
      /* sharp corners: the contact covers the flat (complete.c); no R to compare a0 with */
      if (!(p->flat_b > 0))
        return ic_scene_fail(sc, msg, len, IC_K_PUNCH_FLAT_HALFWIDTH,
                             "a flat with sharp corners (punch.R = 0) needs a flat of half-width > 0");
      p->complete = 1;
      p->R = NAN;
    }
    break;
  case IC_PUNCH_TABLE: {
    const mg_table *t;
    int st = load_table(sc, IC_K_PUNCH_TABLE, p->cache, &t, 0, msg, len);
    if (st) return st;
    /* a table not symmetric about x = 0 is solved as the asymmetric contact (asym_keys) */
    ic_punch_table(t, &p->punch);
    break;
  }
  default:
    if (!(p->R > 0))
      return ic_scene_fail(sc, msg, len, IC_K_PUNCH_R, "out of range (expected a finite number > 0 (m))");
    p->punch = ic_punch_cylinder_of_radius(p->R);
  }
  return IC_OK;
}

/* The asymmetric contact: punch.tilt set by the user (even to 0: a sweep over the tilt keeps
 * one path and one set of outputs), or a moment (load.M, or load.eccentricity e: M = P e) with
 * the tilt unknown.  Both need the full problem; M and e exclude each other and a given tilt. */
static int asym_keys(const ctx *c, ic_plan *p, char *msg, size_t len) {
  const ic_scene *sc = c->sc;
  int tilt = ic_scene_user_set(sc, IC_K_PUNCH_TILT), M = active(c, IC_K_LOAD_M),
      e = active(c, IC_K_LOAD_ECCENTRICITY);
  if (M && e)
    return conflict(sc, msg, len, IC_K_LOAD_ECCENTRICITY, IC_K_LOAD_M,
                    "give the moment as load.M or as load.eccentricity (M = P e), not both");
  ic_key mk = M ? IC_K_LOAD_M : IC_K_LOAD_ECCENTRICITY;
  if ((M || e) && tilt)
    return conflict(sc, msg, len, mk, IC_K_PUNCH_TILT,
                    "a given moment leaves the punch free to rotate, so its tilt is solved for: "
                    "give punch.tilt or the moment, not both");
  /* an asymmetric punch (a table not symmetric about x = 0) has two unknown ends even untilted */
  int asym_punch = !ic_punch_symmetric(&p->punch);
  if (!tilt && !M && !e && !asym_punch) return IC_OK;
  if (p->problem != IC_PROBLEM_FULL && (M || e))
    return ic_scene_fail(sc, msg, len, mk,
                         "a moment is given with its load: set load.P instead of load.a0");
  if (active(c, IC_K_SOLVER_NONLINEAR) && ic_scene_choice(sc, IC_K_SOLVER_NONLINEAR) == IC_NONLINEAR_BRACKET)
    return ic_scene_fail(sc, msg, len, IC_K_SOLVER_NONLINEAR,
                         "the asymmetric contact has two or three unknowns besides the pressure, "
                         "which the bracketing path (one unknown) cannot solve: use kinsol");
  if (p->complete)
    return ic_scene_fail(sc, msg, len, tilt ? IC_K_PUNCH_TILT : mk,
                         "a flat with sharp corners (punch.R = 0) is solved in complete contact "
                         "only centred and untilted: under a tilt or a moment one corner may lift "
                         "off, a contact singular at one end and bounded at the other, which is "
                         "not supported; give the corners a radius (punch.R > 0)");
  p->asym = 1;
  p->moment_given = M || e;
  p->M = M ? ic_scene_num(sc, IC_K_LOAD_M) : e ? p->P * ic_scene_num(sc, IC_K_LOAD_ECCENTRICITY) : 0.0;
  return IC_OK;
}

/* punch.E and punch.nu: the punch's own half-plane compliance in series with the
 * half-space's (two elastic bodies, no friction); without them the punch is rigid. */
static int elastic_punch(const ctx *c, ic_plan *p, char *msg, size_t len) {
  const ic_scene *sc = c->sc;
  double Estar = p->E / (1.0 - p->nu * p->nu);
  p->mu_c = p->mu;
  p->E_composite = Estar;
  if (!active(c, IC_K_PUNCH_E)) return IC_OK;
  if (!active(c, IC_K_PUNCH_NU)) return missing(sc, msg, len, IC_K_PUNCH_NU, "an elastic punch (punch.E) needs its Poisson's ratio");
  p->elastic_punch = 1;
  p->E_punch = ic_scene_num(sc, IC_K_PUNCH_E);
  p->nu_punch = ic_scene_num(sc, IC_K_PUNCH_NU);
  p->E_composite = 1.0 / (1.0 / Estar + (1.0 - p->nu_punch * p->nu_punch) / p->E_punch);
  p->mu_c = 0.5 * (1.0 - p->nu) * p->E_composite;
  return IC_OK;
}

/* [material], [punch], [load]: the physical problem's solid, cylinder and load. */
static int material_and_load(const ctx *c, ic_plan *p, char *msg, size_t len) {
  const ic_scene *sc = c->sc;
  if (active(c, IC_K_MATERIAL_E) && active(c, IC_K_MATERIAL_MU))
    return conflict(sc, msg, len, IC_K_MATERIAL_MU, IC_K_MATERIAL_E, "give E or mu, not both");
  missing_set m = {0};
  if (!active(c, IC_K_MATERIAL_NU)) miss(&m, IC_K_MATERIAL_NU, "Poisson's ratio is needed in physical units");
  if (!active(c, IC_K_MATERIAL_MU) && !active(c, IC_K_MATERIAL_E))
    miss(&m, IC_K_MATERIAL_E, "material.E or material.mu is needed");
  punch_missing(c, &m);
  if (!active(c, IC_K_LOAD_A0) && !active(c, IC_K_LOAD_P))
    miss(&m, IC_K_LOAD_P, "load.P (full problem) or load.a0 (simplified)");
  if (m.n) return report_missing(sc, msg, len, &m);
  p->nu = ic_scene_num(sc, IC_K_MATERIAL_NU);
  if (active(c, IC_K_MATERIAL_MU)) {
    p->mu = ic_scene_num(sc, IC_K_MATERIAL_MU);
    p->E = 2.0 * p->mu * (1.0 + p->nu);
  } else {
    p->E = ic_scene_num(sc, IC_K_MATERIAL_E);
    p->mu = p->E / (2.0 * (1.0 + p->nu));
  }
  p->lambda = 2.0 * p->mu * p->nu / (1.0 - 2.0 * p->nu);
  int st = punch_keys(c, p, msg, len);
  if (st) return st;
  if ((st = elastic_punch(c, p, msg, len))) return st;
  if (active(c, IC_K_LOAD_A0) && active(c, IC_K_LOAD_P))
    return conflict(sc, msg, len, IC_K_LOAD_P, IC_K_LOAD_A0,
                    "load.a0 prescribes the half-width (simplified problem), load.P the load "
                    "(full problem): give one");
  if (p->complete) {
    if (active(c, IC_K_LOAD_A0))
      return ic_scene_fail(sc, msg, len, IC_K_LOAD_A0,
                           "a flat with sharp corners (punch.R = 0) is in complete contact over its "
                           "flat: the half-width is punch.flat_halfwidth; give the load (load.P)");
    p->problem = IC_PROBLEM_FULL;
    p->P = ic_scene_num(sc, IC_K_LOAD_P);
    p->a_H = p->flat_b; /* the contact's width is the flat's, on any boundary */
    return IC_OK;
  }
  if (active(c, IC_K_LOAD_A0)) {
    p->problem = IC_PROBLEM_SIMPLIFIED;
    p->a0_given = ic_scene_num(sc, IC_K_LOAD_A0);
    p->a_H = p->a0_given;
    if (c->punch_profile == IC_PUNCH_FLAT && !(p->a_H > ic_scene_num(sc, IC_K_PUNCH_FLAT_HALFWIDTH)))
      return ic_scene_fail(sc, msg, len, IC_K_LOAD_A0,
                           "the contact must be wider than the flat (punch.flat_halfwidth): a flat in "
                           "complete contact has square-root singular edges, not yet supported");
  } else {
    p->problem = IC_PROBLEM_FULL;
    p->P = ic_scene_num(sc, IC_K_LOAD_P);
    p->a_H = ic_punch_width_from_load(&p->punch, p->mu_c, p->nu, p->P);
  }
  if (c->punch_profile == IC_PUNCH_FLAT) {
    /* The rounded corners carry the pressure from the flat's edge b to the contact's edge a:
     * a band of relative width (a - b)/a.  Below 1e-2 the schemes' first levels have no node
     * in it (the right-hand side vanishes at every node: singular at n = 3 or 8 on the plane,
     * measured for b = 0.2 mm), and the contact is, to that resolution, complete. */
    double b = ic_scene_num(sc, IC_K_PUNCH_FLAT_HALFWIDTH), band = (p->a_H - b) / p->a_H;
    if (b > 0 && band < IC_FLAT_BAND_MIN)
      return ic_scene_fail(sc, msg, len, IC_K_PUNCH_R,
                           "the corners are so sharp that the contact (plane-boundary half-width "
                           "%.6g m) reaches only %.2g of it beyond the flat (half-width %.6g m): the "
                           "incomplete contact cannot be told from complete contact at the solver's "
                           "resolution; set punch.R = 0 to solve it as complete contact",
                           p->a_H, band, b);
  }
  int st2 = asym_keys(c, p, msg, len);
  if (st2) return st2;
  double X = ic_punch_range(&p->punch);
  if (!(p->a_H <= X))
    return ic_scene_fail(sc, msg, len, p->problem == IC_PROBLEM_FULL ? IC_K_LOAD_P : IC_K_LOAD_A0,
                         "the contact (half-width %s %.6g m) would leave the punch table's range "
                         "(|x| <= %.6g m): extend punch.table",
                         p->problem == IC_PROBLEM_FULL ? "above" : "", p->problem == IC_PROBLEM_FULL ? X : p->a_H, X);
  /* rho = a0/a_H: what a punch that is not scale-free measures its width in */
  ic_punch_set_reference(&p->punch, p->a_H);
  return IC_OK;
}

/* A surface check's message names "surface.KEY": prefix the scene position of that key. */
static int surface_failed(const ctx *c, const char *why, char *msg, size_t len) {
  const ic_scene *sc = c->sc;
  ic_key named = IC_K_SURFACE_PROFILE;
  for (int k = 0; k < IC_NKEYS; k++)
    if (in_section((ic_key)k, "surface") && strstr(why, ic_scene_name((ic_key)k)) && active(c, (ic_key)k)) {
      named = (ic_key)k;
      if (strstr(why, ic_scene_name((ic_key)k))[strlen(ic_scene_name((ic_key)k))] != '_') break;
    }
  const ic_value *v = &sc->v[named];
  snprintf(msg, len, "%s: %s", v->where ? v->where : "<scene>", why);
  return IC_EINVAL;
}

/* [surface]: the micro-geometry that the averages of eq. (15) are taken over. */
static int surface_keys(const ctx *c, ic_plan *p, int prof, char *msg, size_t len) {
  const ic_scene *sc = c->sc;
  mg_surface *s = &p->surface;
  s->profile = prof == IC_PROFILE_SINE ? MG_PROFILE_SINE
               : prof == IC_PROFILE_TRIANGLE ? MG_PROFILE_TRIANGLE : MG_PROFILE_TABLE;
  missing_set m = {0};
  if (prof != IC_PROFILE_TABLE) {
    if (!active(c, IC_K_SURFACE_AMPLITUDE)) miss(&m, IC_K_SURFACE_AMPLITUDE, "the profile needs its amplitude A");
    if (!active(c, IC_K_SURFACE_PERIOD)) miss(&m, IC_K_SURFACE_PERIOD, "the profile needs its period l");
  }
  if (!active(c, IC_K_SURFACE_H)) miss(&m, IC_K_SURFACE_H, "the layer depth H is needed");
  if (m.n) return report_missing(sc, msg, len, &m);
  if (prof != IC_PROFILE_TABLE) s->amplitude = ic_scene_num(sc, IC_K_SURFACE_AMPLITUDE);
  s->period = active(c, IC_K_SURFACE_PERIOD) ? ic_scene_num(sc, IC_K_SURFACE_PERIOD) : 0.0;
  s->H = ic_scene_num(sc, IC_K_SURFACE_H);
  int shape = active(c, IC_K_SURFACE_SHAPE) ? ic_scene_choice(sc, IC_K_SURFACE_SHAPE) : IC_SHAPE_SINE;
  s->shape = shape == IC_SHAPE_SINE ? MG_SHAPE_SINE : shape == IC_SHAPE_SAWTOOTH ? MG_SHAPE_SAWTOOTH : MG_SHAPE_TABLE;
  int decay = active(c, IC_K_SURFACE_DECAY) ? ic_scene_choice(sc, IC_K_SURFACE_DECAY) : IC_DECAY_LINEAR;
  s->decay = decay == IC_DECAY_LINEAR ? MG_DECAY_LINEAR : decay == IC_DECAY_QUADRATIC ? MG_DECAY_QUADRATIC : MG_DECAY_SINH;
  if (s->decay == MG_DECAY_SINH) {
    if (!active(c, IC_K_SURFACE_DECAY_GAMMA))
      return missing(sc, msg, len, IC_K_SURFACE_DECAY_GAMMA, "decay = sinh needs its rate");
    s->decay_gamma = ic_scene_num(sc, IC_K_SURFACE_DECAY_GAMMA);
  }
  int st;
  /* measured scans: folded into one period of surface.period, detrended */
  int fold = active(c, IC_K_SURFACE_FOLD) && ic_scene_num(sc, IC_K_SURFACE_FOLD) != 0;
  int detrend = active(c, IC_K_SURFACE_DETREND) && ic_scene_num(sc, IC_K_SURFACE_DETREND) != 0;
  if (fold && !(s->period > 0.0))
    return missing(sc, msg, len, IC_K_SURFACE_PERIOD, "surface.fold averages the scan's periods of this length");
  double fold_l = fold ? s->period : 0.0;
  if (prof == IC_PROFILE_TABLE) {
    if (!active(c, IC_K_SURFACE_TABLE))
      return missing(sc, msg, len, IC_K_SURFACE_TABLE, "profile = table needs the table file");
    if ((st = load_table_as(sc, IC_K_SURFACE_TABLE, p->cache, &s->profile_table, 1, fold_l, detrend, msg, len)))
      return st;
  }
  if (s->shape == MG_SHAPE_TABLE) {
    if (!active(c, IC_K_SURFACE_SHAPE_TABLE))
      return missing(sc, msg, len, IC_K_SURFACE_SHAPE_TABLE, "shape = table needs the table file");
    if ((st = load_table_as(sc, IC_K_SURFACE_SHAPE_TABLE, p->cache, &s->shape_table, 1, fold_l, detrend, msg, len)))
      return st;
  }
  char why[700];
  if (mg_surface_check(s, why, sizeof why)) return surface_failed(c, why, msg, len);
  p->averaging = 1;
  return IC_OK;
}

/* [layer] t, k given, or a [surface] to average over, or neither (a plane: Hertz). */
static int layer_keys(const ctx *c, ic_plan *p, char *msg, size_t len) {
  const ic_scene *sc = c->sc;
  int have_t = active(c, IC_K_LAYER_T), have_k = active(c, IC_K_LAYER_K);
  if (have_t || have_k) {
    if (!have_t) return missing(sc, msg, len, IC_K_LAYER_T, "layer.k needs layer.t");
    if (!have_k) return missing(sc, msg, len, IC_K_LAYER_K, "layer.t needs layer.k");
    if (c->user_surface)
      for (int k = 0; k < IC_NKEYS; k++)
        if (in_section((ic_key)k, "surface") && ic_scene_user_set(sc, (ic_key)k))
          return conflict(sc, msg, len, (ic_key)k, IC_K_LAYER_T,
                          "t and k given directly replace the surface description");
    p->t = ic_scene_num(sc, IC_K_LAYER_T);
    p->k = ic_scene_num(sc, IC_K_LAYER_K);
    p->model = p->t == 0 ? IC_MODEL_WINKLER : IC_MODEL_TWO_PARAMETER;
    return IC_OK;
  }
  int prof = active(c, IC_K_SURFACE_PROFILE) ? ic_scene_choice(sc, IC_K_SURFACE_PROFILE) : IC_PROFILE_NONE;
  if (prof == IC_PROFILE_NONE) {
    p->model = IC_MODEL_HERTZ;
    return IC_OK;
  }
  p->model = IC_MODEL_TWO_PARAMETER;
  return surface_keys(c, p, prof, msg, len);
}

/* The cell averages and t, k of eq. (15), from the cache when its surface is this one. */
static int microgeometry(ic_plan *p, char *msg, size_t len) {
  ic_plan_cache *c = p->cache;
  char why[700] = "";
  int st = IC_OK;
  if (!(c->have_avg && !memcmp(&c->surface, &p->surface, sizeof p->surface))) {
    double ta = ic_clock();
    c->have_avg = 0;
    st = mg_averages_compute(&p->surface, &c->avg, why, sizeof why);
    c->averagings++;
    c->time_s = ic_clock() - ta;
    if (st == IC_OK) c->surface = p->surface, c->have_avg = 1;
  }
  p->time_microgeometry_s = c->time_s;
  if (st == IC_OK) {
    p->avg = c->avg;
    st = mg_parameters(&p->avg, p->mu, p->lambda, &p->t, &p->k, why, sizeof why);
  }
  if (st) snprintf(msg, len, "micro-geometry: %s", why);
  return st;
}

/* alpha0, beta0 (eq. 23) or kappa of the physical scene, and the full problem's scaling in
 * rho = a0/a_H; a layer without shear stiffness (t = 0) is the Winkler model. */
static void layer_parameters(ic_plan *p) {
  if (p->physical && p->model == IC_MODEL_HERTZ && (!ic_punch_plane_closed_form(&p->punch) || p->asym)) {
    /* the plane boundary of another punch is solved, not looked up: coef = 0 (the kernel's
     * alpha0 = 1 is then immaterial) */
    p->scaling = (ic_scaling){.Ahat = 1.0, .Chat = 0.0, .cpow = 1.0};
    return;
  }
  if (!p->physical || p->model == IC_MODEL_HERTZ) return;
  if (p->model == IC_MODEL_TWO_PARAMETER && !(p->t > 0)) p->model = IC_MODEL_WINKLER;
  if (p->model == IC_MODEL_TWO_PARAMETER) {
    p->ell = sqrt(2.0 * p->t / p->k);
    double c = p->mu_c / (4.0 * p->t * (1.0 - p->nu));
    p->alpha0 = p->ell / p->a_H;
    p->beta0 = p->a_H * c;
    p->scaling = (ic_scaling){.Ahat = p->ell / p->a_H, .Chat = p->a_H * c, .cpow = 1.0};
  } else {
    double c = p->mu_c / (2.0 * p->k * (1.0 - p->nu));
    p->kappa = c / p->a_H;
    p->scaling = (ic_scaling){.Ahat = 0.0, .Chat = c / p->a_H, .cpow = -1.0};
  }
}

static double cost_of(const ic_disc_type *t, const ic_disc_regime *g) {
  return t->cost ? t->cost(g) : INFINITY;
}

/* solver.method = auto: the candidates cheapest first at the regime's tolerance (insertion
 * sort: stable, so equal costs keep the ic_schemes order; the spectral scheme, which has no
 * cost, stays the last resort). */
static void by_cost(ic_plan *p) {
  for (size_t i = 1; i < p->ncandidates; i++) {
    const ic_disc_type *t = p->candidates[i];
    double c = cost_of(t, &p->regime);
    size_t j = i;
    for (; j > 0 && cost_of(p->candidates[j - 1], &p->regime) > c; j--) p->candidates[j] = p->candidates[j - 1];
    p->candidates[j] = t;
  }
}

/* The schemes to try, in order, and the regime they judge by.  solver.method = auto: every
 * automatic scheme of the model whose range of n holds solver.n; a named scheme: itself,
 * or the scheme that takes its place for the Winkler model. */
static int candidates(const ctx *c, ic_plan *p, char *msg, size_t len) {
  const ic_scene *sc = c->sc;
  unsigned want = p->model == IC_MODEL_WINKLER ? IC_DISC_WINKLER : IC_DISC_KERNEL;
  const ic_disc_type *last = NULL;
  p->ncandidates = 0;
  p->automatic = p->method == IC_METHOD_AUTO;
  if (p->automatic) {
    for (size_t i = 0; ic_schemes[i] && p->ncandidates < IC_MAX_CANDIDATES; i++) {
      const ic_disc_type *t = ic_schemes[i];
      if (!t->automatic || !(t->models & want)) continue;
      last = t;
      if (!p->n_fixed || (p->n_fixed >= t->n_min && p->n_fixed <= t->n_max)) p->candidates[p->ncandidates++] = t;
    }
  } else {
    const ic_disc_type *t = ic_scheme_by_name(ic_scene_choice_name(IC_K_SOLVER_METHOD, p->method));
    if (t && !(t->models & want)) t = t->winkler_form;
    if (!t)
      return ic_scene_fail(sc, msg, len, IC_K_SOLVER_METHOD, "the paper's scheme has no Winkler form%s; use solver.method = auto",
                           p->physical ? " (t = 0)" : "");
    p->candidates[p->ncandidates++] = last = t;
  }
  if (p->n_fixed && (!p->ncandidates || p->n_fixed < p->candidates[0]->n_min || p->n_fixed > p->candidates[0]->n_max))
    return ic_scene_fail(sc, msg, len, IC_K_SOLVER_N, "out of range for the %s scheme (expected %zu..%zu)",
                         last->name, last->n_min, last->n_max);
  int full = p->problem == IC_PROBLEM_FULL;
  p->regime = (ic_disc_regime){
      .kernel = p->model == IC_MODEL_TWO_PARAMETER,
      .full = full,
      .alpha0 = full ? p->scaling.Ahat : p->alpha0,
      .beta0 = full ? p->scaling.Chat : p->beta0,
      /* the full problem's rho = a0/a_H stays in about [1, 1.3] */
      .alpha_lo = full ? p->scaling.Ahat / 1.3 : p->alpha0,
      .beta_hi = full ? p->scaling.Chat * 1.3 : p->beta0,
      .rough = ic_punch_smooth(&p->punch) ? NULL : p->punch.type->name,
      .breakpoints = ic_punch_breakpoints(&p->punch, NULL, NULL, 0),
      .tol = p->tol,
  };
  /* a scheme that is a candidate only where it applies (the panel scheme) is no fallback */
  size_t kept = 0;
  for (size_t i = 0; i < p->ncandidates; i++) {
    const ic_disc_type *t = p->candidates[i];
    char why[512];
    if (!p->automatic || t->automatic != IC_DISC_AUTO_WHERE_APPLICABLE || t->applicable(&p->regime, why, sizeof why))
      p->candidates[kept++] = t;
  }
  p->ncandidates = kept;
  /* a fixed solver.n is not solved to a tolerance: the table's order (enriched in its range
   * of n, then mapped, then spectral), as documented, whatever solver.tol says */
  if (p->automatic && !p->n_fixed) by_cost(p);
  return IC_OK;
}

/* Keys the user set that this scene makes irrelevant: a warning each, not an error (a
 * scene may keep them for the next run), but not silence either. */
static void warn_unused(const ic_scene *sc, ic_plan *p) {
  int prof = sc->v[IC_K_SURFACE_PROFILE].origin != IC_ORIGIN_UNSET ? ic_scene_choice(sc, IC_K_SURFACE_PROFILE) : IC_PROFILE_NONE;
  for (int k = 0; k < IC_NKEYS; k++) {
    if (!ic_scene_user_set(sc, (ic_key)k)) continue;
    const char *why = NULL;
    if (p->physical && !p->averaging && in_section((ic_key)k, "surface") && k != IC_K_SURFACE_PROFILE)
      why = "the surface is plane (surface.profile = none)";
    else if (p->averaging && k == IC_K_SURFACE_AMPLITUDE && prof == IC_PROFILE_TABLE)
      why = "surface.profile = table takes h0 from surface.table";
    else if (p->averaging && k == IC_K_SURFACE_TABLE && prof != IC_PROFILE_TABLE)
      why = "surface.profile is not table";
    else if (p->averaging && k == IC_K_SURFACE_SHAPE_TABLE && p->surface.shape != MG_SHAPE_TABLE)
      why = "surface.shape is not table";
    else if (p->averaging && (k == IC_K_SURFACE_FOLD || k == IC_K_SURFACE_DETREND) && prof != IC_PROFILE_TABLE &&
             p->surface.shape != MG_SHAPE_TABLE)
      why = "neither surface.profile nor surface.shape is a table";
    else if (p->physical && k == IC_K_PUNCH_NU && !p->elastic_punch)
      why = "punch.E is not given: the punch is rigid";
    else if (p->averaging && k == IC_K_SURFACE_DECAY_GAMMA && p->surface.decay != MG_DECAY_SINH)
      why = "surface.decay is not sinh";
    else if (k == IC_K_SOLVER_N_MAX && p->n_fixed)
      why = "solver.n fixes the resolution";
    else if (p->asym && k == IC_K_SOLVER_METHOD && ic_scene_choice(sc, IC_K_SOLVER_METHOD) != IC_METHOD_AUTO)
      why = "the asymmetric contact (punch.tilt, load.M or load.eccentricity) is solved on its own "
            "unreduced Chebyshev basis";
    else if (k == IC_K_SOLVER_NONLINEAR && p->problem != IC_PROBLEM_FULL)
      why = "only the full problem (load.P given) is nonlinear";
    if (why) {
      char w[512];
      snprintf(w, sizeof w, "%s: %s = %s has no effect: %s", sc->v[k].where ? sc->v[k].where : "<scene>",
               ic_scene_name((ic_key)k), sc->v[k].text ? sc->v[k].text : "", why);
      ic_warning_add(p->warnings, &p->nwarnings, IC_MAX_WARNINGS, w);
    }
  }
}

static void user_keys(ctx *c) {
  const ic_scene *sc = c->sc;
  for (int k = 0; k < IC_NKEYS; k++) {
    if (!ic_scene_user_set(sc, (ic_key)k)) continue;
    if (in_section((ic_key)k, "model")) c->user_model = 1;
    if (in_section((ic_key)k, "surface")) c->user_surface = 1;
    if (in_section((ic_key)k, "material") || in_section((ic_key)k, "punch") ||
        in_section((ic_key)k, "load") || in_section((ic_key)k, "layer") ||
        in_section((ic_key)k, "surface"))
      c->user_physical = (int)k + 1;
  }
  c->user_a0 = ic_scene_user_set(sc, IC_K_LOAD_A0);
  c->user_P = ic_scene_user_set(sc, IC_K_LOAD_P);
  c->user_layer = ic_scene_user_set(sc, IC_K_LAYER_T) || ic_scene_user_set(sc, IC_K_LAYER_K);
  c->user_mu = ic_scene_user_set(sc, IC_K_MATERIAL_MU);
  c->user_E = ic_scene_user_set(sc, IC_K_MATERIAL_E);
  c->punch_profile = sc->v[IC_K_PUNCH_PROFILE].origin != IC_ORIGIN_UNSET ? ic_scene_choice(sc, IC_K_PUNCH_PROFILE)
                                                                          : IC_PUNCH_CYLINDER;
}

/* The scene's keys into p, then (unless numbers_only) the micro-geometry stage, the layer
 * parameters and the schemes.  *ran gets the stages that ran. */
static int prepare(const ic_scene *sc, ic_plan *p, int numbers_only, unsigned *ran, char *msg, size_t len) {
  ctx c = {.sc = sc};
  user_keys(&c);
  p->punch = *ic_punch_cylinder(); /* nondimensional scenes: the shape alone */
  solver_keys(&c, p);
  int st;
  if (c.user_model)
    st = model_keys(&c, p, msg, len);
  else {
    p->physical = 1;
    if (!(st = material_and_load(&c, p, msg, len))) st = layer_keys(&c, p, msg, len);
  }
  if (st || numbers_only) return st;
  /* a scheme without a Winkler form is refused before the averages are computed */
  if (p->model == IC_MODEL_WINKLER && (st = candidates(&c, p, msg, len))) return st;
  warn_unused(sc, p);
  if (p->averaging) {
    *ran |= IC_STAGE_MICROGEOMETRY;
    if ((st = microgeometry(p, msg, len))) return st;
  }
  layer_parameters(p);
  if (p->complete && p->model == IC_MODEL_WINKLER)
    return ic_scene_fail(sc, msg, len, IC_K_PUNCH_R,
                         "a flat with sharp corners (punch.R = 0) is in complete contact with "
                         "square-root singular edges, which the Winkler layer (t = 0) cannot carry: "
                         "its displacement p/k would be infinite at the corners; round them "
                         "(punch.R > 0) or give the layer a shear stiffness (t > 0)");
  p->peak_bounded = ic_punch_pressure_bounded(&p->punch);
  return candidates(&c, p, msg, len);
}

int ic_plan_prepare(const ic_scene *sc, ic_plan_cache *cache, int numbers_only, ic_plan **out,
                    unsigned *stages, char *msg, size_t len) {
  unsigned ran = IC_STAGE_SCENE | IC_STAGE_PARAMETERS;
  *out = NULL;
  ic_gsl_quiet(); /* the averages and the solves report GSL's errors as codes */
  ic_plan *p = calloc(1, sizeof *p);
  int st = p ? IC_OK : IC_ENOMEM;
  if (p) {
    atomic_init(&p->refs, 1);
    if (cache) {
      atomic_fetch_add(&cache->refs, 1);
      p->cache = cache;
    } else
      st = ic_plan_cache_new(&p->cache);
  }
  if (!st) st = prepare(sc, p, numbers_only, &ran, msg, len);
  if (stages) *stages = ran;
  if (st) {
    ic_plan_unref(p);
    return st;
  }
  *out = p;
  return IC_OK;
}

int ic_plan_with_scheme(const ic_plan *p, const ic_disc_type *t, size_t n, ic_plan **out,
                        char *msg, size_t msglen) {
  *out = NULL;
  unsigned want = p->model == IC_MODEL_WINKLER ? IC_DISC_WINKLER : IC_DISC_KERNEL;
  if (t && !(t->models & want)) t = t->winkler_form;
  if (!t) {
    snprintf(msg, msglen, "no scheme of that name solves the %s model",
             p->model == IC_MODEL_WINKLER ? "Winkler" : "two-parameter");
    return IC_EUNSUP;
  }
  if (n < t->n_min || n > t->n_max) {
    snprintf(msg, msglen, "n = %zu is out of range for the %s scheme (expected %zu..%zu)", n, t->name,
             t->n_min, t->n_max);
    return IC_EINVAL;
  }
  ic_plan *q = malloc(sizeof *q);
  if (!q) return IC_ENOMEM;
  *q = *p;
  atomic_init(&q->refs, 1);
  atomic_fetch_add(&q->cache->refs, 1);
  for (size_t i = 0; i < q->nwarnings; i++)
    if (!(q->warnings[i] = ic_strdup(p->warnings[i]))) q->nwarnings = i;
  q->automatic = 0;
  q->candidates[0] = t;
  q->ncandidates = 1;
  q->n_fixed = n;
  *out = q;
  return IC_OK;
}

/* Results may be freed on any thread: the count is atomic. */
const ic_plan *ic_plan_ref(const ic_plan *p) {
  if (p) atomic_fetch_add(&((ic_plan *)p)->refs, 1); /* the count is not the plan's content */
  return p;
}

void ic_plan_unref(const ic_plan *cp) {
  ic_plan *p = (ic_plan *)cp;
  if (!p || atomic_fetch_sub(&p->refs, 1) > 1) return;
  for (size_t i = 0; i < p->nwarnings; i++) free(p->warnings[i]);
  ic_plan_cache_unref(p->cache);
  free(p);
}
