/* tests/test_explicit.c — the explicit solver (src/explicit/) against the exact solutions:
 * Hertz on a plane boundary (surface.amplitude = 0) and Westergaard's periodic sinusoid
 * under a flat, partial and full contact; its estimates against its true errors, its
 * observed orders, and the refusals. */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "impcontact.h"
#include "explicit/explicit.h"
#include "tap.h"

static double get(const ic_explicit *e, const char *name) {
  double v;
  return ic_explicit_get(e, name, &v) == IC_OK ? v : NAN;
}

static ic_scene *scene(const char *const *kv) {
  ic_scene *sc;
  if (ic_scene_new(&sc) || ic_scene_load_default(sc)) return NULL;
  for (size_t i = 0; kv && kv[i]; i += 2)
    if (ic_scene_set(sc, kv[i], kv[i + 1])) {
      fprintf(stderr, "%s\n", ic_scene_message(sc));
      return NULL;
    }
  return sc;
}

/* The default steel scene at amplitude 0: Hertz, a = sqrt(4 P R / (pi E*)), p0 = 2 P / (pi a). */
static void hertz(void) {
  static const char *const kv[] = {"surface.amplitude", "0", NULL};
  ic_scene *sc = scene(kv);
  ic_explicit *e = NULL;
  int st = ic_explicit_solve(sc, &e);
  tap_ok(st == IC_OK, "Hertz: explicit solve (%s)", ic_explicit_message(e));
  double Es = 210e9 / (1 - 0.09), a = sqrt(4 * 1e5 * 0.01 / (M_PI * Es)), p0 = 2 * 1e5 / (M_PI * a);
  double a0 = get(e, "a0"), err = fabs(a0 - a) / a, est = get(e, "error_estimate.a0");
  tap_rel(a0, a, 1e-4, "Hertz a0 at the default resolution");
  tap_ok(est >= err, "Hertz: error_estimate.a0 %.3g >= true error %.3g", est, err);
  tap_rel(get(e, "a0_extrapolated"), a, 1e-6, "Hertz a0 extrapolated with the observed order");
  double ord = get(e, "order.a0");
  tap_ok(ord > 0.9 && ord < 1.1, "Hertz: observed order of a0 %.3f in (0.9, 1.1) (documented: 1)", ord);
  double q[2];
  for (int i = 0; i < 2; i++) { /* a_moment's order from the default grid and its half */
    ic_explicit *h = NULL;
    ic_scene_set(sc, "explicit.cells_per_width", i ? "512" : "1024");
    ic_explicit_solve(sc, &h);
    q[i] = fabs(get(h, "a_moment") - a) / a;
    ic_explicit_free(h);
  }
  double om = log2(q[1] / q[0]);
  tap_ok(om > 1.8 && om < 2.2, "Hertz: order of a_moment %.3f in (1.8, 2.2) (documented: 2)", om);
  tap_rel(get(e, "a_moment"), a, 1e-5, "Hertz a_moment = a");
  double em = fabs(get(e, "a_moment") - a) / a;
  tap_ok(get(e, "error_estimate.a_moment") >= em, "Hertz: error_estimate.a_moment %.3g >= %.3g",
         get(e, "error_estimate.a_moment"), em);
  tap_rel(get(e, "p_max"), p0, 1e-5, "Hertz p_max = p0");
  tap_ok(get(e, "spots") == 1 && ic_explicit_spot_count(e) == 1, "Hertz: one spot");
  tap_rel(get(e, "contact_fraction"), 1.0, 1e-12, "Hertz: contact fraction 1");
  tap_rel(-get(e, "contact_left"), get(e, "contact_right"), 1e-9, "Hertz: symmetric ends");
  double p;
  ic_explicit_pressure(e, 0.5 * a, &p, NULL);
  tap_rel(p, p0 * sqrt(1 - 0.25), 1e-3, "Hertz: p(a/2)");
  tap_ok(ic_explicit_pressure(e, 0.0, NULL, &p) == IC_ENOTFOUND, "Hertz: no period average at amplitude 0");
  ic_explicit_free(e);
  ic_scene_free(sc);
}

/* Westergaard (1939): h0 = A (1 - cos 2 pi x / l) under a flat at mean pressure pm, one
 * period solved with the periodic kernel: pm = p* sin^2(pi a / l), p* = pi E* A / l. */
static double westergaard(size_t n, double ratio, double *pmax, int precond, size_t *iterations) {
  double l = 1e-5, A = 1e-7, Es = 2.3e11, ps = M_PI * Es * A / l, dx = l / (double)n;
  double *shape = malloc(n * sizeof *shape), *p = calloc(n, sizeof *p), *g = malloc(n * sizeof *g);
  double x0 = -0.5 * l;
  for (size_t i = 0; i < n; i++) {
    double x = x0 + ((double)i + 0.5) * dx;
    shape[i] = A * (1 - cos(2 * M_PI * x / l));
  }
  xp_problem pr = {n, dx, 1, shape, ratio * ps * l, Es, 1e-12, 100000, precond, 1, NULL, NULL};
  xp_stats xs;
  int st = xp_solve(&pr, p, g, &xs);
  if (iterations) *iterations = xs.iterations;
  double a = NAN;
  *pmax = 0;
  for (size_t i = 0; i < n; i++)
    if (p[i] > *pmax) *pmax = p[i];
  *pmax /= ps;
  if (st == IC_OK) {
    size_t i0 = 0, i1 = n - 1;
    while (i0 < n && !(p[i0] > 0)) i0++;
    while (i1 > i0 && !(p[i1] > 0)) i1--;
    if (i0 == 0 && i1 == n - 1) a = 0.5 * l; /* full contact */
    else {
      double left, right;
      xp_spot_ends(p, g, n, x0, dx, i0, i1, &left, &right);
      a = 0.5 * (right - left);
    }
  }
  free(shape), free(p), free(g);
  return a / l;
}

static void westergaard_tests(void) {
  double pm;
  /* pm / p* = 1/4, 3/4, 1/10: pi a / l = asin(sqrt(pm / p*)) */
  static const double ratios[] = {0.25, 0.75, 0.1};
  for (size_t r = 0; r < 3; r++) {
    double want = asin(sqrt(ratios[r])) / M_PI, worst = 0, prev = NAN, a = NAN;
    for (size_t n = 256; n <= 4096; n *= 2) {
      prev = a;
      a = westergaard(n, ratios[r], &pm, 1, NULL);
      double cells = fabs(a - want) * (double)n; /* the end's error in cells */
      if (cells > worst) worst = cells;
    }
    char what[96];
    snprintf(what, sizeof what, "Westergaard a/l at pm = %g p*, 4096 cells per period", ratios[r]);
    tap_rel(a, want, 1e-4, what);
    double err = fabs(a - want) / want, est = 2 * fabs(a - prev) / a;
    tap_ok(est >= err, "Westergaard pm = %g p*: estimate 2|a_n - a_n/2| / a %.3g >= true error %.3g", ratios[r], est, err);
    /* first order: the end within a fixed fraction of a cell on every grid */
    tap_ok(worst < 0.1, "Westergaard pm = %g p*: ends within %.3f < 0.1 cell from 256 to 4096 cells per period",
           ratios[r], worst);
  }
  /* full contact: p = pm + p* cos(2 pi x / l), peak pm + p* */
  double a = westergaard(256, 2.0, &pm, 1, NULL);
  tap_ok(a == 0.5, "Westergaard: full contact at pm = 2 p*");
  tap_rel(pm, 3.0, 1e-4, "Westergaard: full contact's peak pm + p*");
  /* the preconditioner changes the path, not the answer, and on one wide spot its iterations
   * stay nearly flat as the grid refines (without it they grow with the cells) */
  size_t it[2][2];
  double w[2];
  for (int pc = 0; pc < 2; pc++) {
    w[pc] = westergaard(4096, 0.75, &pm, pc, &it[pc][1]);
    westergaard(1024, 0.75, &pm, pc, &it[pc][0]);
  }
  tap_rel(w[1], w[0], 1e-9, "Westergaard pm = 3/4 p*: the same width with and without the preconditioner");
  tap_ok(it[1][1] < it[0][1] && it[1][1] <= it[1][0] + it[1][0] / 2,
         "Westergaard: preconditioned CG iterations %zu (1024 cells), %zu (4096); unpreconditioned %zu, %zu",
         it[1][0], it[1][1], it[0][0], it[0][1]);
}

static void refusals(void) {
  static const char *const none[] = {"surface.profile", "none", NULL};
  ic_scene *sc = scene(none);
  ic_explicit *e = NULL;
  int st = ic_explicit_solve(sc, &e);
  tap_ok(st == IC_EINVAL && ic_status_is_input_error(st) && strstr(ic_explicit_message(e), "surface.profile"),
         "no profile: refused (%s)", ic_explicit_message(e));
  ic_explicit_free(e);
  ic_scene_free(sc);
  ic_scene_new(&sc);
  ic_scene_set(sc, "model.alpha0", "0.5");
  ic_scene_set(sc, "model.beta0", "1");
  st = ic_explicit_solve(sc, &e);
  tap_ok(st == IC_EINVAL && strstr(ic_explicit_message(e), "nondimensional"), "nondimensional scene: refused (%s)",
         ic_explicit_message(e));
  double v;
  tap_ok(ic_explicit_get(e, "a0", &v) == IC_EINVAL, "a failed solve has no values");
  ic_explicit_free(e);
  ic_scene_free(sc);
}

/* The default steel scene: spots on crests, ends within the window, the period average. */
static void steel(void) {
  ic_scene *sc = scene(NULL);
  ic_explicit *e = NULL;
  int st = ic_explicit_solve(sc, &e);
  tap_ok(st == IC_OK, "steel: explicit solve (%s)", ic_explicit_message(e));
  size_t ns = ic_explicit_spot_count(e);
  int on_crests = ns > 1;
  for (size_t i = 0; i < ns; i++) {
    double l, r;
    ic_explicit_spot(e, i, &l, &r);
    double c = 0.5 * (l + r) / 1e-5;
    if (fabs(c - round(c)) > 0.02) on_crests = 0;
  }
  tap_ok(on_crests, "steel: %zu spots, each centred on a crest", ns);
  double pp = get(e, "p_period_max"), pl = get(e, "p_max");
  tap_ok(pp > 0 && pp < pl, "steel: the period average %.4g below the local peak %.4g", pp, pl);
  double f = get(e, "contact_fraction");
  tap_ok(f > 0 && f < 1, "steel: contact fraction %.4g", f);
  ic_explicit_free(e);
  ic_scene_free(sc);
}

/* Undulated surfaces under the cylinder: each reported quantity's estimate at the default 64
 * points per period against its error from a solve at 1024 (doc/validation.md, "estimates
 * on undulated surfaces").  An estimate of 1 or more claims no digit; none (infinite) is the
 * triangle's log-singular p_max. */
static void undulated(const char *profile, const char *l, const char *A, int want_flag) {
  static const char *const q[] = {"a0", "contact_left", "contact_right", "spots", "contact_fraction",
                                  "a_moment", "p_max", "p_period_max"};
  const char *kv[] = {"surface.profile", profile, "surface.period", l, "surface.amplitude", A,
                      "explicit.load_curve", "0", "explicit.points_per_period", "1024", NULL};
  ic_scene *sc = scene(kv);
  ic_explicit *ref = NULL, *e = NULL;
  int st = ic_explicit_solve(sc, &ref);
  ic_scene_set(sc, "explicit.points_per_period", "64");
  if (!st) st = ic_explicit_solve(sc, &e);
  tap_ok(st == IC_OK, "%s l = %s A = %s: solves at 64 and 1024 points per period (%s)", profile, l, A,
         ic_explicit_message(e ? e : ref));
  int honest = st == IC_OK;
  char bad[512] = "";
  for (size_t k = 0; honest && k < sizeof q / sizeof *q; k++) {
    double v = get(e, q[k]), r = get(ref, q[k]), err = fabs(v - r) / fabs(r);
    char name[64];
    snprintf(name, sizeof name, "error_estimate.%s", q[k]);
    double est = get(e, name);
    if (!(est >= err || est >= 1.0))
      snprintf(bad + strlen(bad), sizeof bad - strlen(bad), " %s (error %.2g, estimate %.2g)", q[k], err, est);
  }
  tap_ok(honest && !*bad, "%s l = %s A = %s: every estimate at least its error against 1024 points per period%s",
         profile, l, A, bad);
  if (want_flag) /* the finer grids' new outer spots, which no two coarse grids show */
    tap_ok(get(e, "spots") != get(ref, "spots") && get(e, "error_estimate.spots") > 0,
           "%s l = %s A = %s: %g spots at 64 points per period, %g at 1024: spots' estimate %g > 0", profile, l, A,
           get(e, "spots"), get(ref, "spots"), get(e, "error_estimate.spots"));
  ic_explicit_free(e);
  ic_explicit_free(ref);
  ic_scene_free(sc);
}

typedef struct {
  size_t calls, last_level, back;
  double last_done;
} progress_log;

static void on_progress(const ic_explicit_progress *pg, void *data) {
  progress_log *g = data;
  if (pg->done + 1e-12 < g->last_done && pg->level == g->last_level) g->back++;
  g->calls++, g->last_level = pg->level, g->last_done = pg->done;
  if (!(pg->done >= 0.0 && pg->done <= 1.0) || pg->level < 1 || pg->level > pg->levels || pg->window < 1) g->back++;
}

/* The progress callback: called on every iteration, in order, inside [0, 1]; FFTW's threads
 * (jobs 2) give the same answer. */
static void progress_and_threads(void) {
  static const char *const kv[] = {"surface.amplitude", "0", "explicit.cells_per_width", "32768", NULL};
  ic_scene *sc = scene(kv);
  progress_log g = {0};
  ic_explicit_options opt = {1, on_progress, &g};
  ic_explicit *e1 = NULL, *e2 = NULL;
  int st = ic_explicit_solve_with(sc, &opt, &e1);
  tap_ok(st == IC_OK && g.calls == (size_t)get(e1, "iterations") && g.back == 0 && g.last_done > 0.99,
         "progress: %zu calls for %g iterations, in order, last at %.3f of the work", g.calls, get(e1, "iterations"),
         g.last_done);
  opt = (ic_explicit_options){2, NULL, NULL};
  st = ic_explicit_solve_with(sc, &opt, &e2);
  tap_ok(st == IC_OK, "jobs 2: solves (%s)", ic_explicit_message(e2));
  char what[96];
  snprintf(what, sizeof what, "jobs 2 (FFTW threads, %g cells): a0 as with one", get(e1, "grid_points"));
  tap_rel(get(e2, "a0"), get(e1, "a0"), 1e-9, what);
  tap_rel(get(e2, "p_max"), get(e1, "p_max"), 1e-9, "jobs 2: p_max as with one");
  ic_explicit_free(e1);
  ic_explicit_free(e2);
  ic_scene_free(sc);
}

int main(void) {
  hertz();
  westergaard_tests();
  refusals();
  steel();
  undulated("sine", "1e-5", "1e-6", 0);
  undulated("sine", "1e-5", "1e-7", 0);
  undulated("sine", "4e-6", "8e-8", 0);
  undulated("triangle", "1e-5", "1e-6", 1);
  undulated("triangle", "1e-5", "1e-7", 0);
  progress_and_threads();
  return tap_done();
}
