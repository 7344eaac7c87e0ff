/* src/explicit/explicit_object.h — the ic_explicit object (explicit.c, compare.c, write.c). */
#ifndef IC_EXPLICIT_OBJECT_H
#define IC_EXPLICIT_OBJECT_H

#include <stddef.h>

#include "impcontact.h"
#include "result/result.h"

/* The quantities measured on each level, in report order. */
enum { XQ_A0 = 0, XQ_LEFT, XQ_RIGHT, XQ_SPOTS, XQ_FRACTION, XQ_MOMENT, XQ_PMAX, XQ_PPERIOD, XQ_N };

typedef struct {
  double v[XQ_N];
  /* each side (left, right): the least gap over the next period beyond the outermost spot
   * (the next crest out; NAN at amplitude 0 or past the window) and where it is */
  double gnext[2], xnext[2];
} xp_quantities;

/* One load of the load curve: the model's and the explicit a0, a_moment and peak pressures. */
enum { XC_P = 0, XC_A0_MODEL, XC_A0, XC_MOMENT_MODEL, XC_MOMENT, XC_PMAX_MODEL, XC_PPERIOD, XC_N };

struct ic_explicit {
  int status;
  char msg[1024];
  double Estar, P, a_H, L_ref, tol;
  int profiled;     /* undulations drawn (amplitude > 0 or a table); else Hertz's body */
  int corners;      /* the profile's crests are corners (the triangle) */
  double l, hmax;   /* the period and max h0 */
  size_t m, cpw;    /* points per period / cells per a_H (the plane boundary) */
  size_t n;         /* the finest grid: n cells from x0, width dx */
  double x0, dx;
  double *p, *cum;  /* its pressure and the cumulative integral (n + 1) */
  size_t nspots;
  double *spots;    /* 2 nspots: left, right */
  xp_quantities q[3]; /* levels n, n/2, n/4 */
  double est[XQ_N], order[XQ_N];
  double a0_extrapolated, approach, time_s;
  size_t iterations;
  /* ic_explicit_solve_with's options, and where the solve is (for the progress callback) */
  int threads;
  ic_explicit_progress_fn progress;
  void *pdata;
  ic_explicit_progress pg;
  double work_before, work_total, log_tol;
  /* ic_explicit_compare */
  int have_model, have_match;
  double model_a_moment, H_match, H_lo, H_hi;
  size_t ncurve;
  double *curve; /* ncurve rows of XC_N */
};

size_t ic_explicit_collect(const ic_explicit *e, ic_named *v, size_t cap);
const char *ic_explicit_quantity_name(int q);

#endif
