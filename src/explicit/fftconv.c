/* src/explicit/fftconv.c — the FFT convolution of fftconv.h (FFTW 3). */
#include "config.h"

#include <complex.h>
#include <math.h>
#include <threads.h>
#include <stdlib.h>

#include <fftw3.h>
#include <gsl/gsl_sf_clausen.h>

#include "explicit/fftconv.h"

struct xp_conv {
  size_t n, m; /* cells; transform length (2n open, n periodic) */
  double *buf;
  fftw_complex *hat;
  double *khat; /* the kernel's transform: real, the kernel being even */
  double kinv;  /* the preconditioner's |k| weight: pi E* / (m dx) per mode index, over m */
  fftw_plan fwd, bwd;
};

/* Only fftw_execute is thread-safe; planning (and destroying plans) touches FFTW's global
 * state, so distinct threads' solves take turns for it. */
static mtx_t plan_lock;
static once_flag plan_once = ONCE_FLAG_INIT;
static int plan_lock_ok;
static void plan_lock_init(void) { plan_lock_ok = mtx_init(&plan_lock, mtx_plain) == thrd_success; }
/* C11 threads as everywhere in the library; a lock that cannot be made refuses the plan */
static int plan_lock_take(void) {
  call_once(&plan_once, plan_lock_init);
  return plan_lock_ok && mtx_lock(&plan_lock) == thrd_success;
}
/* Below this transform length FFTW's threads cost more than they save (doc/validation.md). */
#define THREADS_MIN ((size_t)1 << 17)
static int threads_ok = -1; /* fftw_init_threads' answer, under plan_lock; -1: not asked */

/* int_{j - 1/2}^{j + 1/2} ln|s| ds, from the primitive s ln|s| - s. */
static double cell_log(double j) {
  double a = j - 0.5, b = j + 0.5;
  double fa = a == 0.0 ? 0.0 : a * log(fabs(a)) - a, fb = b == 0.0 ? 0.0 : b * log(fabs(b)) - b;
  return fb - fa;
}

/* 2n points are enough; a length of small primes keeps FFTW on its fast codelets. */
static size_t fast_length(size_t m) {
  for (;; m++) {
    size_t r = m;
    while (r % 2 == 0) r /= 2;
    while (r % 3 == 0) r /= 3;
    while (r % 5 == 0) r /= 5;
    if (r == 1) return m;
  }
}

xp_conv *xp_conv_new(size_t n, double dx, double Estar, int periodic, int threads) {
  xp_conv *c = calloc(1, sizeof *c);
  if (!c) return NULL;
  c->n = n;
  c->m = periodic ? n : fast_length(2 * n);
  size_t m = c->m, mh = m / 2 + 1;
  c->buf = fftw_alloc_real(m);
  c->hat = fftw_alloc_complex(mh);
  c->khat = malloc(mh * sizeof *c->khat);
  if (!c->buf || !c->hat || !c->khat) {
    xp_conv_free(c);
    return NULL;
  }
  if (!plan_lock_take()) {
    xp_conv_free(c);
    return NULL;
  }
#ifdef HAVE_FFTW3_THREADS
  if (threads > 1 && threads_ok < 0) threads_ok = fftw_init_threads() != 0;
  /* the count is global to FFTW's planner: set for each plan (1 when threads failed) */
  if (threads_ok > 0) fftw_plan_with_nthreads(threads > 1 && m >= THREADS_MIN ? threads : 1);
#else
  (void)threads, (void)threads_ok;
#endif
  c->fwd = fftw_plan_dft_r2c_1d((int)m, c->buf, c->hat, FFTW_ESTIMATE);
  c->bwd = fftw_plan_dft_c2r_1d((int)m, c->hat, c->buf, FFTW_ESTIMATE);
  mtx_unlock(&plan_lock);
  if (!c->fwd || !c->bwd) {
    xp_conv_free(c);
    return NULL;
  }
  double scale = -2.0 / (M_PI * Estar) * dx;
  c->kinv = M_PI * Estar / ((double)m * dx) / (double)m;
  for (size_t i = 0; i < m; i++) c->buf[i] = 0.0;
  if (periodic) {
    /* int over the cell of ln|2 sin(pi t / l)| = -(l / 2 pi) [Cl2(2 pi t / l)] (Clausen) */
    double w = 2.0 * M_PI / (double)n;
    for (size_t j = 0; j < n; j++) {
      double jj = j <= n / 2 ? (double)j : (double)j - (double)n;
      double v = -((double)n / (2.0 * M_PI)) * (gsl_sf_clausen(w * (jj + 0.5)) - gsl_sf_clausen(w * (jj - 0.5)));
      c->buf[j] = scale * v;
    }
  } else {
    for (size_t j = 0; j < n; j++) {
      double v = scale * cell_log((double)j);
      c->buf[j] = v;
      if (j) c->buf[m - j] = v;
    }
  }
  fftw_execute(c->fwd);
  for (size_t k = 0; k < mh; k++) c->khat[k] = creal(c->hat[k]) / (double)m;
  return c;
}

void xp_conv_free(xp_conv *c) {
  if (!c) return;
  if (c->fwd || c->bwd) { /* plans exist only where the lock was made */
    int locked = plan_lock_take();
    if (c->fwd) fftw_destroy_plan(c->fwd);
    if (c->bwd) fftw_destroy_plan(c->bwd);
    if (locked) mtx_unlock(&plan_lock);
  }
  fftw_free(c->buf);
  fftw_free(c->hat);
  free(c->khat);
  free(c);
}

void xp_conv_apply(xp_conv *c, const double *in, double *out) {
  size_t n = c->n, m = c->m, mh = m / 2 + 1;
  for (size_t i = 0; i < n; i++) c->buf[i] = in[i];
  for (size_t i = n; i < m; i++) c->buf[i] = 0.0;
  fftw_execute(c->fwd);
  for (size_t k = 0; k < mh; k++) c->hat[k] *= c->khat[k];
  fftw_execute(c->bwd);
  for (size_t i = 0; i < n; i++) out[i] = c->buf[i];
}

void xp_conv_precond(xp_conv *c, const double *in, double *out) {
  size_t n = c->n, m = c->m, mh = m / 2 + 1;
  for (size_t i = 0; i < n; i++) c->buf[i] = in[i];
  for (size_t i = n; i < m; i++) c->buf[i] = 0.0;
  fftw_execute(c->fwd);
  /* the Flamant symbol is 2 / (E* |w|): its inverse (E* / 2) |w|, w = 2 pi k / (m dx), in
   * the units of K's (the cells entering the contact take their pressure from the gap);
   * the mean (k = 0), which the load fixes, at half the first mode's weight */
  c->hat[0] *= 0.5 * c->kinv;
  for (size_t k = 1; k < mh; k++) c->hat[k] *= c->kinv * (double)k;
  fftw_execute(c->bwd);
  for (size_t i = 0; i < n; i++) out[i] = c->buf[i];
}

size_t xp_conv_bytes(const xp_conv *c) {
  size_t mh = c->m / 2 + 1;
  return c->m * sizeof(double) + mh * (sizeof(fftw_complex) + sizeof(double));
}
