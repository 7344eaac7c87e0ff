/* tests/test_checks.c — the contact-assumption checks fire on violations and stay
 * silent on consistent solutions (Hertz p* with the right and a wrong load); the
 * physical premises (modulus, load, a0 against R, p_max against E), before and after a solve. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "problem/kind.h"
#include "result/result.h"
#include "tap.h"

/* A hand-made result: spectral level with p* = (2/pi) sqrt(1-s^2) (c_0 = 2/pi) plus c_1 U_2. */
static ic_plan hertz_plan = {.model = IC_MODEL_HERTZ};
static ic_findings found;
static void make(ic_result *r, double lam, double c1) {
  memset(r, 0, sizeof *r);
  r->plan = &hertz_plan;
  r->kind = &ic_kind_centred;
  ic_level_init(&r->level, &ic_disc_spectral, 8, ic_punch_cylinder());
  r->have_level = 1;
  r->level.x[0] = 2.0 / M_PI;
  r->level.x[1] = c1;
  r->lam = lam;
  r->pstar_max = 2.0 / M_PI;
}

/* A hand-made result with a pressure that leans to one side: the paper scheme's
 * full (not only even) basis, p* = (2/pi) sqrt(1-s^2) (1 + c s).  Its odd part adds
 * (c/pi) z^2, z = |t| - sqrt(t^2-1), to the Cauchy term on both sides outside the
 * contact, which closes the gap on the side that c leans to (t = +1 for c > 0) and
 * opens it on the other. */
static void make_leaning(ic_result *r, double c) {
  memset(r, 0, sizeof *r);
  r->plan = &hertz_plan;
  r->kind = &ic_kind_centred;
  ic_level_init(&r->level, &ic_disc_paper, 16, ic_punch_cylinder());
  r->have_level = 1;
  for (size_t k = 0; k < 16; k++) {
    double eta = cos((double)(k + 1) * M_PI / 17.0); /* the scheme's nodes (scheme/paper.c) */
    r->level.x[k] = 2.0 / M_PI * (1.0 + c * eta);
  }
  r->lam = 1.0;
  r->pstar_max = 2.0 / M_PI * 1.5;
}

static const char *finding_with(const ic_findings *f, const char *frag) {
  for (size_t i = 0; i < f->n; i++)
    if (strstr(f->text[i], frag)) return f->text[i];
  return NULL;
}

static int has_warning(const ic_findings *f, const char *frag) {
  for (size_t i = 0; i < f->n; i++)
    if (strstr(f->text[i], frag)) return 1;
  return 0;
}

static int result_has(const ic_result *r, const char *frag) {
  for (size_t i = 0; i < ic_result_warning_count(r); i++)
    if (strstr(ic_result_warning(r, i), frag)) return 1;
  return 0;
}

static void check(const ic_result *r) {
  found.n = 0;
  ic_checks_run(r, &found);
}

static char first_warning[512];
static void collect_first(const char *warning, void *data) {
  (void)data;
  if (!first_warning[0]) snprintf(first_warning, sizeof first_warning, "%s", warning);
}

static void release(ic_result *r) {
  ic_level_free(&r->level);
  for (size_t i = 0; i < r->nwarnings; i++) free(r->warnings[i]);
}

int main(void) {
  ic_result r;
  make(&r, 1.0, 0.0);
  check(&r);
  tap_ok(found.n == 0, "Hertz pressure with lam = 1: no warning (%zu)", found.n);
  release(&r);

  make(&r, 0.5, 0.0); /* too small a load for this width: the surface rises into the punch */
  check(&r);
  tap_ok(has_warning(&found, "penetrates"), "Hertz pressure with lam = 0.5: interpenetration flagged");
  release(&r);

  /* the gap is checked on both sides of the contact, each reported where it fails */
  make_leaning(&r, 0.9);
  check(&r);
  const char *w = finding_with(&found, "penetrates");
  tap_ok(w && strstr(w, "at s = 1."), "pressure leaning to s = +1: interpenetration there (%s)",
         w ? w : "no warning");
  release(&r);
  make_leaning(&r, -0.9);
  check(&r);
  w = finding_with(&found, "penetrates");
  tap_ok(w && strstr(w, "at s = -1."), "pressure leaning to s = -1: interpenetration there (%s)",
         w ? w : "no warning");
  release(&r);

  make(&r, 1.0, -1.0); /* p* = sqrt(1-s^2)(2/pi - U_2(s)) < 0 near s = +-1 */
  check(&r);
  tap_ok(has_warning(&found, "negative inside the contact"), "tensile pressure flagged");
  release(&r);

  /* Through the public path: a consistent solve raises none. */
  ic_scene *sc;
  ic_result *res;
  ic_scene_new(&sc);
  ic_scene_read_string(sc, "[model]\nalpha0 = 0.5\nbeta0 = 2\n", "<t>");
  int st = ic_solve(sc, &res);
  tap_ok(st == IC_OK && ic_result_warning_count(res) == 0, "(0.5, 2): no warnings");
  ic_result_free(res);
  /* the averaged model's premise: l not small against H */
  ic_scene_free(sc);
  ic_scene_new(&sc);
  ic_scene_load_default(sc);
  ic_scene_set(sc, "surface.H", "2.5e-5");
  st = ic_solve(sc, &res);
  tap_ok(st == IC_OK && ic_result_warning_count(res) == 1 && strstr(ic_result_warning(res, 0), "l > H/5"),
         "l = 1e-5 m, H = 2.5e-5 m: premise warning l > H/5");
  ic_result_free(res);
  ic_scene_free(sc);

  /* premises of linear elasticity: before the solve (ic_scene_premises) and in its result */
  ic_scene_new(&sc);
  ic_scene_load_default(sc);
  size_t early = ic_scene_premises(sc, collect_first, NULL);
  tap_ok(early == 0, "default steel scene: no premise warning before the solve (%zu)", early);
  ic_scene_set(sc, "material.E", "70");
  ic_scene_set(sc, "load.P", "0.0333");
  first_warning[0] = '\0';
  early = ic_scene_premises(sc, collect_first, NULL);
  tap_ok(early == 1 && strstr(first_warning, "did you mean 70 GPa"),
         "E = 70 Pa: one warning before the solve, naming 70 GPa (%zu: %s)", early, first_warning);
  st = ic_solve(sc, &res);
  tap_ok(st == IC_OK && result_has(res, first_warning) && result_has(res, "a0 > R/10") &&
             result_has(res, "p_max > E/100"),
         "E = 70 Pa: the result repeats it and adds a0 > R/10 and p_max > E/100 (%zu warnings)",
         ic_result_warning_count(res));
  ic_result_free(res);
  ic_scene_set(sc, "material.E", "210e9");
  ic_scene_set(sc, "load.P", "2e10");
  early = ic_scene_premises(sc, NULL, NULL);
  tap_ok(early == 1, "P = 2e10 N/m against E R = 2.1e9 N/m: one warning before the solve (%zu)", early);
  ic_scene_set(sc, "load.a0", "1e-4"); /* conflicts with the load.P set above */
  tap_ok(ic_scene_premises(sc, NULL, NULL) == 0, "an invalid scene (load.P and load.a0): 0, left to ic_solve");
  ic_scene_free(sc);
  ic_scene_new(&sc);
  ic_scene_read_string(sc, "[model]\nalpha0 = 0.5\nbeta0 = 2\n", "<t>");
  tap_ok(ic_scene_premises(sc, NULL, NULL) == 0, "a nondimensional scene has no physical premises");
  ic_scene_free(sc);
  return tap_done();
}
