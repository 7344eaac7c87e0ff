/* src/adapt/estimate.h — the pieces every error estimate of a ladder is made of: the rounding
 * floor of a dense system, the relative difference of two levels above it, and the factor an
 * observed order gives a pair's difference.  The ladder's estimators (ladder.c), the schemes'
 * own (scheme/mapped.c) and the other kinds' ladders (problem/) share them. */
#ifndef IC_ESTIMATE_H
#define IC_ESTIMATE_H

#include <stddef.h>

/* The relative rounding level of a quantity solved from a dense system of m unknowns
 * (assembly and LU): 1e-15 m.  No estimate falls below it. */
double ic_rounding_floor(size_t m);
/* |a - b| / |a|, not below ic_rounding_floor(m). */
double ic_rel_diff(double a, double b, size_t m);
/* The factor on a pair's difference d (the levels' resolution ratio r_n > 1) from the pair
 * before it, d_prev: where the differences fall at an observed order p, 2/(r_n^p - 1), not
 * below 1 (the finer level's error is d/(r_n^p - 1) if the order holds: a margin of 2); where
 * they do not fall (the first pair, or oscillating convergence), 2. */
double ic_observed_factor(double d, double d_prev, double r_n);

/* The relative error of the last of three values v0, v1, v2: its difference from v1, scaled
 * by the observed ratio of successive differences (the error of v2 about d2 / (ratio - 1) for
 * a rate that holds from level to level; 2 d2 + d1 while the ratio is below 1.5, not yet in
 * its rate), at least d2, not below floor. */
double ic_estimate_ratio3(double v0, double v1, double v2, double floor);

#endif
