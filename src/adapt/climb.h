/* src/adapt/climb.h — the ladder of a kind that solves its own levels (the asymmetric and the
 * complete contact; the centred kind's schemes climb ladder.c's, which their tables steer):
 * resolutions from the kind's sequence, each level solved once (from the one before, which the
 * kind keeps), the estimate after each, until it meets the tolerance or the sequence ends. */
#ifndef IC_CLIMB_H
#define IC_CLIMB_H

#include <stddef.h>

typedef struct {
  /* Solve the level of resolution n; 0 or the failure, which ends the climb. */
  int (*solve)(void *ctx, size_t n);
  /* After the k-th level (k = 1, 2, ...): the estimate the tolerance is held against
   * (INFINITY while the levels are too few for one). */
  double (*estimate)(void *ctx, size_t k);
  /* The resolution after n; 0 where the sequence ends (its ceiling, or a fixed n). */
  size_t (*next)(void *ctx, size_t n);
  size_t min_levels; /* levels before the tolerance may end the climb */
} ic_climb;

/* Climb from n.  With stop_on_tol: IC_OK where a level's estimate met tol (after min_levels),
 * IC_ETOL where the sequence ended first; without (a fixed n): IC_OK after the sequence.  A
 * level's failure is returned as it is. */
int ic_climb_run(const ic_climb *c, void *ctx, size_t n, double tol, int stop_on_tol);

#endif
