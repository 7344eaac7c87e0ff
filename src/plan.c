/* src/plan.c — model parameters: which problem a scene poses and with which numbers.
 *
 * Cross-key rules live here (per-key rules are in scene.c): nondimensional
 * [model] keys against physical ones, load.a0 against load.P, [layer] t, k
 * against a [surface] description, E against mu.  Keys that came from the
 * built-in default scene give way to whatever the user set instead.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "result.h"
#include "util.h"

typedef struct {
  const ic_scene *sc;
  int user_model, user_a0, user_P, user_layer, user_mu, user_E, user_surface, user_physical;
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

static int load_table(const ic_scene *sc, ic_key k, mg_table *t, char *msg, size_t len) {
  char *path = ic_path_join(sc->dir, ic_scene_text(sc, k));
  if (!path) return IC_ENOMEM;
  char why[700];
  int st = mg_table_read(path, t, why, sizeof why);
  free(path);
  if (st) ic_scene_fail(sc, msg, len, k, "%s", why);
  return st;
}

int ic_plan_make(const ic_scene *sc, ic_plan *p, char *msg, size_t len) {
  memset(p, 0, sizeof *p);
  ctx c = {.sc = sc};
  for (int k = 0; k < IC_NKEYS; k++) {
    if (!ic_scene_user_set(sc, (ic_key)k)) continue;
    if (in_section((ic_key)k, "model")) c.user_model = 1;
    if (in_section((ic_key)k, "surface")) c.user_surface = 1;
    if (in_section((ic_key)k, "material") || in_section((ic_key)k, "punch") ||
        in_section((ic_key)k, "load") || in_section((ic_key)k, "layer") ||
        in_section((ic_key)k, "surface"))
      c.user_physical = (int)k + 1;
  }
  c.user_a0 = ic_scene_user_set(sc, IC_K_LOAD_A0);
  c.user_P = ic_scene_user_set(sc, IC_K_LOAD_P);
  c.user_layer = ic_scene_user_set(sc, IC_K_LAYER_T) || ic_scene_user_set(sc, IC_K_LAYER_K);
  c.user_mu = ic_scene_user_set(sc, IC_K_MATERIAL_MU);
  c.user_E = ic_scene_user_set(sc, IC_K_MATERIAL_E);

  /* ---- solver and output keys (apply to every problem) */
  p->method = active(&c, IC_K_SOLVER_METHOD) ? ic_scene_choice(sc, IC_K_SOLVER_METHOD) : IC_METHOD_AUTO;
  p->n_fixed = active(&c, IC_K_SOLVER_N) ? (size_t)ic_scene_num(sc, IC_K_SOLVER_N) : 0;
  /* auto: the enriched scheme, which reaches 1e-10 at n ~ 20-45; beyond its
   * range of n (its edge functions then become numerically dependent on the
   * polynomial modes) the plain spectral scheme, also when the enriched
   * ladder fails to meet solver.tol (solve.c) */
  p->disc = p->method == IC_METHOD_PAPER      ? &ic_disc_paper
            : p->method == IC_METHOD_SPECTRAL ? &ic_disc_spectral
                                              : &ic_disc_enriched;
  if (p->method == IC_METHOD_AUTO && p->n_fixed &&
      (p->n_fixed < ic_disc_enriched.n_min || p->n_fixed > ic_disc_enriched.n_max))
    p->disc = &ic_disc_spectral;
  p->tol = active(&c, IC_K_SOLVER_TOL) ? ic_scene_num(sc, IC_K_SOLVER_TOL) : 1e-8;
  p->n_max = active(&c, IC_K_SOLVER_N_MAX) ? (size_t)ic_scene_num(sc, IC_K_SOLVER_N_MAX)
                                           : (p->method == IC_METHOD_PAPER ? 4095 : 2048);
  p->bracket = active(&c, IC_K_SOLVER_NONLINEAR) &&
               ic_scene_choice(sc, IC_K_SOLVER_NONLINEAR) == IC_NONLINEAR_BRACKET;
  p->pressure = active(&c, IC_K_OUTPUT_PRESSURE) && ic_scene_num(sc, IC_K_OUTPUT_PRESSURE) != 0;
  p->points = active(&c, IC_K_OUTPUT_POINTS) ? (size_t)ic_scene_num(sc, IC_K_OUTPUT_POINTS) : 41;
  /* ---- nondimensional scenes */
  if (c.user_model) {
    if (c.user_physical) {
      ic_key mk = IC_K_MODEL_ALPHA0; /* name the [model] key the user actually set */
      while (!ic_scene_user_set(sc, mk) && mk < IC_K_MODEL_KAPPA) mk = (ic_key)(mk + 1);
      return conflict(sc, msg, len, mk, (ic_key)(c.user_physical - 1),
                      "[model] gives the nondimensional problem; leave out the physical keys");
    }
    p->problem = IC_PROBLEM_SIMPLIFIED;
    if (active(&c, IC_K_MODEL_KAPPA)) {
      if (active(&c, IC_K_MODEL_ALPHA0) || active(&c, IC_K_MODEL_BETA0))
        return conflict(sc, msg, len, IC_K_MODEL_KAPPA,
                        active(&c, IC_K_MODEL_ALPHA0) ? IC_K_MODEL_ALPHA0 : IC_K_MODEL_BETA0,
                        "kappa selects the Winkler model, alpha0 and beta0 the two-parameter one");
      p->kappa = ic_scene_num(sc, IC_K_MODEL_KAPPA);
      p->model = p->kappa == 0 ? IC_MODEL_HERTZ : IC_MODEL_WINKLER;
    } else {
      if (!active(&c, IC_K_MODEL_ALPHA0))
        return missing(sc, msg, len, IC_K_MODEL_ALPHA0, "model.beta0 needs model.alpha0");
      if (!active(&c, IC_K_MODEL_BETA0))
        return missing(sc, msg, len, IC_K_MODEL_BETA0, "model.alpha0 needs model.beta0");
      p->alpha0 = ic_scene_num(sc, IC_K_MODEL_ALPHA0);
      p->beta0 = ic_scene_num(sc, IC_K_MODEL_BETA0);
      /* beta0 = 0: no layer; alpha0 = 0: the layer term vanishes (doc/theory.md §2) */
      p->model = (p->beta0 == 0 || p->alpha0 == 0) ? IC_MODEL_HERTZ : IC_MODEL_TWO_PARAMETER;
    }
    goto finish;
  }

  /* ---- physical scenes */
  p->physical = 1;
  if (active(&c, IC_K_MATERIAL_E) && active(&c, IC_K_MATERIAL_MU))
    return conflict(sc, msg, len, IC_K_MATERIAL_MU, IC_K_MATERIAL_E, "give E or mu, not both");
  {
    missing_set m = {0};
    if (!active(&c, IC_K_MATERIAL_NU)) miss(&m, IC_K_MATERIAL_NU, "Poisson's ratio is needed in physical units");
    if (!active(&c, IC_K_MATERIAL_MU) && !active(&c, IC_K_MATERIAL_E))
      miss(&m, IC_K_MATERIAL_E, "material.E or material.mu is needed");
    if (!active(&c, IC_K_PUNCH_R)) miss(&m, IC_K_PUNCH_R, "the cylinder radius is needed in physical units");
    if (!active(&c, IC_K_LOAD_A0) && !active(&c, IC_K_LOAD_P))
      miss(&m, IC_K_LOAD_P, "load.P (full problem) or load.a0 (simplified)");
    if (m.n) return report_missing(sc, msg, len, &m);
  }
  p->nu = ic_scene_num(sc, IC_K_MATERIAL_NU);
  if (active(&c, IC_K_MATERIAL_MU)) {
    p->mu = ic_scene_num(sc, IC_K_MATERIAL_MU);
    p->E = 2.0 * p->mu * (1.0 + p->nu);
  } else if (active(&c, IC_K_MATERIAL_E)) {
    p->E = ic_scene_num(sc, IC_K_MATERIAL_E);
    p->mu = p->E / (2.0 * (1.0 + p->nu));
  } else
    return missing(sc, msg, len, IC_K_MATERIAL_E, "material.E or material.mu is needed");
  p->lambda = 2.0 * p->mu * p->nu / (1.0 - 2.0 * p->nu);
  if (!active(&c, IC_K_PUNCH_R))
    return missing(sc, msg, len, IC_K_PUNCH_R, "the cylinder radius is needed in physical units");
  p->R = ic_scene_num(sc, IC_K_PUNCH_R);
  if (active(&c, IC_K_LOAD_A0) && active(&c, IC_K_LOAD_P))
    return conflict(sc, msg, len, IC_K_LOAD_P, IC_K_LOAD_A0,
                    "load.a0 prescribes the half-width (simplified problem), load.P the load "
                    "(full problem): give one");
  if (active(&c, IC_K_LOAD_A0)) {
    p->problem = IC_PROBLEM_SIMPLIFIED;
    p->a0_given = ic_scene_num(sc, IC_K_LOAD_A0);
    p->a_H = p->a0_given;
  } else if (active(&c, IC_K_LOAD_P)) {
    p->problem = IC_PROBLEM_FULL;
    p->P = ic_scene_num(sc, IC_K_LOAD_P);
    p->a_H = sqrt(2.0 * p->P * p->R * (1.0 - p->nu) / (M_PI * p->mu));
  } else
    return missing(sc, msg, len, IC_K_LOAD_P, "load.P (full problem) or load.a0 (simplified)");

  int have_t = active(&c, IC_K_LAYER_T), have_k = active(&c, IC_K_LAYER_K);
  if (have_t || have_k) {
    if (!have_t) return missing(sc, msg, len, IC_K_LAYER_T, "layer.k needs layer.t");
    if (!have_k) return missing(sc, msg, len, IC_K_LAYER_K, "layer.t needs layer.k");
    if (c.user_surface) {
      for (int k = 0; k < IC_NKEYS; k++)
        if (in_section((ic_key)k, "surface") && ic_scene_user_set(sc, (ic_key)k))
          return conflict(sc, msg, len, (ic_key)k, IC_K_LAYER_T,
                          "t and k given directly replace the surface description");
    }
    p->t = ic_scene_num(sc, IC_K_LAYER_T);
    p->k = ic_scene_num(sc, IC_K_LAYER_K);
    p->model = p->t == 0 ? IC_MODEL_WINKLER : IC_MODEL_TWO_PARAMETER;
  } else {
    int prof = active(&c, IC_K_SURFACE_PROFILE) ? ic_scene_choice(sc, IC_K_SURFACE_PROFILE)
                                                : IC_PROFILE_NONE;
    if (prof == IC_PROFILE_NONE) {
      p->model = IC_MODEL_HERTZ;
    } else {
      mg_surface *s = &p->surface;
      p->averaging = 1;
      p->model = IC_MODEL_TWO_PARAMETER;
      s->profile = prof == IC_PROFILE_SINE ? MG_PROFILE_SINE
                   : prof == IC_PROFILE_TRIANGLE ? MG_PROFILE_TRIANGLE : MG_PROFILE_TABLE;
      missing_set m = {0};
      if (prof != IC_PROFILE_TABLE) {
        if (!active(&c, IC_K_SURFACE_AMPLITUDE))
          miss(&m, IC_K_SURFACE_AMPLITUDE, "the profile needs its amplitude A");
        if (!active(&c, IC_K_SURFACE_PERIOD)) miss(&m, IC_K_SURFACE_PERIOD, "the profile needs its period l");
      }
      if (!active(&c, IC_K_SURFACE_H)) miss(&m, IC_K_SURFACE_H, "the layer depth H is needed");
      if (m.n) return report_missing(sc, msg, len, &m);
      if (prof != IC_PROFILE_TABLE) s->amplitude = ic_scene_num(sc, IC_K_SURFACE_AMPLITUDE);
      s->period = active(&c, IC_K_SURFACE_PERIOD) ? ic_scene_num(sc, IC_K_SURFACE_PERIOD) : 0.0;
      if (!active(&c, IC_K_SURFACE_H))
        return missing(sc, msg, len, IC_K_SURFACE_H, "the layer depth H is needed");
      s->H = ic_scene_num(sc, IC_K_SURFACE_H);
      int shape = active(&c, IC_K_SURFACE_SHAPE) ? ic_scene_choice(sc, IC_K_SURFACE_SHAPE) : IC_SHAPE_SINE;
      s->shape = shape == IC_SHAPE_SINE ? MG_SHAPE_SINE
                 : shape == IC_SHAPE_SAWTOOTH ? MG_SHAPE_SAWTOOTH : MG_SHAPE_TABLE;
      int decay = active(&c, IC_K_SURFACE_DECAY) ? ic_scene_choice(sc, IC_K_SURFACE_DECAY) : IC_DECAY_LINEAR;
      s->decay = decay == IC_DECAY_LINEAR ? MG_DECAY_LINEAR
                 : decay == IC_DECAY_QUADRATIC ? MG_DECAY_QUADRATIC : MG_DECAY_SINH;
      if (s->decay == MG_DECAY_SINH) {
        if (!active(&c, IC_K_SURFACE_DECAY_GAMMA))
          return missing(sc, msg, len, IC_K_SURFACE_DECAY_GAMMA, "decay = sinh needs its rate");
        s->decay_gamma = ic_scene_num(sc, IC_K_SURFACE_DECAY_GAMMA);
      }
      int st;
      if (prof == IC_PROFILE_TABLE) {
        if (!active(&c, IC_K_SURFACE_TABLE))
          return missing(sc, msg, len, IC_K_SURFACE_TABLE, "profile = table needs the table file");
        if ((st = load_table(sc, IC_K_SURFACE_TABLE, &p->profile_table, msg, len))) return st;
        s->profile_table = &p->profile_table;
      }
      if (s->shape == MG_SHAPE_TABLE) {
        if (!active(&c, IC_K_SURFACE_SHAPE_TABLE)) {
          ic_plan_release(p);
          return missing(sc, msg, len, IC_K_SURFACE_SHAPE_TABLE, "shape = table needs the table file");
        }
        if ((st = load_table(sc, IC_K_SURFACE_SHAPE_TABLE, &p->shape_table, msg, len))) {
          ic_plan_release(p);
          return st;
        }
        s->shape_table = &p->shape_table;
      }
      char why[700];
      if ((st = mg_surface_check(s, why, sizeof why))) {
        /* the message names "surface.KEY"; prefix the scene position of that key */
        ic_key named = IC_K_SURFACE_PROFILE;
        for (int k = 0; k < IC_NKEYS; k++)
          if (in_section((ic_key)k, "surface") && strstr(why, ic_scene_name((ic_key)k)) &&
              active(&c, (ic_key)k)) {
            named = (ic_key)k;
            if (strstr(why, ic_scene_name((ic_key)k))[strlen(ic_scene_name((ic_key)k))] != '_') break;
          }
        const ic_value *v = &sc->v[named];
        snprintf(msg, len, "%s: %s", v->where ? v->where : "<scene>", why);
        ic_plan_release(p);
        return st;
      }
    }
  }
  if (p->model == IC_MODEL_WINKLER && p->method == IC_METHOD_PAPER)
    return ic_scene_fail(sc, msg, len, IC_K_SOLVER_METHOD,
                         "the paper's scheme has no Winkler form (t = 0); use solver.method = auto");
finish:
  if (p->model == IC_MODEL_WINKLER) {
    if (p->method == IC_METHOD_PAPER)
      return ic_scene_fail(sc, msg, len, IC_K_SOLVER_METHOD,
                           "the paper's scheme has no Winkler form; use solver.method = auto");
    p->disc = &ic_disc_winkler;
  }
  /* p->n_max stays the user's: solve.c applies each scheme's own limit */
  if (p->n_fixed && (p->n_fixed < p->disc->n_min || p->n_fixed > p->disc->n_max)) {
    ic_plan_release(p);
    return ic_scene_fail(sc, msg, len, IC_K_SOLVER_N, "out of range for the %s scheme (expected %zu..%zu)",
                         p->disc->name, p->disc->n_min, p->disc->n_max);
  }
  return IC_OK;
}

/* Keys the user set that this scene makes irrelevant: a warning each, not an error (a
 * scene may keep them for the next run), but not silence either. */
void ic_plan_warn_unused(const ic_scene *sc, const ic_plan *p, ic_result *r) {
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
    else if (p->averaging && k == IC_K_SURFACE_DECAY_GAMMA && p->surface.decay != MG_DECAY_SINH)
      why = "surface.decay is not sinh";
    else if (k == IC_K_SOLVER_N_MAX && p->n_fixed)
      why = "solver.n fixes the resolution";
    else if (k == IC_K_SOLVER_NONLINEAR && p->problem != IC_PROBLEM_FULL)
      why = "only the full problem (load.P given) is nonlinear";
    if (why)
      ic_result_warn(r, "%s: %s = %s has no effect: %s", sc->v[k].where ? sc->v[k].where : "<scene>",
                     ic_scene_name((ic_key)k), sc->v[k].text ? sc->v[k].text : "", why);
  }
}

void ic_plan_release(ic_plan *p) {
  mg_table_free(&p->profile_table);
  mg_table_free(&p->shape_table);
}
