/* src/disc/discretisation.c — allocation of a discretisation of any type, the list of schemes,
 * and the resolution sequences they share. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>

#include "disc/discretisation.h"
#include "impcontact.h"

const ic_disc_type *const ic_schemes[] = {&ic_disc_enriched, &ic_disc_mapped, &ic_disc_spectral,
                                          &ic_disc_paper, &ic_disc_winkler, &ic_disc_panel, NULL};

const ic_disc_type *ic_scheme_by_name(const char *name) {
  for (size_t i = 0; ic_schemes[i]; i++)
    if (!strcmp(ic_schemes[i]->name, name)) return ic_schemes[i];
  return NULL;
}

int ic_disc_init(ic_disc *d, const ic_disc_type *type, size_t n, const ic_punch *punch) {
  memset(d, 0, sizeof *d);
  if (n < type->n_min || n > type->n_max) return IC_EINVAL;
  /* Every scheme solves for a centred contact, where one of the end conditions
   * (25) is redundant; an asymmetric punch needs its centre as an unknown,
   * fixed by both (MATH §7).  The spectral schemes also keep only the even
   * half of the basis. */
  if (!ic_punch_symmetric(punch)) return IC_EUNSUP;
  d->punch = *punch;
  d->type = type;
  d->n = n;
  return type->init(d);
}

void ic_disc_release(ic_disc *d) {
  if (d->type && d->state) d->type->release(d);
  d->state = NULL;
}

size_t ic_seq_next_in(size_t start, size_t (*step)(size_t), size_t n) {
  size_t k = start;
  while (k <= n) k = step(k);
  return k;
}

size_t ic_seq_prev_in(size_t start, size_t (*step)(size_t), size_t n) {
  size_t k = start, prev = k;
  while (k < n) prev = k, k = step(k);
  return k == n && prev < n ? prev : 0;
}

/* Growth by 3/2 keeps the triple's ratios at 1.5: 2, 3, 5, 8, 12, 18, 27, 41, 62, 93, ... */
static size_t grow(size_t k) { return (3 * k + 1) / 2; }

size_t ic_seq_growth_next(size_t n) { return ic_seq_next_in(2, grow, n); }

size_t ic_seq_growth_coarse(size_t n) {
  size_t c = ic_seq_prev_in(2, grow, n);
  return c ? c : (2 * n) / 3;
}

double ic_seq_ratio(size_t n, size_t nc) { return (double)n / (double)nc; }

/* A pair estimate assumes the error falls fast and smoothly; a punch whose f is not analytic
 * (the wedge, a flat punch, an odd power) converges algebraically and with oscillations. */
int ic_disc_smooth_only(const ic_disc_regime *g, const char *scheme, char *why, size_t len) {
  if (!g->rough) return 1;
  snprintf(why, len,
           "the %s punch's right-hand side is not analytic, and the %s scheme's pair estimate "
           "assumes it is; use solver.method = auto (the spectral scheme, whose estimate rests on "
           "the order its levels show)",
           g->rough, scheme);
  return 0;
}

double ic_disc_cost_from(const double (*rows)[2], double tol) {
  if (!(tol < rows[0][0])) return rows[0][1];
  for (size_t i = 1; rows[i][0] > 0; i++) {
    if (tol < rows[i][0]) continue;
    double w = log(rows[i - 1][0] / tol) / log(rows[i - 1][0] / rows[i][0]);
    return (1 - w) * rows[i - 1][1] + w * rows[i][1];
  }
  return INFINITY;
}

typedef struct {
  double (*f)(double, void *);
  void *data;
} negated;
static double negate(double x, void *p) {
  const negated *n = p;
  return -n->f(x, n->data);
}

double ic_disc_polish_max(double (*f)(double x, void *data), void *data, double *x, double fx, double lo,
                          double hi, double tol) {
  negated ng = {f, data};
  gsl_function F = {negate, &ng};
  gsl_min_fminimizer *mz = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
  double best = fx;
  if (mz && gsl_min_fminimizer_set_with_values(mz, &F, *x, -fx, lo, -f(lo, data), hi, -f(hi, data)) ==
                GSL_SUCCESS) {
    for (int it = 0; it < 100; it++) {
      if (gsl_min_fminimizer_iterate(mz) != GSL_SUCCESS) break;
      double a = gsl_min_fminimizer_x_lower(mz), b = gsl_min_fminimizer_x_upper(mz);
      if (gsl_min_test_interval(a, b, tol, 0.0) == GSL_SUCCESS) break;
    }
    double v = -gsl_min_fminimizer_f_minimum(mz);
    if (v > best) best = v, *x = gsl_min_fminimizer_x_minimum(mz);
  }
  if (mz) gsl_min_fminimizer_free(mz);
  return best;
}

double ic_disc_sampled_max(void (*many)(const double *s, double *p, size_t count, void *data),
                           double (*one)(double s, void *data), void *data, double *s_at) {
  /* Sample, then polish the best sample with Brent's minimiser (GSL). */
  enum { SAMPLES = 200 };
  double best = -INFINITY, sb = 0.0, ss[SAMPLES + 1], ps[SAMPLES + 1];
  size_t ib = 0;
  for (size_t i = 0; i <= SAMPLES; i++) ss[i] = -1.0 + 2.0 * (double)i / SAMPLES;
  many(ss, ps, SAMPLES + 1, data);
  for (size_t i = 0; i <= SAMPLES; i++)
    if (ps[i] > best) best = ps[i], sb = ss[i], ib = i;
  if (ib > 0 && ib < SAMPLES)
    best = ic_disc_polish_max(one, data, &sb, best, sb - 2.0 / SAMPLES, sb + 2.0 / SAMPLES, 1e-10);
  if (s_at) *s_at = sb;
  return best;
}
