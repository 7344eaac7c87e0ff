/* tests/tap.h — minimal TAP output for the C test programs. */
#ifndef IC_TAP_H
#define IC_TAP_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

static int tap_n = 0, tap_failed = 0;

static inline void tap_ok(int cond, const char *fmt, ...) {
  va_list ap;
  tap_n++;
  if (!cond) tap_failed++;
  printf("%s %d - ", cond ? "ok" : "not ok", tap_n);
  va_start(ap, fmt);
  vprintf(fmt, ap);
  va_end(ap);
  printf("\n");
  fflush(stdout);
}

/* |got - want| <= tol |want| (or <= tol when want == 0). */
static inline void tap_rel(double got, double want, double tol, const char *what) {
  double err = want != 0 ? fabs(got - want) / fabs(want) : fabs(got);
  tap_ok(err <= tol && isfinite(got), "%s: got %.15g want %.15g (rel err %.2e <= %.1e)", what, got,
         want, err, tol);
}

static inline int tap_done(void) {
  printf("1..%d\n", tap_n);
  return tap_failed ? 1 : 0;
}

#endif
