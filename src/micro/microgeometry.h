/* src/micro/microgeometry.h — boundary micro-geometry: cell averages and the
 * microgeometry parameters t, k of the two-parameter layer (paper Sec. 3, eq. 15).
 *
 * Conventions are those of doc/theory.md §1:
 *   profile sine      h0(x1) = A (1 - cos(2 pi x1 / l))          (peaks on x2 = 0, valleys at 2A)
 *   profile triangle  h0 = 0 at x1 = 0, rising linearly to 2A at l/2, back to 0 at l
 *   shape sine        h(x1)  = (l / 2 pi) sin(2 pi x1 / l),  h' = cos(2 pi x1 / l)
 *   shape sawtooth    h' = +1 on (-l/4, l/4), -1 on (l/4, 3l/4), mean-zero h
 *   decay linear      d(x2) = 1 - x2/H
 *   decay quadratic   d(x2) = (1 - x2/H)^2
 *   decay sinh        d(x2) = sinh(g (H - x2)) / sinh(g H)
 *
 *   a(x1)   = int_{h0(x1)}^{H} d(x2)^2  dx2
 *   a33(x1) = int_{h0(x1)}^{H} d'(x2)^2 dx2
 *   t = (mu/2) [ <a> - <a h'>^2 / <a h'^2> ],   k = (lambda + 2 mu) <a33>      (15)
 *   (t = mu <a> / 2 when <a h'^2> = 0)
 *
 * Nothing here prints or exits; errors come back as IC_* status codes with a
 * message in the caller's buffer.
 */
#ifndef IC_MICROGEOMETRY_H
#define IC_MICROGEOMETRY_H

#include <stddef.h>

typedef enum {
  MG_PROFILE_NONE = 0,
  MG_PROFILE_SINE,
  MG_PROFILE_TRIANGLE,
  MG_PROFILE_TABLE
} mg_profile_kind;

typedef enum { MG_SHAPE_SINE = 0, MG_SHAPE_SAWTOOTH, MG_SHAPE_TABLE } mg_shape_kind;

typedef enum { MG_DECAY_LINEAR = 0, MG_DECAY_QUADRATIC, MG_DECAY_SINH } mg_decay_kind;

/* Fewest points a table may have: 4 distinct samples per period (the least that resolves one
 * full wave with its slope) plus the closing point, which repeats the first shifted by l. */
#define MG_TABLE_MIN_POINTS 5

/* One period of tabulated samples (x increasing, any spacing). */
typedef struct {
  size_t n;
  double *x;
  double *y;
} mg_table;

typedef struct {
  mg_profile_kind profile;
  double amplitude;   /* A, m (sine, triangle) */
  double period;      /* l, m; for tables 0 means "take it from the table" */
  double H;           /* layer depth, m */
  mg_shape_kind shape;
  mg_decay_kind decay;
  double decay_gamma; /* g, 1/m, decay = sinh only */
  const mg_table *profile_table; /* profile = table: h0 samples */
  const mg_table *shape_table;   /* shape = table: h samples */
} mg_surface;

typedef struct {
  double a;     /* <a>      (m)   */
  double a_hp;  /* <a h'>   (m)   */
  double a_hp2; /* <a h'^2> (m)   */
  double a33;   /* <a33>    (1/m) */
} mg_averages;

/* Read a two-column table (x1, value; '#' comments; blank lines ignored).
 * On failure returns IC_EIO / IC_EINVAL with "path:line: what" in msg. */
int mg_table_read(const char *path, mg_table *out, char *msg, size_t msglen);
/* The same reader and rules without the period's closure (the last row need not repeat the
 * first): a punch's table, which need not be periodic nor symmetric. */
int mg_table_read_open(const char *path, mg_table *out, char *msg, size_t msglen);
void mg_table_free(mg_table *t);
/* A measured scan into one period of *out (new arrays): fold_period > 0 averages the scan's
 * whole periods of that length into one (evenly spaced, without the repeated end); detrend
 * removes its straight-line trend first (least squares when folding, else the line through the
 * first and last rows). */
int mg_table_condition(const mg_table *scan, double fold_period, int detrend, mg_table *out, char *msg,
                       size_t msglen);

/* Validate the surface description (A >= 0, l > 0, H > 2A (max h0 < H),
 * finite values, table periodic and increasing, enough points).  The message
 * names the offending key as "surface.KEY". */
int mg_surface_check(const mg_surface *s, char *msg, size_t msglen);

/* Cell averages by GSL quadrature (closed forms in x2, QAG/QAGP in x1 with the
 * kinks of the profile and shape as break points). */
int mg_averages_compute(const mg_surface *s, mg_averages *out, char *msg, size_t msglen);

/* Eq. (15). mu, lambda: Lame constants (Pa). */
int mg_parameters(const mg_averages *avg, double mu, double lambda, double *t, double *k,
                  char *msg, size_t msglen);

/* h0 at the n points x0 + (i + 1/2) dx (the cell centres of the explicit solver's grid), in
 * the coordinates of the profile: the analytic profiles have a crest (h0 = 0) at x = 0, a
 * table its own abscissae; *period (may be NULL) the period l, *hmax (may be NULL) max h0. */
int mg_profile_sample(const mg_surface *s, double x0, double dx, size_t n, double *h0,
                      double *period, double *hmax, char *msg, size_t msglen);

#endif
