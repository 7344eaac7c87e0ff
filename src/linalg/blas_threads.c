/* src/linalg/blas_threads.c — how many threads the BLAS under UMFPACK may use in one solve.
 *
 * UMFPACK hands its dense fronts (a whole system block here: 20 to 2000 unknowns) to the
 * BLAS.  A threaded BLAS (OpenBLAS, which Debian selects once PETSc's or hypre's packages
 * are installed) then wakes its pool for every large front, and the workers spin after each
 * call, which slows solves on a busy machine (doc/validation.md, "BLAS threads").
 *
 * So each factorisation and solve runs with ic_set_blas_threads' count (1 by default).
 * OpenBLAS built with pthreads (Debian's) has one process-wide count — its
 * openblas_set_num_threads_local changes that too — so the count is set when the first of
 * the library's threads enters UMFPACK and restored when the last one leaves, under one lock;
 * when the BLAS already runs that count (a program that chose it, as impcontact(1) does) the
 * lock is all it costs.  The controls are looked up once, in the library that defines the
 * dgemm_ UMFPACK calls (dladdr), so that a second BLAS in the process is not the one adjusted.
 */
#define _GNU_SOURCE 1 /* dladdr, RTLD_NOLOAD, RTLD_DEFAULT */
#include "config.h"

#include <dlfcn.h>
#include <stdatomic.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>

#include "impcontact.h"
#include "linalg/linsolve.h"

typedef int (*get_fn)(void);
typedef void (*set_fn)(int);

static struct {
  get_fn get;
  set_fn set;
  const char *name; /* "OpenBLAS", "MKL", "BLIS", "reference" or "unknown" */
  mtx_t lock;
  int lock_ok;
  int depth, saved; /* the library's threads inside UMFPACK; the count they found */
} blas;
static once_flag blas_once = ONCE_FLAG_INIT;
static atomic_int threads_per_solve = 1; /* 0: the BLAS's own setting */

/* dlsym's object pointer into the function pointer *out: POSIX's way, without ISO C's cast */
static void symbol_in(void *h, const char *name, void *out, size_t size) {
  void *p = dlsym(h, name);
  memset(out, 0, size);
  if (p) memcpy(out, &p, size);
}

static void blas_find(void) {
  blas.name = "unknown";
  blas.lock_ok = mtx_init(&blas.lock, mtx_plain) == thrd_success;
  void *dgemm = dlsym(RTLD_DEFAULT, "dgemm_");
  Dl_info info;
  void *h = NULL;
  if (dgemm && dladdr(dgemm, &info) && info.dli_fname) h = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
  if (!h) return;
  static const struct { const char *name, *get, *set; } kinds[] = {
      {"OpenBLAS", "openblas_get_num_threads", "openblas_set_num_threads"},
      {"MKL", "mkl_get_max_threads", "mkl_set_num_threads"},
      {"BLIS", "bli_thread_get_num_threads", "bli_thread_set_num_threads"},
  };
  for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
    get_fn g;
    set_fn s;
    symbol_in(h, kinds[k].get, &g, sizeof g);
    symbol_in(h, kinds[k].set, &s, sizeof s);
    if (g && s) {
      blas.name = kinds[k].name, blas.get = g, blas.set = s;
      break;
    }
  }
  /* Debian's reference BLAS, behind the alternatives' link: no threads */
  char *real = blas.get ? NULL : realpath(info.dli_fname, NULL);
  if (real && strstr(real, "/blas/libblas.so")) blas.name = "reference";
  free(real);
  dlclose(h); /* RTLD_NOLOAD took a reference to a library that stays loaded */
}

int ic_set_blas_threads(int n) {
  if (n < 0) return -1;
  return atomic_exchange(&threads_per_solve, n);
}

const char *ic_blas_name(int *threads) {
  call_once(&blas_once, blas_find);
  if (threads) *threads = blas.get ? blas.get() : 1;
  return blas.name;
}

int ic_blas_set_program_threads(int n) {
  call_once(&blas_once, blas_find);
  if (n < 1) return IC_EINVAL;
  if (!blas.set) return IC_EUNSUP;
  blas.set(n);
  return IC_OK;
}

int ic_blas_enter(void) {
  int n = atomic_load_explicit(&threads_per_solve, memory_order_relaxed);
  if (n == 0) return 0;
  call_once(&blas_once, blas_find);
  if (!blas.get || !blas.lock_ok) return 0;
  mtx_lock(&blas.lock);
  if (blas.depth++ == 0) {
    blas.saved = blas.get();
    if (blas.saved != n) blas.set(n);
  }
  mtx_unlock(&blas.lock);
  return 1;
}

void ic_blas_leave(int entered) {
  if (!entered) return;
  mtx_lock(&blas.lock);
  if (--blas.depth == 0 && blas.get() != blas.saved) blas.set(blas.saved);
  mtx_unlock(&blas.lock);
}
