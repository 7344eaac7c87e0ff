/* src/adapt/ladder.h — the adaptive solve of one scheme (ladder.c): levels of growing n, each
 * solved once, until the a-posteriori error estimate meets solver.tol.
 *
 * Used by the pipeline (pipeline.c) and by the schemes' estimators, which the scheme
 * tables name (discretisation.h: ic_disc_type.estimate).
 */
#ifndef IC_LADDER_H
#define IC_LADDER_H

#include <stddef.h>

#include "result/result.h"

typedef struct ic_level_values {
  double lam, rho, pmax, smax;
} ic_level_values;

typedef struct {
  size_t n;
  ic_level_values v;
  double rcond;
} ic_level_record;

struct ic_ladder {
  ic_result *r;
  const ic_disc_type *t; /* the scheme it climbs */
  ic_level_record rec[24];
  size_t nrec;
  double rho_guess; /* warm start for the full problem: the last level's rho */
};

/* The values at resolution n, solved once; the level solved last stays in r->level.
 * keep: n must end up in r->level (re-solved if only cached). */
int ic_ladder_level(ic_ladder *ld, size_t n, ic_level_values *out, int keep);

/* The layer's alpha0 and beta0 at rho = a0/a_H (the full problem's follow a0; the
 * simplified problem's are the scene's): what a scheme's estimator may judge its regime by. */
void ic_ladder_layer(const ic_ladder *ld, double rho, double *alpha, double *beta);
/* The estimators of the scheme tables are declared in discretisation.h. */

/* Solve the plan's problem with scheme t: a fixed solver.n, or the automatic ladder.
 * Sets the result's values, estimates, n and level; the message on failure. */
int ic_ladder_run(ic_result *r, const ic_disc_type *t);

#endif
