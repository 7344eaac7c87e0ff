/* tests/test_threads.c — thread safety: scenes solved at the same time from two threads give
 * results bit-identical to the same scenes solved alone.
 *
 * The header promises that distinct objects may be used from distinct threads at the same
 * time.  Each case starts two threads at a barrier; each builds its own scene, solves it
 * ROUNDS times and compares every named value and the pressure at 201 points, bit for bit
 * (memcmp of the doubles), with a reference solved alone in the main thread before any
 * thread existed.  The scenes cover the simplified problem (nondimensional, spectral and
 * paper's scheme), the full problem by KINSOL (enriched scheme; sine and table
 * micro-geometry, so the GSL quadrature runs in both threads) and by Brent (spectral
 * scheme), and the Winkler scheme; each case names its scheme and checks that it ran.
 *
 * Environment: srcdir (the source top directory) for the table files; without it the table
 * scene is skipped.
 */
#include "config.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "impcontact.h"
#include "tap.h"

#define ROUNDS 3
#define NPRESSURE 201

static const char *const value_names[] = {
    "alpha0", "beta0", "kappa", "lam", "P_over_PH", "a0_over_aH", "pstar_max", "n", "rcond",
    "a0", "a_H", "P", "P_H", "p_max", "p_H_max", "t", "k", "ell", "mu", "lambda", "E", "nu", "R",
    "error_estimate.lam", "error_estimate.a0", "error_estimate.p_max",
    "kinsol.nonlinear_iterations"};
#define NVALUES (sizeof value_names / sizeof *value_names)

typedef struct {
  int status;
  int present[NVALUES];
  double value[NVALUES];
  double pressure[NPRESSURE];
  size_t nwarnings;
  char msg[256];
  char method[32];
} snapshot;

typedef struct {
  const char *name;
  const char *text; /* scene text; a "%s" is replaced by the table directory */
  int needs_tables;
  const char *method; /* the scheme that must run (ic_result_method), as the name says */
} scene_case;

static const scene_case cases[] = {
    {"full problem, KINSOL, enriched, sine micro-geometry (default scene)",
     "[material]\nE = 210e9\nnu = 0.3\n[punch]\nR = 0.01\n[load]\nP = 1e5\n[surface]\n"
     "profile = sine\namplitude = 1e-6\nperiod = 1e-5\nH = 1e-4\nshape = sine\ndecay = linear\n",
     0, "enriched"},
    {"simplified problem, spectral, alpha0 = 0.5 beta0 = 2",
     "[model]\nalpha0 = 0.5\nbeta0 = 2\n[solver]\nmethod = spectral\ntol = 1e-10\n", 0, "spectral"},
    {"full problem, KINSOL, enriched, table micro-geometry, sinh decay",
     "[material]\nE = 210e9\nnu = 0.3\n[punch]\nR = 0.01\n[load]\nP = 3e5\n[surface]\n"
     "profile = table\ntable = %s/prof.tab\nH = 1e-4\nshape = table\nshape_table = %s/shape.tab\n"
     "decay = sinh\ndecay_gamma = 1e4\n",
     1, "enriched"},
    {"simplified problem, paper's scheme n = 255",
     "[model]\nalpha0 = 0.2\nbeta0 = 5\n[solver]\nmethod = paper\nn = 255\n", 0, "paper"},
    {"full problem, Brent bracket, spectral, triangle/sawtooth micro-geometry",
     "[material]\nE = 70e9\nnu = 0.33\n[punch]\nR = 0.05\n[load]\nP = 2e4\n[surface]\n"
     "profile = triangle\namplitude = 5e-7\nperiod = 1e-5\nH = 5e-5\nshape = sawtooth\n"
     "decay = quadratic\n[solver]\nmethod = spectral\nnonlinear = bracket\n",
     0, "spectral"},
    {"full problem, KINSOL, Winkler layer",
     "[material]\nmu = 80e9\nnu = 0.3\n[punch]\nR = 0.01\n[load]\nP = 1e5\n[layer]\nt = 0\n"
     "k = 1e15\n",
     0, "winkler"},
};
#define NCASES (sizeof cases / sizeof *cases)

static char table_dir[4096];
static snapshot reference[NCASES];
static int have_case[NCASES];

static void take(const scene_case *c, snapshot *out) {
  memset(out, 0, sizeof *out);
  char text[2048];
  snprintf(text, sizeof text, c->text, table_dir, table_dir);
  ic_scene *sc = NULL;
  if (ic_scene_new(&sc)) {
    out->status = IC_ENOMEM;
    return;
  }
  int st = ic_scene_read_string(sc, text, c->name);
  if (st) {
    out->status = st;
    snprintf(out->msg, sizeof out->msg, "%s", ic_scene_message(sc));
    ic_scene_free(sc);
    return;
  }
  ic_result *r = NULL;
  st = ic_solve(sc, &r);
  out->status = st;
  if (r) {
    snprintf(out->msg, sizeof out->msg, "%s", ic_result_message(r));
    snprintf(out->method, sizeof out->method, "%s", ic_result_method(r));
    if (st == IC_OK) {
      for (size_t i = 0; i < NVALUES; i++)
        out->present[i] = ic_result_get(r, value_names[i], &out->value[i]) == IC_OK;
      for (int i = 0; i < NPRESSURE; i++)
        ic_result_pressure(r, -1.0 + 2.0 * i / (NPRESSURE - 1), &out->pressure[i]);
      out->nwarnings = ic_result_warning_count(r);
    }
    ic_result_free(r);
  }
  ic_scene_free(sc);
}

/* Bit-identical?  On a difference, describe the first one. */
static int same(const snapshot *a, const snapshot *b, char *why, size_t len) {
  if (a->status != b->status) {
    snprintf(why, len, "status %d vs %d", a->status, b->status);
    return 0;
  }
  for (size_t i = 0; i < NVALUES; i++) {
    if (a->present[i] != b->present[i] ||
        (a->present[i] && memcmp(&a->value[i], &b->value[i], sizeof(double)) != 0)) {
      snprintf(why, len, "%s: %.17g vs %.17g", value_names[i], a->value[i], b->value[i]);
      return 0;
    }
  }
  for (int i = 0; i < NPRESSURE; i++)
    if (memcmp(&a->pressure[i], &b->pressure[i], sizeof(double)) != 0) {
      snprintf(why, len, "pressure[%d]: %.17g vs %.17g", i, a->pressure[i], b->pressure[i]);
      return 0;
    }
  if (a->nwarnings != b->nwarnings) {
    snprintf(why, len, "%zu vs %zu warnings", a->nwarnings, b->nwarnings);
    return 0;
  }
  if (strcmp(a->method, b->method) != 0) {
    snprintf(why, len, "method %s vs %s", a->method, b->method);
    return 0;
  }
  if (strcmp(a->msg, b->msg) != 0) {
    snprintf(why, len, "message '%.200s' vs '%.200s'", a->msg, b->msg);
    return 0;
  }
  return 1;
}

typedef struct {
  size_t which;
  pthread_barrier_t *start;
  int mismatches;
  char why[600];
} job;

static void *worker(void *arg) {
  job *j = arg;
  pthread_barrier_wait(j->start);
  for (int round = 0; round < ROUNDS; round++) {
    snapshot s;
    take(&cases[j->which], &s);
    char why[512];
    if (!same(&s, &reference[j->which], why, sizeof why)) {
      if (!j->mismatches) snprintf(j->why, sizeof j->why, "round %d: %s", round, why);
      j->mismatches++;
    }
  }
  return NULL;
}

static void pair(size_t a, size_t b) {
  if (!have_case[a] || !have_case[b]) {
    printf("ok %d - # SKIP %s + %s: table directory unknown (set srcdir)\n", ++tap_n,
           cases[a].name, cases[b].name);
    return;
  }
  pthread_barrier_t start;
  pthread_barrier_init(&start, NULL, 2);
  job ja = {.which = a, .start = &start}, jb = {.which = b, .start = &start};
  pthread_t ta, tb;
  int ca = pthread_create(&ta, NULL, worker, &ja);
  int cb = ca == 0 ? pthread_create(&tb, NULL, worker, &jb) : -1;
  if (ca != 0 || cb != 0) {
    tap_ok(0, "pthread_create failed (%d, %d)", ca, cb);
    if (ca == 0) {
      /* the started thread waits at the barrier for a partner: give it one */
      pthread_barrier_wait(&start);
      pthread_join(ta, NULL);
    }
    pthread_barrier_destroy(&start);
    return;
  }
  pthread_join(ta, NULL);
  pthread_join(tb, NULL);
  pthread_barrier_destroy(&start);
  tap_ok(ja.mismatches == 0, "[%s] beside [%s], %d rounds: bit-identical to alone%s%s",
         cases[a].name, cases[b].name, ROUNDS, ja.mismatches ? ": " : "", ja.why);
  tap_ok(jb.mismatches == 0, "[%s] beside [%s], %d rounds: bit-identical to alone%s%s",
         cases[b].name, cases[a].name, ROUNDS, jb.mismatches ? ": " : "", jb.why);
}

int main(void) {
  (void)tap_rel; /* tap.h's helper is not needed here */
  const char *srcdir = getenv("srcdir");
  if (srcdir && *srcdir)
    snprintf(table_dir, sizeof table_dir, "%s/tests/fuzz/tables", srcdir);

  /* References: each scene alone, before any second thread exists. */
  for (size_t i = 0; i < NCASES; i++) {
    if (cases[i].needs_tables && !table_dir[0]) continue;
    take(&cases[i], &reference[i]);
    have_case[i] = 1;
    tap_ok(reference[i].status == IC_OK && !strcmp(reference[i].method, cases[i].method),
           "alone: [%s] solves (status %d%s%s) with the %s scheme (want %s)", cases[i].name,
           reference[i].status, reference[i].msg[0] ? ": " : "", reference[i].msg,
           reference[i].method, cases[i].method);
    /* and again alone: the library is deterministic in one thread to begin with */
    snapshot again;
    char why[512] = "";
    take(&cases[i], &again);
    tap_ok(same(&again, &reference[i], why, sizeof why), "alone: [%s] solved twice is "
           "bit-identical%s%s", cases[i].name, why[0] ? ": " : "", why);
  }

  pair(0, 1); /* full (KINSOL) beside simplified */
  pair(2, 3); /* full, tables (GSL quadrature) beside simplified, paper's scheme */
  pair(0, 0); /* the same scene in two threads (distinct scene objects) */
  pair(2, 2);
  pair(4, 5); /* Brent beside Winkler */
  pair(0, 2); /* two full KINSOL problems, both through the micro-geometry stage */
  return tap_done();
}
