/* tests/test_honesty.c — the reported error estimate is never below the true error:
 * on a seeded random grid (alpha0 log-uniform in [1e-3, 1e2], beta0 in [1e-2, 1e3]) at
 * solver.tol = 1e-4, 1e-6 and 1e-8 under the default method, at fixed n across each
 * scheme's range, and along sweeps run in both directions, where each row must also
 * agree with the same scene solved alone within the larger of the two estimates.
 * The truth is a tight independent solve: the spectral scheme at tol 1e-11 (1e-10 where
 * that is out of reach), whose own estimate is allowed for. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "impcontact.h"
#include "tap.h"

typedef struct {
  int st;
  double lam, est, n;
  char method[16];
} answer;

static answer solve_ab(double alpha0, double beta0, const char *const *sets) {
  ic_scene *sc;
  answer o = {.lam = NAN, .est = NAN, .n = NAN};
  if (ic_scene_new(&sc)) return o.st = IC_ENOMEM, o;
  char a[32], b[32];
  snprintf(a, sizeof a, "%.17g", alpha0);
  snprintf(b, sizeof b, "%.17g", beta0);
  int st = ic_scene_set(sc, "model.alpha0", a);
  if (!st) st = ic_scene_set(sc, "model.beta0", b);
  for (size_t i = 0; !st && sets && sets[i]; i += 2) st = ic_scene_set(sc, sets[i], sets[i + 1]);
  ic_result *r = NULL;
  if (!st) st = ic_solve(sc, &r);
  o.st = st;
  if (!st) {
    ic_result_get(r, "lam", &o.lam);
    ic_result_get(r, "error_estimate.lam", &o.est);
    ic_result_get(r, "n", &o.n);
  }
  snprintf(o.method, sizeof o.method, "%s", r ? ic_result_method(r) : "");
  ic_result_free(r);
  ic_scene_free(sc);
  return o;
}

/* The tight independent solve, once per cell (the sweeps revisit their cells). */
static answer truth(double alpha0, double beta0) {
  static const char *const tight[] = {"solver.method", "spectral", "solver.tol", "1e-11", NULL};
  static const char *const looser[] = {"solver.method", "spectral", "solver.tol", "1e-10", NULL};
  static struct {
    double a, b;
    answer t;
  } cache[256];
  static size_t ncache;
  for (size_t i = 0; i < ncache; i++)
    if (cache[i].a == alpha0 && cache[i].b == beta0) return cache[i].t;
  answer t = solve_ab(alpha0, beta0, tight);
  if (t.st) t = solve_ab(alpha0, beta0, looser);
  if (ncache < sizeof cache / sizeof *cache) cache[ncache].a = alpha0, cache[ncache].b = beta0, cache[ncache++].t = t;
  return t;
}

static double rel(double a, double b) { return fabs(a - b) / fabs(b); }

/* A 64-bit LCG: the same grid on every platform. */
static unsigned long long seed = 20261215ULL;
static double uniform(void) {
  seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(seed >> 11) / 9007199254740992.0;
}

enum { NPTS = 40 };
static double A[NPTS], B[NPTS];
static answer T[NPTS];

/* err <= est + the truth's own estimate; the worst err/est so far goes into *worst. */
static int honest(const answer *x, const answer *t, double *worst) {
  double err = rel(x->lam, t->lam);
  if (x->est > 0 && err / x->est > *worst) *worst = err / x->est;
  return x->st == IC_OK && isfinite(x->est) && err <= x->est + t->est;
}

static void random_grid(void) {
  static const char *const tols[] = {"1e-4", "1e-6", "1e-8"};
  for (size_t k = 0; k < 3; k++) {
    const char *sets[] = {"solver.tol", tols[k], NULL};
    double worst = 0;
    size_t bad = 0, first = NPTS;
    for (size_t i = 0; i < NPTS; i++) {
      answer x = solve_ab(A[i], B[i], sets);
      if (!honest(&x, &T[i], &worst)) {
        if (first == NPTS) first = i;
        bad++;
      }
    }
    tap_ok(bad == 0, "random grid, %zu cells, tol %s: estimate >= true error everywhere "
                     "(worst error/estimate %.3f; %zu failures)",
           (size_t)NPTS, tols[k], worst, bad);
    if (bad) printf("# the first at alpha0 = %.6g, beta0 = %.6g\n", A[first], B[first]);
  }
}

/* Fixed n across each scheme's range, on the grid cells the scheme is meant for. */
static void fixed_n(void) {
  static const struct {
    const char *method, *ns[8];
    double alpha_min, beta_max;
  } schemes[] = {
      {"enriched", {"6", "8", "11", "15", "23", "31", "39", "47"}, 0.01, 10.0},
      {"spectral", {"2", "3", "8", "18", "41", "93", "210", NULL}, 0.0, INFINITY},
      {"paper", {"3", "15", "63", "255", NULL}, 0.05, INFINITY},
  };
  for (size_t s = 0; s < sizeof schemes / sizeof *schemes; s++)
    for (size_t j = 0; j < 8 && schemes[s].ns[j]; j++) {
      const char *sets[] = {"solver.method", schemes[s].method, "solver.n", schemes[s].ns[j], NULL};
      double worst = 0;
      size_t bad = 0, cells = 0, first = NPTS;
      answer fx = {0};
      for (size_t i = 0; i < NPTS; i++) {
        if (A[i] < schemes[s].alpha_min || B[i] > schemes[s].beta_max) continue;
        cells++;
        answer x = solve_ab(A[i], B[i], sets);
        if (!honest(&x, &T[i], &worst) && bad++ == 0) first = i, fx = x;
      }
      tap_ok(bad == 0 && cells > 0,
             "%s, fixed n = %s, %zu cells: estimate >= true error (worst %.3f; %zu failures%s)",
             schemes[s].method, schemes[s].ns[j], cells, worst, bad, bad ? ", see below" : "");
      if (bad)
        printf("# first at alpha0 = %.6g, beta0 = %.6g: status %d, lam %.15g, estimate %.3g, truth %.15g\n",
               A[first], B[first], fx.st, fx.lam, fx.est, T[first].lam);
    }
}

/* One sweep through the library (TSV), its rows checked against the truth and against
 * the same cell solved alone. */
static void sweep(const char *label, double alpha0, const char *alist, const char *blist,
                  const char *tol, const char *n_fixed) {
  ic_scene *sc;
  ic_scene_new(&sc);
  char a[32];
  snprintf(a, sizeof a, "%.17g", alpha0);
  ic_scene_set(sc, "model.alpha0", a);
  ic_scene_set(sc, "model.beta0", "1");
  ic_scene_set(sc, "solver.tol", tol);
  if (n_fixed) ic_scene_set(sc, "solver.n", n_fixed);
  if (alist) ic_scene_add_sweep(sc, "model.alpha0", alist);
  ic_scene_add_sweep(sc, "model.beta0", blist);
  char *buf = NULL, msg[1024];
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  int st = ic_sweep_write(sc, f, IC_FORMAT_TSV, NULL, NULL, msg, sizeof msg);
  fclose(f);
  ic_scene_free(sc);
  /* columns by name from the header */
  int c_a = -1, c_b = -1, c_lam = -1, c_est = -1, c_method = -1, ncol = 0;
  char *save = NULL, *line = st ? NULL : strtok_r(buf, "\n", &save);
  if (line) {
    char *s2 = NULL;
    for (char *tok = strtok_r(line, "\t", &s2); tok; tok = strtok_r(NULL, "\t", &s2), ncol++) {
      if (!strcmp(tok, "alpha0")) c_a = ncol;
      if (!strcmp(tok, "beta0")) c_b = ncol;
      if (!strcmp(tok, "lam")) c_lam = ncol;
      if (!strcmp(tok, "error_estimate.lam")) c_est = ncol;
      if (!strcmp(tok, "method")) c_method = ncol;
    }
  }
  tap_ok(st == IC_OK && c_a >= 0 && c_b >= 0 && c_lam >= 0 && c_est >= 0 && c_method >= 0,
         "%s: the sweep runs and its rows name alpha0, beta0, lam, its estimate and the method", label);
  size_t rows = 0, dishonest = 0, disagree = 0, other_scheme = 0;
  double worst = 0, worst_apart = 0;
  while (line && (line = strtok_r(NULL, "\n", &save))) {
    double v[64] = {0};
    char method[16] = "";
    int c = 0;
    char *s2 = NULL;
    for (char *tok = strtok_r(line, "\t", &s2); tok && c < 64; tok = strtok_r(NULL, "\t", &s2), c++) {
      if (c == c_method) snprintf(method, sizeof method, "%s", tok);
      else v[c] = strtod(tok, NULL);
    }
    answer row = {.st = IC_OK, .lam = v[c_lam], .est = v[c_est]};
    answer alone = solve_ab(v[c_a], v[c_b],
                            (const char *const[]){"solver.tol", tol, n_fixed ? "solver.n" : NULL, n_fixed, NULL});
    answer t = truth(v[c_a], v[c_b]);
    rows++;
    dishonest += !honest(&row, &t, &worst);
    double apart = rel(row.lam, alone.lam), allowed = fmax(row.est, alone.est);
    if (apart / allowed > worst_apart) worst_apart = apart / allowed;
    /* a fixed n leaves nothing to the neighbour: the same linear system, the same digits */
    disagree += alone.st != IC_OK || apart > (n_fixed ? 0.0 : allowed);
    other_scheme += strcmp(method, alone.method) != 0;
  }
  free(buf);
  tap_ok(rows > 0 && dishonest == 0, "%s: %zu rows, estimate >= true error (worst %.3f)", label, rows, worst);
  tap_ok(rows > 0 && disagree == 0,
         "%s: every row %s of the cell solved alone (worst distance/allowed %.3f)", label,
         n_fixed ? "equal to the answer" : "within max(its estimate, the standalone estimate)", worst_apart);
  tap_ok(rows > 0 && other_scheme == 0, "%s: every row solved by the scheme the cell gets alone", label);
}

/* The reproductions of the issue that asked for this test. */
static void reproductions(void) {
  answer t = truth(0.01, 9.7434944034402466);
  double w = 0;
  answer x = solve_ab(0.01, 9.7434944034402466, (const char *const[]){"solver.tol", "1e-4", NULL});
  tap_ok(honest(&x, &t, &w), "alpha0 0.01, beta0 9.74, tol 1e-4: %s n = %g, estimate %.2e >= error %.2e",
         x.method, x.n, x.est, rel(x.lam, t.lam));
  t = truth(0.3, 10);
  static const char *const ns[] = {"19", "43", "47"};
  for (size_t i = 0; i < 3; i++) {
    x = solve_ab(0.3, 10, (const char *const[]){"solver.n", ns[i], NULL});
    tap_ok(honest(&x, &t, &w), "alpha0 0.3, beta0 10, fixed n = %s: %s, estimate %.2e >= error %.2e", ns[i],
           x.method, x.est, rel(x.lam, t.lam));
  }
  /* the second point of this sweep was solved by the first one's scheme and n */
  answer alone = solve_ab(0.03649937413658904, 3.6522591135626792,
                          (const char *const[]){"solver.tol", "1e-4", NULL});
  tap_ok(alone.st == IC_OK && !strcmp(alone.method, "enriched"),
         "alpha0 0.0365, beta0 3.65, tol 1e-4 alone: enriched (got %s, n = %g)", alone.method, alone.n);
}

int main(void) {
  for (size_t i = 0; i < NPTS; i++) {
    A[i] = pow(10.0, -3.0 + 5.0 * uniform());
    B[i] = pow(10.0, -2.0 + 5.0 * uniform());
    T[i] = truth(A[i], B[i]);
    if (T[i].st) tap_ok(0, "the truth at alpha0 = %.4g, beta0 = %.4g: status %d", A[i], B[i], T[i].st);
  }
  random_grid();
  fixed_n();
  reproductions();
  sweep("beta0 50 -> 3.65 at alpha0 0.0365, tol 1e-4", 0.03649937413658904, NULL, "50,3.6522591135626792", "1e-4", NULL);
  sweep("beta0 3.65 -> 50 at alpha0 0.0365, tol 1e-4", 0.03649937413658904, NULL, "3.6522591135626792,50", "1e-4", NULL);
  static const char *up_a = "0.01,0.02,0.05,0.2,1,5", *down_a = "5,1,0.2,0.05,0.02,0.01";
  static const char *up_b = "0.1,0.5,2,9.7,13.5,36,50", *down_b = "50,36,13.5,9.7,2,0.5,0.1";
  sweep("grid alpha0 x beta0 upwards, tol 1e-6", 1, up_a, up_b, "1e-6", NULL);
  sweep("grid alpha0 x beta0 downwards, tol 1e-6", 1, down_a, down_b, "1e-6", NULL);
  sweep("beta0 upwards at alpha0 0.012955, tol 1e-6", 0.012955586655595708, NULL, "5,9.7,13.5,18.7,26,36.05,50", "1e-6", NULL);
  sweep("beta0 downwards at alpha0 0.012955, tol 1e-6", 0.012955586655595708, NULL, "50,36.05,26,18.7,13.5,9.7,5", "1e-6", NULL);
  sweep("grid upwards, fixed n = 19", 1, up_a, up_b, "1e-8", "19");
  sweep("grid downwards, fixed n = 19", 1, down_a, down_b, "1e-8", "19");
  return tap_done();
}
