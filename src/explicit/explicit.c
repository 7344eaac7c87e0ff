/* src/explicit/explicit.c — ic_explicit_solve: the scene's body solved explicitly on a grid
 * (explicit.h), its contact spots, ends, moments and period averages, and their error
 * estimates from grid refinement.
 *
 * The grid.  With undulations (amplitude > 0, or a table) the cell is l / m, m =
 * explicit.points_per_period (default 64, a multiple of 4), and the window holds 2K + 1 whole
 * periods centred on the crest at x = 0, K from the plane-boundary width a_H with a margin;
 * on a plane boundary (amplitude 0: Hertz) the cell is a_H / explicit.cells_per_width
 * (default 1024).  When the contact reaches within a period (or 4 cells) of the window's edge
 * the window grows by half and the solve starts again.
 *
 * The levels.  The same window is solved on the grids n, n/2, n/4 (and coarser ones, down to
 * 4 cells per period or 256 cells, only to start the finer: each level starts from the
 * coarser one's pressure, which saves most of the conjugate-gradient iterations).  The
 * quantities of the finest level are the answer; error_estimate.Q = 2 |Q_n - Q_{n/2}| / |Q_n|,
 * which bounds the error of a quantity converging at any order >= log2(1.5) (the contact ends
 * of this piecewise-constant scheme converge at order 1, a_moment and the pressures at order
 * 2, doc/explicit.md);
 * order.a0, the observed order log2(|Q_{n/4} - Q_{n/2}| / |Q_{n/2} - Q_n|), and a0_extrapolated,
 * Richardson's extrapolation with it, where it lies between 0.9 and 3.
 */
#include "config.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "impcontact.h"
#include "result/result.h"
#include "micro/microgeometry.h"
#include "punch/punch.h"
#include "scene/scene.h"
#include "util/util.h"
#include "explicit/explicit.h"
#include "explicit/explicit_object.h"

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int fail(ic_explicit *e, int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static int fail(ic_explicit *e, int status, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(e->msg, sizeof e->msg, fmt, ap);
  va_end(ap);
  e->status = status;
  return status;
}

/* One grid of the window. */
typedef struct {
  size_t n;
  double dx;
  double *p, *gap, *shape;
} level;

static void level_free(level *L) {
  free(L->p), free(L->gap), free(L->shape);
  L->p = L->gap = L->shape = NULL;
}

/* f + h0 at the level's cell centres. */
static int level_shape(const ic_explicit *e, const ic_plan *pl, level *L, char *msg, size_t len) {
  if (e->profiled) {
    int st = mg_profile_sample(&pl->surface, e->x0, L->dx, L->n, L->shape, NULL, NULL, msg, len);
    if (st) return st;
  } else
    for (size_t i = 0; i < L->n; i++) L->shape[i] = 0.0;
  for (size_t i = 0; i < L->n; i++) {
    double x = e->x0 + ((double)i + 0.5) * L->dx;
    L->shape[i] += ic_punch_height(&pl->punch, x) - (pl->asym ? pl->tilt * x : 0.0);
  }
  return IC_OK;
}

/* The period average at x: (1/l) int_{x - l/2}^{x + l/2} p, from the cumulative integral. */
static double cum_at(const double *cum, size_t n, double x0, double dx, const double *p, double x) {
  double u = (x - x0) / dx;
  if (u <= 0.0) return 0.0;
  if (u >= (double)n) return cum[n];
  size_t k = (size_t)u;
  return cum[k] + p[k] * (u - (double)k) * dx;
}

/* The least gap over the cells from 1/2 to 3/2 of mk cells (one period) beyond cell end,
 * outward dir: the next crest out, and where it is. */
static void next_crest(const ic_explicit *e, const level *L, size_t end, int dir, size_t mk, double *g, double *x) {
  *g = *x = NAN;
  for (size_t d = mk / 2; d <= mk + mk / 2; d++) {
    if (dir < 0 ? end < d : end + d >= L->n) break;
    size_t i = dir < 0 ? end - d : end + d;
    if (!(L->gap[i] >= *g)) *g = L->gap[i], *x = e->x0 + ((double)i + 0.5) * L->dx;
  }
}

static void measure(const ic_explicit *e, const level *L, xp_quantities *q, double *spots, size_t *nspots) {
  size_t n = L->n, ns = 0, first = 0, last = 0;
  double dx = L->dx, left = NAN, right = NAN, width = 0.0, mom = 0.0, pmax = 0.0;
  for (size_t i = 0; i < n;) {
    if (!(L->p[i] > 0.0)) {
      i++;
      continue;
    }
    size_t j = i;
    while (j + 1 < n && L->p[j + 1] > 0.0) j++;
    double a, b;
    xp_spot_ends(L->p, L->gap, n, e->x0, dx, i, j, &a, &b);
    if (spots) spots[2 * ns] = a, spots[2 * ns + 1] = b;
    if (!ns) left = a, first = i;
    right = b, last = j;
    width += b - a;
    ns++;
    i = j + 1;
  }
  for (size_t i = 0; i < n; i++) {
    double x = e->x0 + ((double)i + 0.5) * dx;
    mom += L->p[i] * dx * (x * x + dx * dx / 12.0); /* exact over the cell */
    if (L->p[i] > pmax) pmax = L->p[i];
  }
  q->v[XQ_A0] = 0.5 * (right - left);
  q->v[XQ_LEFT] = left;
  q->v[XQ_RIGHT] = right;
  q->v[XQ_SPOTS] = (double)ns;
  q->v[XQ_FRACTION] = width / (right - left);
  q->v[XQ_MOMENT] = 2.0 * sqrt(mom / e->P);
  q->v[XQ_PMAX] = pmax;
  q->v[XQ_PPERIOD] = NAN;
  q->gnext[0] = q->gnext[1] = q->xnext[0] = q->xnext[1] = NAN;
  size_t mk = (size_t)llround(e->l / dx);
  if (e->profiled && ns && mk >= 4) {
    next_crest(e, L, first, -1, mk, &q->gnext[0], &q->xnext[0]);
    next_crest(e, L, last, 1, mk, &q->gnext[1], &q->xnext[1]);
  }
  if (e->profiled && e->l > 0.0) {
    double *cum = malloc((n + 1) * sizeof *cum);
    if (cum) {
      cum[0] = 0.0;
      for (size_t i = 0; i < n; i++) cum[i + 1] = cum[i] + L->p[i] * dx;
      double best = 0.0;
      for (size_t i = 0; i < n; i++) {
        double x = e->x0 + ((double)i + 0.5) * dx;
        double v = (cum_at(cum, n, e->x0, dx, L->p, x + 0.5 * e->l) - cum_at(cum, n, e->x0, dx, L->p, x - 0.5 * e->l)) / e->l;
        if (v > best) best = v;
      }
      q->v[XQ_PPERIOD] = best;
      free(cum);
    }
  }
  if (nspots) *nspots = ns;
}

/* xp_solve's progress, told to the caller's callback with the level's place in the window. */
static void level_progress(void *data, size_t iteration, double change) {
  ic_explicit *e = data;
  double f = change > 0.0 && change < 1.0 ? fmin(1.0, log(change) / e->log_tol) : change > 0.0 ? 0.0 : 1.0;
  e->pg.iteration = iteration;
  e->pg.change = change;
  /* the change is not monotone: the share never goes back within a window */
  e->pg.done = fmax(e->pg.done, (e->work_before + f * (double)e->pg.cells) / e->work_total);
  e->progress(&e->pg, e->pdata);
}

/* A new window of nlev levels for the progress callback: its work is the levels' cells. */
static void progress_window(ic_explicit *e, size_t n, size_t nlev) {
  e->pg.window++;
  e->pg.levels = nlev;
  e->work_before = e->pg.done = 0.0;
  e->work_total = 0.0;
  for (size_t k = 0; k < nlev; k++) e->work_total += (double)(n >> k);
}

/* The finest level's spots, quantities and approach, and whether the contact came near the
 * window's edge. */
static int finest_results(ic_explicit *e, const level *L, const xp_stats *xs, int *near_edge) {
  size_t cnt = 0, ns = 0;
  for (size_t i = 0; i < L->n; i++)
    if (L->p[i] > 0.0 && (i == 0 || !(L->p[i - 1] > 0.0))) cnt++;
  free(e->spots);
  e->spots = malloc((2 * cnt + 1) * sizeof *e->spots);
  if (!e->spots) return fail(e, IC_ENOMEM, "explicit: out of memory");
  measure(e, L, &e->q[0], e->spots, &ns);
  e->nspots = ns;
  /* datum of the approach: the displacement vanishes at distance L_ref from a line load
   * (fftconv's is the cell width) */
  e->approach = xs->delta - 2.0 / (M_PI * e->Estar) * e->P * log(L->dx / e->L_ref);
  size_t first = 0, last = L->n - 1;
  while (first < L->n && !(L->p[first] > 0.0)) first++;
  while (last > first && !(L->p[last] > 0.0)) last--;
  size_t margin = e->m ? e->m : 4;
  *near_edge = first < margin || last + margin >= L->n;
  return IC_OK;
}

/* Solve the window on the levels; 1 if the contact came near the window's edge. */
static int solve_window(ic_explicit *e, const ic_plan *pl, size_t n, double dx, int *near_edge) {
  size_t nlev = 1;
  /* coarser levels while n halves, keeping 4 cells per period (or 256 cells) */
  while (n % (1u << nlev) == 0 && n >> nlev >= 64 && (!e->m || ((e->m >> nlev) >= 4 && e->m % (1u << nlev) == 0)))
    nlev++;
  if (nlev < 3) return fail(e, IC_EINVAL, "explicit: the grid of %zu cells cannot be halved twice (explicit.points_per_period a multiple of 4)", n);
  level L = {0}, C = {0};
  int st = IC_OK;
  e->iterations = 0;
  progress_window(e, n, nlev);
  for (size_t k = nlev; k-- > 0;) {
    L.n = n >> k;
    L.dx = dx * (double)(1u << k);
    L.p = calloc(L.n, sizeof *L.p);
    L.gap = malloc(L.n * sizeof *L.gap);
    L.shape = malloc(L.n * sizeof *L.shape);
    if (!L.p || !L.gap || !L.shape) {
      st = fail(e, IC_ENOMEM, "explicit: out of memory for %zu cells", L.n);
      break;
    }
    if ((st = level_shape(e, pl, &L, e->msg, sizeof e->msg))) {
      e->status = st;
      break;
    }
    if (C.p)
      for (size_t i = 0; i < L.n; i++) L.p[i] = C.p[i / 2];
    level_free(&C);
    /* the levels below n/4 only start the next: a loose tolerance, and an unconverged
     * pressure is still a start */
    int start_only = k >= 3;
    xp_problem pr = {L.n, L.dx, 0, L.shape, e->P, e->Estar, start_only ? 1e-5 : e->tol,
                     start_only ? 2000 : 20000 + 20 * (size_t)sqrt((double)L.n), 1,
                     e->threads, e->progress ? level_progress : NULL, e};
    e->pg.level = nlev - k;
    e->pg.cells = L.n;
    e->log_tol = log(pr.tol);
    xp_stats xs;
    st = xp_solve(&pr, L.p, L.gap, &xs);
    e->work_before += (double)L.n;
    if (start_only && st == IC_ENOCONV) st = IC_OK;
    e->iterations += xs.iterations;
    if (st) {
      fail(e, st, "explicit: the conjugate gradient on %zu cells %s (relative change %.3g after %zu iterations)",
           L.n, st == IC_ENOCONV ? "did not converge" : "failed", xs.change, xs.iterations);
      break;
    }
    free(L.shape);
    L.shape = NULL;
    if (k == 0) {
      st = finest_results(e, &L, &xs, near_edge);
      break;
    }
    if (k < 3) measure(e, &L, &e->q[k], NULL, NULL);
    C = L;
    L = (level){0};
  }
  if (st) {
    level_free(&L);
    level_free(&C);
    return st;
  }
  free(e->p);
  e->p = L.p;
  free(L.gap);
  e->n = n;
  e->dx = dx;
  return IC_OK;
}

static const char *const qnames[XQ_N] = {"a0", "contact_left", "contact_right", "spots", "contact_fraction",
                                         "a_moment", "p_max", "p_period_max"};

const char *ic_explicit_quantity_name(int q) { return q >= 0 && q < XQ_N ? qnames[q] : NULL; }

/* What the explicit body cannot be solved for, or IC_OK. */
static int explicit_refusals(ic_explicit *e, const ic_plan *pl) {
  if (!pl->physical)
    return fail(e, IC_EINVAL, "the explicit solution needs a physical scene (material, punch, load and "
                              "surface in SI units): this one is nondimensional (model.* keys)");
  if (pl->problem != IC_PROBLEM_FULL)
    return fail(e, IC_EINVAL, "the explicit solution needs the load (load.P): load.a0 prescribes the "
                              "model's half-width, which the explicit body does not have");
  if (pl->surface.profile == MG_PROFILE_NONE)
    return fail(e, IC_EINVAL, "surface.profile = none: the explicit solution needs a surface profile "
                              "(sine, triangle or table; amplitude 0 gives Hertz's body)");
  if (pl->asym && pl->moment_given)
    return fail(e, IC_EUNSUP, "the explicit solution takes a given tilt (punch.tilt), not a moment "
                              "(load.M, load.eccentricity)");
  if (pl->complete)
    return fail(e, IC_EUNSUP, "the explicit solution does not take the flat punch with sharp corners "
                              "(punch.R = 0): its pressure is not bounded");
  return IC_OK;
}

/* The body's constants and the grid's keys: points per period on a profiled surface, cells
 * per Hertz width on a flat one. */
static int explicit_setup(ic_explicit *e, const ic_scene *sc, const ic_plan *pl) {
  e->Estar = pl->E_composite; /* the half-space's E*, or with an elastic punch the pair's */
  e->P = pl->P;
  e->a_H = pl->a_H;
  e->L_ref = isfinite(pl->R) && pl->R > 0.0 ? pl->R : pl->a_H;
  e->profiled = pl->surface.profile == MG_PROFILE_TABLE || pl->surface.amplitude > 0.0;
  e->corners = e->profiled && pl->surface.profile == MG_PROFILE_TRIANGLE;
  e->tol = ic_scene_user_set(sc, IC_K_EXPLICIT_TOL) ? ic_scene_num(sc, IC_K_EXPLICIT_TOL) : 1e-9;
  if (!e->profiled) {
    e->l = isfinite(pl->surface.period) ? pl->surface.period : 0.0;
    e->cpw = ic_scene_user_set(sc, IC_K_EXPLICIT_CELLS_PER_WIDTH)
                 ? (size_t)ic_scene_num(sc, IC_K_EXPLICIT_CELLS_PER_WIDTH) : 1024;
    return IC_OK;
  }
  double l = 0.0, hmax = 0.0, dummy;
  int st = mg_profile_sample(&pl->surface, 0.0, 1.0, 1, &dummy, &l, &hmax, e->msg, sizeof e->msg);
  if (st) return e->status = st;
  e->l = l, e->hmax = hmax;
  e->m = ic_scene_user_set(sc, IC_K_EXPLICIT_POINTS_PER_PERIOD)
             ? (size_t)ic_scene_num(sc, IC_K_EXPLICIT_POINTS_PER_PERIOD) : 64;
  if (e->m % 4)
    return fail(e, IC_EINVAL, "explicit.points_per_period = %zu: a multiple of 4 (the grid is halved twice for "
                "the error estimate)", e->m);
  return IC_OK;
}

/* Windows of growing width until the contact stays clear of the edges. */
static int explicit_windows(ic_explicit *e, const ic_plan *pl) {
  double half = 1.3 * e->a_H + (e->profiled ? 2.0 * e->l : 0.0);
  int st = IC_OK;
  for (int attempt = 0; attempt < 8; attempt++) {
    size_t n;
    double dx;
    if (e->profiled) {
      size_t K = (size_t)ceil(half / e->l);
      dx = e->l / (double)e->m;
      n = (2 * K + 1) * e->m;
      e->x0 = -((double)K + 0.5) * e->l;
    } else {
      dx = e->a_H / (double)e->cpw;
      size_t hc = (size_t)ceil(half / dx);
      hc = (hc + 7) / 8 * 8;
      n = 2 * hc;
      e->x0 = -(double)hc * dx;
    }
    if (n > (size_t)1 << 27)
      return fail(e, IC_EINVAL, "explicit: the window needs %zu cells (more than 2^27): fewer "
                  "explicit.points_per_period, or a scene with fewer periods under the contact", n);
    int near = 0;
    if ((st = solve_window(e, pl, n, dx, &near))) return st;
    if (!near) return IC_OK;
    half *= 1.5;
  }
  return fail(e, IC_ENOCONV, "explicit: the contact reaches the edge of every window tried (up to %g m)", half / 1.5);
}

/* The estimates from the three grids, the observed orders, a0 extrapolated where its order is
 * one a grid's refinement can show. */
/* The bound from three grids: twice the last difference (the error of a quantity converging at
 * any order q >= log2(1.5) is |q1 - q2| / (2^q - 1) <= 2 |q1 - q2|), and no less than the
 * difference before it (the grids before the asymptotic range converge erratically: a spot's
 * few cells, doc/validation.md). */
static double bound3(double q1, double q2, double q4) { return fmax(2.0 * fabs(q1 - q2), fabs(q2 - q4)); }

/* A crest beyond the outermost spot whose gap is within its own bound of 0 may touch on a finer
 * grid (a profile sampled at the cell centres misses a sharp crest's tip): then the end may
 * move there, and the ends', a0's, spots' and fraction's estimates say so. */
static void explicit_next_crests(ic_explicit *e) {
  const xp_quantities *q = e->q;
  double d[2] = {0.0, 0.0}, ends[2] = {q[0].v[XQ_LEFT], q[0].v[XQ_RIGHT]};
  int moved = 0;
  for (int s = 0; s < 2; s++) {
    double g1 = q[0].gnext[s], b = bound3(g1, q[1].gnext[s], q[2].gnext[s]);
    /* or closing without the shrinking steps the bound assumes (ratio above 2^-0.58) */
    double g2 = q[1].gnext[s], g4 = q[2].gnext[s];
    int closing = g1 < g2 && fabs(g1 - g2) > 0.67 * fabs(g2 - g4);
    if (!isfinite(b) || !(g1 <= b || closing)) continue;
    d[s] = fabs(q[0].xnext[s] - ends[s]);
    e->est[s ? XQ_RIGHT : XQ_LEFT] = fmax(e->est[s ? XQ_RIGHT : XQ_LEFT], d[s] / fabs(ends[s]));
    moved++;
  }
  if (!moved) return;
  e->est[XQ_A0] = fmax(e->est[XQ_A0], 0.5 * (d[0] + d[1]) / q[0].v[XQ_A0]);
  e->est[XQ_SPOTS] = fmax(e->est[XQ_SPOTS], (double)moved / q[0].v[XQ_SPOTS]);
  e->est[XQ_FRACTION] = fmax(e->est[XQ_FRACTION], (d[0] + d[1]) / (ends[1] - ends[0]));
}

static void explicit_estimates(ic_explicit *e) {
  for (int k = 0; k < XQ_N; k++) {
    double q1 = e->q[0].v[k], q2 = e->q[1].v[k], q4 = e->q[2].v[k], b = bound3(q1, q2, q4);
    e->est[k] = q1 != 0.0 ? b / fabs(q1) : b;

    e->order[k] = log2(fabs(q4 - q2) / fabs(q2 - q1));
  }
  explicit_next_crests(e);
  /* the triangle's crests are corners, under which the local pressure is log-singular: its
   * peak grows with every halving and has no error to estimate */
  if (e->corners) e->est[XQ_PMAX] = INFINITY;
  e->a0_extrapolated = NAN;
  double ord = e->order[XQ_A0];
  if (ord >= 0.9 && ord <= 3.0)
    e->a0_extrapolated = e->q[0].v[XQ_A0] + (e->q[0].v[XQ_A0] - e->q[1].v[XQ_A0]) / (pow(2.0, ord) - 1.0);
}

/* The FFTW threads opt asks for: jobs as in batch mode (0: one per available core). */
static int explicit_threads(const ic_explicit_options *opt) {
  if (!opt || opt->jobs == 1 || opt->jobs < 0) return 1;
  if (opt->jobs > 1) return opt->jobs;
  long n = ic_available_cores();
  return n < 64 ? (int)n : 64;
}

int ic_explicit_solve(const ic_scene *sc, ic_explicit **out) { return ic_explicit_solve_with(sc, NULL, out); }

int ic_explicit_solve_with(const ic_scene *sc, const ic_explicit_options *opt, ic_explicit **out) {
  ic_explicit *e = calloc(1, sizeof *e);
  *out = e;
  if (!e) return IC_ENOMEM;
  e->threads = explicit_threads(opt);
  e->progress = opt ? opt->progress : NULL;
  e->pdata = opt ? opt->data : NULL;
  double t0 = now_s();
  ic_plan *pl = NULL;
  int st = ic_plan_prepare(sc, NULL, 0, &pl, NULL, e->msg, sizeof e->msg);
  if (st) return e->status = st;
  if (!(st = explicit_refusals(e, pl)) && !(st = explicit_setup(e, sc, pl))) st = explicit_windows(e, pl);
  ic_plan_unref(pl);
  if (st) return st;
  explicit_estimates(e);
  e->cum = malloc((e->n + 1) * sizeof *e->cum);
  if (!e->cum) return fail(e, IC_ENOMEM, "explicit: out of memory");
  e->cum[0] = 0.0;
  for (size_t i = 0; i < e->n; i++) e->cum[i + 1] = e->cum[i] + e->p[i] * e->dx;
  e->time_s = now_s() - t0;
  e->msg[0] = '\0';
  e->status = IC_OK;
  return IC_OK;
}

void ic_explicit_free(ic_explicit *e) {
  if (!e) return;
  free(e->p), free(e->cum), free(e->spots), free(e->curve);
  free(e);
}

const char *ic_explicit_message(const ic_explicit *e) { return e ? e->msg : "out of memory"; }

size_t ic_explicit_collect(const ic_explicit *e, ic_named *v, size_t cap) {
  size_t n = 0;
#define PUT(nm, val, pr) ((void)(n < cap ? (v[n++] = (ic_named){nm, (double)(val), (pr)}, 0) : 0))
  for (int k = 0; k < XQ_N; k++)
    PUT(qnames[k], e->q[0].v[k], k != XQ_PPERIOD || e->profiled);
  PUT("approach", e->approach, 1);
  PUT("grid_points", e->n, 1);
  PUT("dx", e->dx, 1);
  PUT("points_per_period", e->m, e->profiled);
  PUT("cells_per_width", e->cpw, !e->profiled);
  PUT("iterations", e->iterations, 1);
  PUT("time_s", e->time_s, 1);
  PUT("order.a0", e->order[XQ_A0], isfinite(e->order[XQ_A0]));
  PUT("a0_extrapolated", e->a0_extrapolated, isfinite(e->a0_extrapolated));
  PUT("H_match", e->H_match, e->have_match);
  PUT("a_moment_model", e->model_a_moment, e->have_model);
  for (int k = 0; k < XQ_N; k++) {
    static const char *const en[XQ_N] = {"error_estimate.a0", "error_estimate.contact_left",
                                         "error_estimate.contact_right", "error_estimate.spots",
                                         "error_estimate.contact_fraction", "error_estimate.a_moment",
                                         "error_estimate.p_max", "error_estimate.p_period_max"};
    PUT(en[k], e->est[k], k != XQ_PPERIOD || e->profiled);
  }
#undef PUT
  return n;
}

int ic_explicit_get(const ic_explicit *e, const char *name, double *value) {
  if (!e) return IC_EINVAL;
  if (e->status) return e->status;
  ic_named v[64];
  size_t n = ic_explicit_collect(e, v, 64);
  for (size_t i = 0; i < n; i++)
    if (!strcmp(v[i].name, name)) {
      if (!v[i].present) return IC_ENOTFOUND;
      *value = v[i].value;
      return IC_OK;
    }
  return IC_ENOTFOUND;
}

size_t ic_explicit_spot_count(const ic_explicit *e) { return e && !e->status ? e->nspots : 0; }

int ic_explicit_spot(const ic_explicit *e, size_t i, double *left, double *right) {
  if (!e || e->status) return e ? e->status : IC_EINVAL;
  if (i >= e->nspots) return IC_ENOTFOUND;
  *left = e->spots[2 * i];
  *right = e->spots[2 * i + 1];
  return IC_OK;
}

size_t ic_explicit_grid(const ic_explicit *e, double *x0, double *dx) {
  if (!e || e->status) return 0;
  if (x0) *x0 = e->x0;
  if (dx) *dx = e->dx;
  return e->n;
}

int ic_explicit_pressure(const ic_explicit *e, double x, double *p, double *p_period) {
  if (!e || e->status) return e ? e->status : IC_EINVAL;
  double u = (x - e->x0) / e->dx;
  if (p) *p = u >= 0.0 && u < (double)e->n ? e->p[(size_t)u] : 0.0;
  if (p_period) {
    if (!e->profiled) return IC_ENOTFOUND;
    *p_period = (cum_at(e->cum, e->n, e->x0, e->dx, e->p, x + 0.5 * e->l) -
                 cum_at(e->cum, e->n, e->x0, e->dx, e->p, x - 0.5 * e->l)) / e->l;
  }
  return IC_OK;
}
