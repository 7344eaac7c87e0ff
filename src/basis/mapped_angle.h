/* src/basis/mapped_angle.h — the mapped angle th = g(t) = t - (a/2) sin 2t of the smooth punches'
 * bases, one map for the symmetric scheme (scheme/mapped.c) and the asymmetric contact
 * (asymmetric.c).  g maps [0, pi] onto itself, odd, g(pi - t) = pi - g(t), and crowds the
 * collocation toward the edges, g'(0) = g'(pi) = 1 - a, where the layer's edge layers are. */
#ifndef IC_MAPPED_ANGLE_H
#define IC_MAPPED_ANGLE_H

#include <math.h>

/* The map parameter, one for every scene: 0.995 resolves the edge layers of the stiffest
 * cells at K = 28 to 40, where 0.98 left an algebraic tail of 1e-11 (doc/validation.md,
 * "The mapped angle"); the tables of mapped_tables.c are made for it. */
#define IC_MAP_A 0.995

/* g for a parameter a (a = 0: the plain angle, g(t) = t), and for IC_MAP_A */
static inline double ic_map_g_with(double a, double t) { return t - 0.5 * a * sin(2.0 * t); }
static inline double ic_map_g(double t) { return ic_map_g_with(IC_MAP_A, t); }
static inline double ic_map_dg(double t) { return 1.0 - IC_MAP_A * cos(2.0 * t); }

/* t in [0, pi/2] with g(t) = th in [0, pi/2]: the cubic Hermite interpolant of the inverse
 * from mapped_tables.c (slopes 1/g'), then newton_steps Newton steps (one leaves 1.3e-15;
 * where the tables are not this map's, 60 from pi/2, down which g's convexity carries Newton
 * monotonically). */
double ic_map_inverse_half(double th, int newton_steps);
/* t in [0, pi] with g(t) = th in [0, pi], by the symmetry g(pi - t) = pi - g(t). */
double ic_map_inverse(double th, int newton_steps);
/* acos(s) for s in [-1, 1], well conditioned near +-1. */
double ic_map_acos(double s);
/* cot(x/2) from cos x and sin x, by whichever half-angle form is well conditioned: the
 * Cauchy correction's kernel. */
static inline double ic_cot_half(double c, double s) { return c >= 0 ? (1.0 + c) / s : s / (1.0 - c); }

#endif
