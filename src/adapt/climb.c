/* src/adapt/climb.c — the ladder of a kind that solves its own levels (climb.h). */
#include "config.h"

#include "impcontact.h"
#include "adapt/climb.h"

int ic_climb_run(const ic_climb *c, void *ctx, size_t n, double tol, int stop_on_tol) {
  size_t k = 0;
  int st = IC_OK;
  for (;;) {
    if ((st = c->solve(ctx, n))) break;
    k++;
    double e = c->estimate(ctx, k);
    if (stop_on_tol && k >= c->min_levels && e <= tol) break;
    size_t next = c->next(ctx, n);
    if (!next) {
      st = stop_on_tol ? IC_ETOL : IC_OK;
      break;
    }
    n = next;
  }
  return st;
}
