/* src/micro/microgeometry.c — cell averages of the boundary micro-geometry and the layer parameters t, k (eq. 15).
 *
 * What is computed (doc/theory.md §1, paper Sec. 3):
 *
 *   a(x1)   = int_{h0(x1)}^{H} d(x2)^2  dx2,     a33(x1) = int_{h0(x1)}^{H} d'(x2)^2 dx2
 *   <a>, <a h'>, <a h'^2>, <a33>                 (cell averages over one period l)
 *   t = (mu/2) [<a> - <a h'>^2 / <a h'^2>],      k = (lambda + 2 mu) <a33>      (15)
 *
 * How:
 *   - The x2-integrals are closed forms in the remaining depth D = H - h0(x1) for every decay
 *     (see decay_integrals); the sinh ones are written so that they neither overflow for large
 *     gamma H nor cancel for small gamma D.
 *   - The x1-averages are taken in the phase u = (x1 - X0)/l in [0, 1], so that <f> = int_0^1 f du
 *     and nothing depends on the size of l (the paper's point that t, k are independent of l).
 *     Smooth integrands go to gsl_integration_qag (61-point Gauss-Kronrod); integrands with kinks
 *     or jumps (triangle profile, sawtooth shape, spline knots of a table) go to
 *     gsl_integration_qagp with those points as break points, so that every subinterval carries a
 *     smooth (for tables: polynomial) integrand and the rule converges at its full order.
 *   - Tables are interpolated with GSL's periodic cubic spline, see table_prepare.
 *
 * Nothing here prints or exits; every failure is an IC_* status with a message in the caller's
 * buffer, and no output is written unless the whole computation succeeded.
 */
#define _POSIX_C_SOURCE 200809L /* strerror_r */

#include "micro/microgeometry.h"

#include "impcontact.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_spline.h>

#if !defined(__STDC_NO_THREADS__)
#include <threads.h>
#endif

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Accuracy requested from every x1-quadrature.  GSL's rules cannot certify less than about
 * 50 DBL_EPSILON relative to the integral of |f|, so 1e-13 is close to the floor for the
 * positive integrands. */
#define MG_EPSREL 1e-13

/* Relative agreement required between a table's span and surface.period (or the other table). */
#define MG_PERIOD_RTOL 1e-9

/* Closing point of a table: y_last must equal y_first within this, relative to max|y| ... */
#define MG_CLOSE_RTOL 1e-9
/* ... or within this absolutely (heights are metres; 1e-15 m is far below any roughness) ... */
#define MG_CLOSE_ATOL 1e-15
/* ... or within this fraction of the table's range: a measured closing row carries the
 * instrument's noise (doc/validation.md, "Measured tables"). */
#define MG_CLOSE_RANGE 1e-2
/* Samples evenly spaced within this fraction of their mean spacing are the FFT convention's
 * when the last row does not close the period: x0, x0 + dx, ..., x0 + (n-1) dx over [x0, x0 + n dx). */
#define MG_EVEN_RTOL 1e-6

/* ------------------------------------------------------------------ messages, GSL setup */

static int mg_fail(char *msg, size_t msglen, int status, const char *fmt, ...) {
  if (msg && msglen > 0) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, msglen, fmt, ap);
    va_end(ap);
  }
  return status;
}

static void mg_clear(char *msg, size_t msglen) {
  if (msg && msglen > 0)
    msg[0] = '\0';
}

/* GSL's default error handler aborts the process; a library must not do that, and every GSL
 * return code below is checked and translated instead.  The handler is one process-global
 * pointer, so there is no per-call or per-thread way to switch it; saving and restoring it
 * around each call would race with other threads just the same.  Turning it off once, before
 * the first GSL call this module makes, is the least surprising choice: it only ever changes
 * "abort" into "return the code", which is what a careful caller of GSL wants anyway. */
static void mg_gsl_init_once(void) { gsl_set_error_handler_off(); }

#if !defined(__STDC_NO_THREADS__)
static once_flag mg_gsl_once = ONCE_FLAG_INIT;
static void mg_gsl_init(void) { call_once(&mg_gsl_once, mg_gsl_init_once); }
#else
/* Without C11 threads: the call is idempotent (it stores the same null pointer each time). */
static void mg_gsl_init(void) { mg_gsl_init_once(); }
#endif

static int mg_status_from_gsl(int gsl_status) {
  switch (gsl_status) {
  case GSL_SUCCESS:
    return IC_OK;
  case GSL_ENOMEM:
    return IC_ENOMEM;
  case GSL_EINVAL:
  case GSL_EDOM:
  case GSL_EBADTOL:
  case GSL_EBADLEN:
    return IC_EINVAL;
  case GSL_EOVRFLW:
    return IC_ENONFINITE;
  default: /* GSL_EMAXITER, GSL_EROUND, GSL_ESING, GSL_EDIVERGE, GSL_ETOL, ... */
    return IC_ETOL;
  }
}

/* --------------------------------------------------------------------------- tables */

static int mg_is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

static char *mg_skip_space(char *p) {
  while (*p && mg_is_space(*p))
    p++;
  return p;
}

/* One number of a table row; 0 on success, else the message is written.  strtod follows
 * LC_NUMERIC; a program that never calls setlocale (the usual case) reads '.' decimals. */
static int mg_parse_number(char **pp, double *v, const char *path, size_t line,
                           const char *what, char *msg, size_t msglen) {
  char *p = mg_skip_space(*pp), *end;
  if (*p == '\0')
    return mg_fail(msg, msglen, IC_EINVAL, "%s:%zu: missing %s (two columns expected: x1 value, in metres)",
                   path, line, what);
  size_t tok = strcspn(p, " \t\r\n\v\f,");
  int show = (int)(tok > 32 ? 32 : tok);
  errno = 0;
  *v = strtod(p, &end);
  if (end == p || (*end != '\0' && !mg_is_space(*end) && *end != ','))
    return mg_fail(msg, msglen, IC_EINVAL, "%s:%zu: %s is not a number (metres expected): '%.*s'%s", path, line,
                   what, show, p,
                   end != p ? " (columns must be separated by blanks, tabs or a comma)" : "");
  if (!isfinite(*v) || (errno == ERANGE && fabs(*v) == HUGE_VAL))
    return mg_fail(msg, msglen, IC_EINVAL, "%s:%zu: %s '%.*s' is not a finite number", path,
                   line, what, show, p);
  *pp = end;
  return IC_OK;
}

static int mg_push(mg_table *t, size_t *cap, double x, double y) {
  if (t->n == *cap) {
    size_t nc = *cap ? 2 * *cap : 64;
    double *nx = realloc(t->x, nc * sizeof *nx);
    if (!nx)
      return IC_ENOMEM;
    t->x = nx;
    double *ny = realloc(t->y, nc * sizeof *ny);
    if (!ny)
      return IC_ENOMEM;
    t->y = ny;
    *cap = nc;
  }
  t->x[t->n] = x;
  t->y[t->n] = y;
  t->n++;
  return IC_OK;
}

/* The closure of a table whose period is not known: max|y| relative, or absolute */
static double mg_close_tol_strict(const double *y, size_t n) {
  double m = 0.0;
  for (size_t i = 0; i < n; i++)
    m = fmax(m, fabs(y[i]));
  return fmax(MG_CLOSE_RTOL * m, MG_CLOSE_ATOL);
}

/* The closure of a table whose period is known: that, or MG_CLOSE_RANGE of the range */
static double mg_close_tol(const double *y, size_t n) {
  double lo = n ? y[0] : 0.0, hi = lo;
  for (size_t i = 0; i < n; i++)
    lo = fmin(lo, y[i]), hi = fmax(hi, y[i]);
  return fmax(mg_close_tol_strict(y, n), MG_CLOSE_RANGE * (hi - lo));
}

static int mg_rel_differ(double a, double b, double rtol) {
  return !(fabs(a - b) <= rtol * fmax(fabs(a), fabs(b)));
}

/* The samples' spacing when they are evenly spaced (MG_EVEN_RTOL), else 0. */
static double mg_even_spacing(const mg_table *t) {
  if (t->n < 2)
    return 0.0;
  double dx = (t->x[t->n - 1] - t->x[0]) / (double)(t->n - 1);
  for (size_t i = 1; i < t->n; i++)
    if (fabs(t->x[i] - t->x[i - 1] - dx) > MG_EVEN_RTOL * dx)
      return 0.0;
  return dx;
}

/* Longest table line accepted, newline excluded (the scene parser's limit too).  A row is two
 * numbers and perhaps a comment; anything longer is a wrong file (binary data, /dev/zero), and
 * reading it whole would take memory without bound. */
#define MG_LINE_MAX 4096

/* Read one line into buf[MG_LINE_MAX] without its newline.  Returns its length, or -1 at end
 * of file (or on a read error: see ferror), -2 when it is longer than MG_LINE_MAX - 1 bytes
 * (reading stops there), -3 when it holds a NUL byte. */
static long mg_read_line(FILE *f, char *buf) {
  size_t n = 0;
  int c, nul = 0;
  while ((c = getc(f)) != EOF && c != '\n') {
    if (n + 1 >= MG_LINE_MAX)
      return -2;
    nul |= c == '\0';
    buf[n++] = (char)c;
  }
  buf[n] = '\0';
  if (c == EOF && n == 0)
    return -1;
  return nul ? -3 : (long)n;
}

/* For a length that is off by a power of ten from what it should be (ratio = given /
 * expected): " (in micrometres? multiply by 1e-6)" and the like, else "". Tables are in
 * metres, and a table copied from a profilometer is usually in micrometres. */
static const char *mg_scale_hint(double ratio) {
  static const struct {
    double f;
    const char *text;
  } h[] = {{1e6, "; the table looks like micrometres: multiply its values by 1e-6?"},
           {1e3, "; the table looks like millimetres: multiply its values by 1e-3?"},
           {1e9, "; the table looks like nanometres: multiply its values by 1e-9?"}};
  for (size_t i = 0; i < sizeof h / sizeof *h; i++)
    if (ratio > h[i].f / 3.0 && ratio < h[i].f * 3.0)
      return h[i].text;
  return "";
}

/* A profile maximum above H: the scale (micrometres first, the usual unit of a
 * profilometer) that would put it between 1e-4 H and H. */
static const char *mg_depth_hint(double hmax, double H) {
  static const double f[] = {1e-6, 1e-3, 1e-9};
  for (size_t i = 0; i < sizeof f / sizeof *f; i++)
    if (hmax * f[i] < H && hmax * f[i] > 1e-4 * H)
      return mg_scale_hint(1.0 / f[i]);
  return "";
}

/* mg_table_read's place in its file: the line, and where the rows began and ended. */
typedef struct {
  const char *path;
  size_t cap, lineno, first_line, last_line, header_line;
} mg_table_reader;

/* One line of a table: blank, comment, one header before the data, or a row
 * "x1 value" (or "x1,value") appended to out. */
static int mg_table_row(mg_table_reader *rd, char *line, mg_table *out, char *msg, size_t msglen) {
  const char *path = rd->path;
  size_t lineno = rd->lineno;
  int st;
  char *hash = strchr(line, '#');
  if (hash)
    *hash = '\0';
  char *p = mg_skip_space(line);
  if (*p == '\0')
    return IC_OK;
  double x, y;
  /* A first line that does not start with a number is a header ("x,h" or "x1 h0"), as
   * spreadsheets and CSV writers put one; only one, and only before the data. */
  if (out->n == 0 && !rd->header_line) {
    char *e;
    (void)strtod(p, &e);
    if (e == p) {
      rd->header_line = lineno;
      return IC_OK;
    }
  }
  if ((st = mg_parse_number(&p, &x, path, lineno, "x1", msg, msglen)) != IC_OK)
    return st;
  p = mg_skip_space(p);
  if (*p == ',') /* CSV: the comma is the separator, blanks around it are allowed */
    p++;
  if ((st = mg_parse_number(&p, &y, path, lineno, "value", msg, msglen)) != IC_OK)
    return st;
  p = mg_skip_space(p);
  if (*p != '\0')
    return mg_fail(msg, msglen, IC_EINVAL,
                   "%s:%zu: unexpected text after the two columns (x1 value): '%.*s'", path,
                   lineno, (int)strcspn(p, "\r\n"), p);
  if (out->n > 0 && !(x > out->x[out->n - 1]))
    return mg_fail(msg, msglen, IC_EINVAL,
                   "%s:%zu: x1 = %.17g does not increase (line %zu has x1 = %.17g); x1 must "
                   "increase strictly",
                   path, lineno, x, rd->last_line, out->x[out->n - 1]);
  if (out->n == 0)
    rd->first_line = lineno;
  rd->last_line = lineno;
  if (mg_push(out, &rd->cap, x, y) != IC_OK)
    return mg_fail(msg, msglen, IC_ENOMEM, "%s:%zu: out of memory", path, lineno);
  return IC_OK;
}

/* The whole table read: enough rows, and one period: a last row that closes it (within
 * MG_CLOSE_RANGE of the range), or evenly spaced samples, which may also be one period without
 * the repeated end (what profilometers and FFT scripts write; mg_tab_prepare decides by
 * surface.period). */
static int mg_table_check(const mg_table_reader *rd, const mg_table *out, char *msg, size_t msglen) {
  double dx = mg_even_spacing(out);
  if (out->n < MG_TABLE_MIN_POINTS - (dx > 0))
    return mg_fail(msg, msglen, IC_EINVAL,
                   "%s:%zu: %zu data rows, need at least %d (one period: at least %d samples, and a "
                   "last row repeating the first, shifted by the period, unless they are evenly spaced)",
                   rd->path, rd->lineno, out->n, MG_TABLE_MIN_POINTS, MG_TABLE_MIN_POINTS - 1);
  double tol = mg_close_tol(out->y, out->n);
  double y0 = out->y[0], yl = out->y[out->n - 1];
  /* evenly spaced: whether the end repeats is for surface.period to say (mg_tab_prepare) */
  if (fabs(yl - y0) <= tol || dx > 0)
    return IC_OK;
  return mg_fail(msg, msglen, IC_EINVAL,
                 "%s:%zu: value %.17g differs from the first row's %.17g (line %zu) by more than 1 %% of "
                 "the table's range: the table must cover exactly one period, its last row the first "
                 "shifted by the period (or, evenly spaced, one period without its repeated end)",
                 rd->path, rd->last_line, yl, y0, rd->first_line);
}

/* periodic: the surface's tables (one period, closed); else a punch's (any ends). */
static int mg_table_read_any(const char *path, mg_table *out, char *msg, size_t msglen, int periodic) {
  if (!out)
    return mg_fail(msg, msglen, IC_EINVAL, "mg_table_read: no output table");
  out->n = 0;
  out->x = out->y = NULL;
  if (!path)
    return mg_fail(msg, msglen, IC_EINVAL, "mg_table_read: no path");

  FILE *f = fopen(path, "r");
  if (!f) {
    char buf[128] = "unknown error";
    int e = errno;
    strerror_r(e, buf, sizeof buf); /* XSI variant under _POSIX_C_SOURCE: thread-safe */
    return mg_fail(msg, msglen, IC_EIO, "%s: cannot open: %s", path, buf);
  }

  char line[MG_LINE_MAX];
  mg_table_reader rd = {.path = path};
  int st = IC_OK;
  for (;;) {
    errno = 0;
    long got = mg_read_line(f, line);
    if (got == -1)
      break;
    rd.lineno++;
    if (got == -2) {
      st = mg_fail(msg, msglen, IC_EINVAL, "%s:%zu: line longer than %d characters (not a table?)",
                   path, rd.lineno, MG_LINE_MAX - 1);
      break;
    }
    if (got == -3) {
      st = mg_fail(msg, msglen, IC_EINVAL, "%s:%zu: binary data (NUL byte) in a table file", path,
                   rd.lineno);
      break;
    }
    if ((st = mg_table_row(&rd, line, out, msg, msglen)) != IC_OK)
      break;
  }
  if (st == IC_OK) {
    int e = errno; /* set by the failing read, if it was not plain end of file */
    if (ferror(f)) {
      char buf[128] = "read error";
      strerror_r(e ? e : EIO, buf, sizeof buf);
      st = mg_fail(msg, msglen, IC_EIO, "%s:%zu: read error: %s", path, rd.lineno + 1, buf);
    } else {
      st = periodic ? mg_table_check(&rd, out, msg, msglen)
           : out->n < MG_TABLE_MIN_POINTS
               ? mg_fail(msg, msglen, IC_EINVAL, "%s:%zu: %zu data rows, need at least %d", path, rd.lineno,
                         out->n, MG_TABLE_MIN_POINTS)
               : IC_OK;
    }
  }
  fclose(f);
  if (st != IC_OK)
    mg_table_free(out);
  else
    mg_clear(msg, msglen);
  return st;
}

int mg_table_read(const char *path, mg_table *out, char *msg, size_t msglen) {
  return mg_table_read_any(path, out, msg, msglen, 1);
}

int mg_table_read_open(const char *path, mg_table *out, char *msg, size_t msglen) {
  return mg_table_read_any(path, out, msg, msglen, 0);
}

/* A measured scan made into one period (doc/validation.md, "Measured tables").  Folding: the
 * scan's whole periods (the tail beyond the last one dropped) are resampled at one phase grid
 * of about the scan's own spacing by GSL's cubic spline and averaged, which also averages
 * their noise; the result is evenly spaced without the repeated end, which surface.period
 * closes.  Detrending removes a tilt of the specimen: the least-squares line of the whole
 * periods when folding (a periodic part biases its slope by O(1/periods^2)), else the line
 * through the first and last rows (which then close exactly). */
/* A scan interpolated by GSL's cubic spline (its natural ends), for folding. */
typedef struct {
  const double *x, *y;
  size_t n;
  gsl_interp *ip;
  gsl_interp_accel *acc;
} mg_scan;

/* The trend's slope from the means of the scan's whole periods, on which the periodic part has
 * no say (one period: the line through its ends). */
static int mg_scan_slope(const mg_scan *S, size_t periods, double l, double *c1) {
  double x0 = S->x[0], xl = S->x[S->n - 1], c0, c00, c01, c11, ss;
  *c1 = 0.0;
  if (periods < 2) {
    double ya = 0.0, yb = 0.0;
    int gs = gsl_interp_eval_e(S->ip, S->x, S->y, x0, S->acc, &ya);
    if (gs == GSL_SUCCESS)
      gs = gsl_interp_eval_e(S->ip, S->x, S->y, fmin(x0 + l, xl), S->acc, &yb);
    *c1 = (yb - ya) / l;
    return gs;
  }
  double *xm = malloc(2 * periods * sizeof *xm), *ym = xm ? xm + periods : NULL;
  int gs = xm ? GSL_SUCCESS : GSL_ENOMEM;
  for (size_t k = 0; k < periods && gs == GSL_SUCCESS; k++) {
    double a = x0 + (double)k * l, b = fmin(a + l, xl), v = 0.0;
    gs = gsl_interp_eval_integ_e(S->ip, S->x, S->y, a, b, S->acc, &v);
    xm[k] = 0.5 * (a + b), ym[k] = v / (b - a);
  }
  if (gs == GSL_SUCCESS)
    gsl_fit_linear(xm, 1, ym, 1, periods, &c0, c1, &c00, &c01, &c11, &ss);
  free(xm);
  return gs;
}

/* The folded period's M samples into out (trend c1 removed), and *jump: how far the periods'
 * next starts (j = M) land from its first value, against *range, its peak-to-valley. */
static int mg_scan_fold(const mg_scan *S, size_t periods, size_t M, double l, double c1, mg_table *out,
                        double *jump, double *range) {
  double x0 = S->x[0], xl = S->x[S->n - 1], h = l / (double)M, lo = INFINITY, hi = -INFINITY;
  int gs = GSL_SUCCESS;
  for (size_t j = 0; j <= M && gs == GSL_SUCCESS; j++) {
    double sum = 0.0, v = 0.0;
    for (size_t k = 0; k < periods && gs == GSL_SUCCESS; k++) {
      double xx = fmin(x0 + (double)k * l + (double)j * h, xl);
      gs = gsl_interp_eval_e(S->ip, S->x, S->y, xx, S->acc, &v);
      sum += v - c1 * (xx - x0);
    }
    if (j == M) {
      *jump = sum / (double)periods - out->y[0];
      break;
    }
    out->x[j] = x0 + (double)j * h;
    out->y[j] = sum / (double)periods;
    lo = fmin(lo, out->y[j]), hi = fmax(hi, out->y[j]);
  }
  *range = hi - lo;
  return gs;
}

/* Fold the scan (values y) into periods of l: M samples per period (about the scan's own
 * spacing), the whole periods averaged. */
static int mg_fold(const mg_table *scan, const double *y, double l, int detrend, mg_table *out, char *msg,
                   size_t msglen) {
  size_t n = scan->n;
  double span = scan->x[n - 1] - scan->x[0];
  size_t periods = (size_t)floor(span / l * (1.0 + MG_PERIOD_RTOL));
  size_t M = (size_t)lround(l / (span / (double)(n - 1)));
  if (periods < 1)
    return mg_fail(msg, msglen, IC_EINVAL,
                   "the scan spans %.10g m, less than one surface.period (%.10g m): nothing to fold", span, l);
  if (M < MG_TABLE_MIN_POINTS - 1)
    return mg_fail(msg, msglen, IC_EINVAL, "the scan's spacing gives %zu samples per surface.period, need at least %d",
                   M, MG_TABLE_MIN_POINTS - 1);
  out->x = malloc(M * sizeof *out->x);
  out->y = malloc(M * sizeof *out->y);
  out->n = M;
  mg_scan S = {scan->x, y, n, gsl_interp_alloc(n >= 3 ? gsl_interp_cspline : gsl_interp_linear, n),
               gsl_interp_accel_alloc()};
  int gs = out->x && out->y && S.ip && S.acc ? gsl_interp_init(S.ip, scan->x, y, n) : GSL_ENOMEM;
  double c1 = 0.0, jump = 0.0, range = 0.0;
  if (gs == GSL_SUCCESS && detrend)
    gs = mg_scan_slope(&S, periods, l, &c1);
  if (gs == GSL_SUCCESS)
    gs = mg_scan_fold(&S, periods, M, l, c1, out, &jump, &range);
  gsl_interp_free(S.ip);
  gsl_interp_accel_free(S.acc);
  if (gs != GSL_SUCCESS)
    return mg_fail(msg, msglen, mg_status_from_gsl(gs), "folding the scan failed: gsl: %s", gsl_strerror(gs));
  if (!(fabs(jump) <= fmax(MG_CLOSE_RANGE * range, MG_CLOSE_ATOL)))
    return mg_fail(msg, msglen, IC_EINVAL,
                   "the scan folded into periods of %.10g m does not close: its periods end %.3g m from "
                   "where they start, more than 1 %% of the range (a tilted specimen: surface.detrend = "
                   "yes; else surface.period is not the scan's period)",
                   l, jump);
  return IC_OK;
}

int mg_table_condition(const mg_table *scan, double fold_period, int detrend, mg_table *out, char *msg,
                       size_t msglen) {
  memset(out, 0, sizeof *out);
  size_t n = scan->n;
  double *y = malloc(n * sizeof *y);
  if (!y)
    return mg_fail(msg, msglen, IC_ENOMEM, "out of memory");
  memcpy(y, scan->y, n * sizeof *y);
  int st;
  if (fold_period > 0.0)
    st = mg_fold(scan, y, fold_period, detrend, out, msg, msglen);
  else {
    if (detrend) { /* one period: the line through its first and last rows */
      double x0 = scan->x[0], c1 = (y[n - 1] - y[0]) / (scan->x[n - 1] - x0);
      for (size_t i = 0; i < n; i++)
        y[i] -= c1 * (scan->x[i] - x0);
      y[n - 1] = y[0]; /* exactly, whatever the rounding */
    }
    out->x = malloc(n * sizeof *out->x);
    out->n = n;
    out->y = y, y = NULL;
    st = out->x ? IC_OK : mg_fail(msg, msglen, IC_ENOMEM, "out of memory");
    if (!st)
      memcpy(out->x, scan->x, n * sizeof *out->x);
  }
  free(y);
  if (st)
    mg_table_free(out);
  return st;
}

void mg_table_free(mg_table *t) {
  if (!t)
    return;
  free(t->x);
  free(t->y);
  t->x = t->y = NULL;
  t->n = 0;
}

/* A table made ready for evaluation: validated, closed exactly, splined. */
typedef struct {
  gsl_spline *sp;
  gsl_interp_accel *acc; /* per call, so distinct calls never share mutable state */
  double x0, span;       /* first abscissa and x_last - x_first (= one period) */
  double offset;         /* phase of this table's x0 relative to the integration origin X0 */
  size_t n;
} mg_tab;

static void mg_tab_free(mg_tab *t) {
  if (t->acc)
    gsl_interp_accel_free(t->acc);
  if (t->sp)
    gsl_spline_free(t->sp);
  t->acc = NULL;
  t->sp = NULL;
}

/* Validate table T (key names it in messages) and build its periodic spline.
 *
 * Why the periodic cubic spline (gsl_interp_cspline_periodic): the data are samples of a smooth
 * periodic surface, and h' of a shape table enters <a h'> and <a h'^2> directly, so the
 * interpolant must have a continuous derivative across the knots and across the period seam;
 * the periodic spline is C2 everywhere including the seam and converges at fourth order for
 * smooth data (third for h').  A natural or not-a-knot spline would put a kink at the seam;
 * Steffen's monotone interpolant (the usual choice for rough data) has no periodic variant in
 * GSL and flattens extrema, which biases exactly the peaks that carry the contact.
 *
 * Rules: at least MG_TABLE_MIN_POINTS points (4 distinct samples per period, the least that
 * resolves one full wave with its slope, plus the closing point), finite values, x strictly
 * increasing, and the last point the first shifted by one period (y_last == y_first within
 * MG_CLOSE_RTOL max|y| or MG_CLOSE_ATOL).  GSL requires y_last == y_first exactly for a periodic
 * spline, so the copy is closed with y_first.
 *
 * A shape table must have <h> = 0 (paper's assumption (iii)).  Instead of rejecting a table
 * whose mean is not zero, its mean (the spline's integral over the period) is subtracted: only
 * h' enters eq. (15), and h' does not see a constant, so this merely makes the stored h match
 * the convention. */
/* A table's points: finite, x1 strictly increasing. */
static int mg_tab_points(const mg_table *t, const char *key, char *msg, size_t msglen) {
  if (!t->x || !t->y)
    return mg_fail(msg, msglen, IC_EINVAL, "%s: table has no data arrays", key);
  for (size_t i = 0; i < t->n; i++) {
    if (!isfinite(t->x[i]) || !isfinite(t->y[i]))
      return mg_fail(msg, msglen, IC_EINVAL,
                     "%s: point %zu (x1 = %g, value = %g) is not finite; finite numbers expected",
                     key, i + 1, t->x[i], t->y[i]);
    if (i > 0 && !(t->x[i] > t->x[i - 1]))
      return mg_fail(msg, msglen, IC_EINVAL,
                     "%s: x1 must increase strictly, but point %zu (x1 = %.17g) follows x1 = "
                     "%.17g",
                     key, i + 1, t->x[i], t->x[i - 1]);
  }
  return IC_OK;
}

static int mg_tab_prepare(const mg_table *t, const char *key, int is_shape, double period, mg_tab *out,
                          char *msg, size_t msglen) {
  memset(out, 0, sizeof *out);
  if (!t)
    return mg_fail(msg, msglen, IC_EINVAL, "%s: no table given (%s = table needs one)", key,
                   is_shape ? "surface.shape" : "surface.profile");
  if (t->n < MG_TABLE_MIN_POINTS)
    return mg_fail(msg, msglen, IC_EINVAL,
                   "%s: %zu points, need at least %d (at least %d samples per period and a last "
                   "point repeating the first, shifted by the period)",
                   key, t->n, MG_TABLE_MIN_POINTS, MG_TABLE_MIN_POINTS - 1);
  int st = mg_tab_points(t, key, msg, msglen);
  if (st)
    return st;
  /* evenly spaced samples over [x0, x0 + n dx) = one surface.period: the FFT convention,
   * closed by the first sample shifted by the period */
  double dx = mg_even_spacing(t);
  int open = period > 0.0 && dx > 0.0 && !mg_rel_differ(t->x[t->n - 1] - t->x[0] + dx, period, MG_PERIOD_RTOL);
  /* evenly spaced without surface.period: a last sample near the first may be the FFT
   * convention's, so only a tight closure says the table is closed */
  double tol = dx > 0.0 && !(period > 0.0) ? mg_close_tol_strict(t->y, t->n) : mg_close_tol(t->y, t->n);
  if (!open && !(fabs(t->y[t->n - 1] - t->y[0]) <= tol))
    return mg_fail(msg, msglen, IC_EINVAL,
                   "%s: last value %.17g differs from the first %.17g by more than 1 %% of the table's "
                   "range: the table must cover exactly one period, its last point the first shifted by "
                   "the period%s",
                   key, t->y[t->n - 1], t->y[0],
                   dx > 0.0 ? "; evenly spaced samples without the repeated end need surface.period = n dx, "
                              "and a closing row off by instrument noise needs surface.period too" : "");

  size_t n = t->n + (size_t)open;
  double *y = malloc(n * sizeof *y), *x = malloc(n * sizeof *x);
  if (!y || !x) {
    free(y), free(x);
    return mg_fail(msg, msglen, IC_ENOMEM, "%s: out of memory", key);
  }
  memcpy(y, t->y, t->n * sizeof *y);
  memcpy(x, t->x, t->n * sizeof *x);
  if (open)
    x[n - 1] = t->x[t->n - 1] + dx;
  y[n - 1] = y[0];

  out->n = n;
  out->x0 = x[0];
  out->span = x[n - 1] - x[0];
  out->sp = gsl_spline_alloc(gsl_interp_cspline_periodic, n);
  out->acc = gsl_interp_accel_alloc();
  if (!out->sp || !out->acc) {
    free(y), free(x);
    mg_tab_free(out);
    return mg_fail(msg, msglen, IC_ENOMEM, "%s: out of memory for the spline", key);
  }
  int gs = gsl_spline_init(out->sp, x, y, n); /* GSL keeps its own copy of x and y */
  if (gs == GSL_SUCCESS && is_shape) {
    double integ = 0.0;
    gs = gsl_spline_eval_integ_e(out->sp, x[0], x[n - 1], out->acc, &integ);
    if (gs == GSL_SUCCESS) {
      double mean = integ / out->span;
      for (size_t i = 0; i < n; i++)
        y[i] -= mean;
      y[n - 1] = y[0];
      gs = gsl_spline_init(out->sp, x, y, n);
    }
  }
  free(y), free(x);
  if (gs != GSL_SUCCESS) {
    mg_tab_free(out);
    return mg_fail(msg, msglen, mg_status_from_gsl(gs), "%s: periodic spline failed: gsl: %s",
                   key, gsl_strerror(gs));
  }
  return IC_OK;
}

/* Abscissa of table T at integration phase u (x1 = X0 + u l).  Each table is evaluated on its
 * own span, so a table whose span differs from surface.period by the allowed 1e-9 is still used
 * over exactly its own period. */
static double mg_tab_x(const mg_tab *t, double u) {
  double phi = t->offset + u;
  phi -= floor(phi);
  double x = t->x0 + phi * t->span;
  double xl = t->sp->x[t->n - 1];
  return x > xl ? xl : (x < t->x0 ? t->x0 : x);
}

/* Largest value of the spline: on each segment it is the cubic Hermite polynomial of the knot
 * values and slopes, whose interior extrema are the roots of a quadratic. */
static int mg_tab_max(const mg_tab *t, double *max) {
  const double *x = t->sp->x, *y = t->sp->y;
  double m = y[0];
  for (size_t i = 0; i + 1 < t->n; i++) {
    double h = x[i + 1] - x[i], d0, d1;
    int gs = gsl_spline_eval_deriv_e(t->sp, x[i], t->acc, &d0);
    if (gs == GSL_SUCCESS)
      gs = gsl_spline_eval_deriv_e(t->sp, x[i + 1], t->acc, &d1);
    if (gs != GSL_SUCCESS)
      return gs;
    if (y[i + 1] > m)
      m = y[i + 1];
    /* p(s) = y0 + m0 s + c2 s^2 + c3 s^3, s in [0,1], m0 = h d0, m1 = h d1 */
    double m0 = h * d0, m1 = h * d1;
    double c2 = 3.0 * (y[i + 1] - y[i]) - 2.0 * m0 - m1;
    double c3 = 2.0 * (y[i] - y[i + 1]) + m0 + m1;
    /* p'(s) = m0 + 2 c2 s + 3 c3 s^2 = 0 */
    double qa = 3.0 * c3, qb = 2.0 * c2, qc = m0, roots[2];
    int nr = 0;
    if (qa == 0.0) {
      if (qb != 0.0)
        roots[nr++] = -qc / qb;
    } else {
      double disc = qb * qb - 4.0 * qa * qc;
      if (disc >= 0.0) {
        double q = -0.5 * (qb + copysign(sqrt(disc), qb));
        roots[nr++] = q / qa;
        if (q != 0.0)
          roots[nr++] = qc / q;
      }
    }
    for (int r = 0; r < nr; r++) {
      double s = roots[r];
      if (s > 0.0 && s < 1.0) {
        double v;
        gs = gsl_spline_eval_e(t->sp, x[i] + s * h, t->acc, &v);
        if (gs != GSL_SUCCESS)
          return gs;
        if (v > m)
          m = v;
      }
    }
  }
  *max = m;
  return GSL_SUCCESS;
}

/* ---------------------------------------------------------------- surface geometry */

typedef struct {
  mg_profile_kind profile;
  mg_shape_kind shape;
  mg_decay_kind decay;
  double A, H, g;
  double l;      /* the period */
  double phase0; /* X0 / l: phase of the integration origin for the analytic functions */
  double hmax;   /* max of h0 over the period */
  int has_prof, has_shape;
  mg_tab prof, shp;
} mg_geom;

static void mg_geom_free(mg_geom *G) {
  if (G->has_prof)
    mg_tab_free(&G->prof);
  if (G->has_shape)
    mg_tab_free(&G->shp);
  G->has_prof = G->has_shape = 0;
}

/* The kinds of S and the scalars the chosen kinds use, into G. */
static int mg_geom_scalars(const mg_surface *s, mg_geom *G, char *msg, size_t msglen) {
  memset(G, 0, sizeof *G);
  if (!s)
    return mg_fail(msg, msglen, IC_EINVAL, "surface: no surface description given");
  if (s->profile != MG_PROFILE_NONE && s->profile != MG_PROFILE_SINE &&
      s->profile != MG_PROFILE_TRIANGLE && s->profile != MG_PROFILE_TABLE)
    return mg_fail(msg, msglen, IC_EINVAL,
                   "surface.profile: unknown kind %d (none, sine, triangle or table expected)",
                   (int)s->profile);
  if (s->shape != MG_SHAPE_SINE && s->shape != MG_SHAPE_SAWTOOTH && s->shape != MG_SHAPE_TABLE)
    return mg_fail(msg, msglen, IC_EINVAL,
                   "surface.shape: unknown kind %d (sine, sawtooth or table expected)",
                   (int)s->shape);
  if (s->decay != MG_DECAY_LINEAR && s->decay != MG_DECAY_QUADRATIC && s->decay != MG_DECAY_SINH)
    return mg_fail(msg, msglen, IC_EINVAL,
                   "surface.decay: unknown kind %d (linear, quadratic or sinh expected)",
                   (int)s->decay);
  G->profile = s->profile;
  G->shape = s->shape;
  G->decay = s->decay;

  if (!isfinite(s->H) || !(s->H > 0.0))
    return mg_fail(msg, msglen, IC_EINVAL, "surface.H = %g: layer depth must be finite and > 0 (m)",
                   s->H);
  G->H = s->H;

  int analytic = s->profile == MG_PROFILE_SINE || s->profile == MG_PROFILE_TRIANGLE;
  if (analytic) {
    if (!isfinite(s->amplitude) || !(s->amplitude >= 0.0))
      return mg_fail(msg, msglen, IC_EINVAL,
                     "surface.amplitude = %g: profile amplitude A must be finite and >= 0 (m)",
                     s->amplitude);
    G->A = s->amplitude;
  }
  if (!isfinite(s->period) || s->period < 0.0 || (analytic && !(s->period > 0.0)))
    return mg_fail(msg, msglen, IC_EINVAL,
                   "surface.period = %g: period l must be finite and > 0 (m)%s", s->period,
                   analytic ? "" : "; 0 takes it from the table");
  if (s->decay == MG_DECAY_SINH) {
    if (!isfinite(s->decay_gamma) || !(s->decay_gamma > 0.0))
      return mg_fail(msg, msglen, IC_EINVAL,
                     "surface.decay_gamma = %g: decay = sinh needs a finite gamma > 0 (1/m)",
                     s->decay_gamma);
    G->g = s->decay_gamma;
  }
  return IC_OK;
}

/* The period l and the integration origin X0 (the tables' phases relative to it). */
static int mg_geom_period(const mg_surface *s, mg_geom *G, char *msg, size_t msglen) {
  double X0 = 0.0;
  if (s->period > 0.0)
    G->l = s->period;
  else if (G->has_prof)
    G->l = G->prof.span;
  else if (G->has_shape)
    G->l = G->shp.span;
  else
    G->l = 1.0;
  if (G->has_prof && mg_rel_differ(G->prof.span, G->l, MG_PERIOD_RTOL))
    return mg_fail(msg, msglen, IC_EINVAL,
                   "surface.table: spans %.12g m (x1 from %.12g m to %.12g m), but surface.period = "
                   "%.12g m; the table must cover exactly one period%s",
                   G->prof.span, G->prof.x0, G->prof.x0 + G->prof.span, G->l,
                   mg_scale_hint(G->prof.span / G->l));
  if (G->has_shape && mg_rel_differ(G->shp.span, G->l, MG_PERIOD_RTOL))
    return mg_fail(msg, msglen, IC_EINVAL,
                   "surface.shape_table: spans %.12g, but the period is %.12g (%s); the table "
                   "must cover exactly one period",
                   G->shp.span, G->l, s->period > 0.0 ? "surface.period" : "the profile table's span");
  if (G->has_prof)
    X0 = G->prof.x0;
  else if (G->has_shape)
    X0 = G->shp.x0;
  G->phase0 = X0 / G->l - floor(X0 / G->l);
  if (G->has_prof)
    G->prof.offset = 0.0;
  if (G->has_shape) {
    double off = (X0 - G->shp.x0) / G->l;
    G->shp.offset = off - floor(off);
  }
  return IC_OK;
}

/* The maximum of h0 over the period: the layer must not vanish anywhere, H > max h0. */
static int mg_geom_depth(const mg_surface *s, mg_geom *G, char *msg, size_t msglen) {
  switch (s->profile) {
  case MG_PROFILE_NONE:
    G->hmax = 0.0;
    break;
  case MG_PROFILE_SINE:
  case MG_PROFILE_TRIANGLE:
    G->hmax = 2.0 * G->A;
    if (!(G->H > G->hmax))
      return mg_fail(msg, msglen, IC_EINVAL,
                     "surface.H = %g m: layer depth must exceed the profile's maximum %g m (2A)",
                     G->H, G->hmax);
    break;
  case MG_PROFILE_TABLE: {
    int gs = mg_tab_max(&G->prof, &G->hmax);
    if (gs != GSL_SUCCESS)
      return mg_fail(msg, msglen, mg_status_from_gsl(gs),
                     "surface.table: evaluating the spline failed: gsl: %s", gsl_strerror(gs));
    if (!(G->H > G->hmax))
      return mg_fail(msg, msglen, IC_EINVAL,
                     "surface.H = %g m: layer depth must exceed the profile's maximum %g m "
                     "(maximum of the surface.table spline; table values are in metres)%s",
                     G->H, G->hmax, mg_depth_hint(G->hmax, G->H));
    break;
  }
  }
  return IC_OK;
}

/* Validate S and resolve it into G (splines built).  On failure G holds nothing to free.
 *
 * The kinds and scalars first (mg_geom_scalars), then the tables' splines, the period and
 * the integration origin (mg_geom_period), and last the layer depth against the profile's
 * maximum (mg_geom_depth).
 *
 * Fields are checked only where the chosen options use them (surface.amplitude for sine and
 * triangle, surface.decay_gamma for sinh), so that a scene carrying defaults for unused keys is
 * not rejected.  surface.period: > 0 for the analytic profiles; for tables 0 means "the table's
 * span"; for profile = none with an analytic shape it may be 0 (unused: the averages of a plane
 * layer do not depend on l, and l = 1 is taken as a nominal value). */
static int mg_geom_build(const mg_surface *s, mg_geom *G, char *msg, size_t msglen) {
  int st = mg_geom_scalars(s, G, msg, msglen);
  if (st)
    return st;
  if (s->profile == MG_PROFILE_TABLE) {
    if ((st = mg_tab_prepare(s->profile_table, "surface.table", 0, s->period, &G->prof, msg, msglen)))
      return st;
    G->has_prof = 1;
  }
  if (s->shape == MG_SHAPE_TABLE) {
    if ((st = mg_tab_prepare(s->shape_table, "surface.shape_table", 1, s->period, &G->shp, msg, msglen))) {
      mg_geom_free(G);
      return st;
    }
    G->has_shape = 1;
  }
  if ((st = mg_geom_period(s, G, msg, msglen)) == IC_OK)
    st = mg_geom_depth(s, G, msg, msglen);
  if (st)
    mg_geom_free(G);
  return st;
}

int mg_surface_check(const mg_surface *s, char *msg, size_t msglen) {
  mg_gsl_init();
  mg_geom G;
  int st = mg_geom_build(s, &G, msg, msglen);
  if (st != IC_OK)
    return st;
  mg_geom_free(&G);
  mg_clear(msg, msglen);
  return IC_OK;
}

/* ------------------------------------------------------------ closed forms in x2 */

/* T(x) = (sinh x - x) / x^3 = sum_{j>=0} x^{2j} / (2j+3)!, for 0 <= x < 4 (where the direct
 * difference would cancel). */
static double mg_sinh_minus_x_over_x3(double x) {
  double x2 = x * x, term = 1.0 / 6.0, sum = term;
  for (int j = 0; j < 60; j++) {
    term *= x2 / ((2.0 * j + 4.0) * (2.0 * j + 5.0));
    sum += term;
    if (term <= 1e-17 * sum)
      break;
  }
  return sum;
}

/* The x2-integrals over (h0, H), with D = H - h0 >= 0 the remaining depth and r = D/H.
 *
 *   linear     d = 1 - x2/H:      a = D^3/(3 H^2) = H r^3/3,     a33 = D/H^2 = r/H
 *   quadratic  d = (1 - x2/H)^2:  a = D^5/(5 H^4) = H r^5/5,     a33 = 4 D^3/(3 H^4) = 4 r^3/(3H)
 *   sinh       d = sinh(g(H - x2))/sinh(gH), substituting s = H - x2 and
 *              int_0^D sinh^2(gs) ds = (sinh(2gD) - 2gD)/(4g),
 *              int_0^D cosh^2(gs) ds = (sinh(2gD) + 2gD)/(4g):
 *                a   =     (sinh(x) - x) / (4 g sinh^2(gH)),      x = 2 g D
 *                a33 = g   (sinh(x) + x) / (4   sinh^2(gH))
 *
 * The sinh forms are evaluated without overflow or cancellation: with q = exp(-2gH),
 * 4 sinh^2(gH) = (1-q)^2 / q, (1-q) = -expm1(-2gH), q sinh(x) = -E1 expm1(-2x)/2 where
 * E1 = exp(-2 g h0); and for x < 4 with R = (1-q)/(2gH) and T as above,
 *                a   = 2 q H r^3 T(x) / R^2,   a33 = q r (sinh(x)/x + 1) / (2 H R^2),
 * which tend to the linear decay's H r^3/3 and r/H as g -> 0 (T -> 1/6, R -> 1, q -> 1). */
typedef struct {
  double H, g, q, R2, omq2; /* sinh: q, R^2, (1-q)^2 */
} mg_decay_consts;

static void mg_decay_integrals(mg_decay_kind kind, const mg_decay_consts *c, double h0, double D,
                               double *a, double *a33) {
  double H = c->H, r = D / H;
  switch (kind) {
  case MG_DECAY_LINEAR:
    *a = H * r * r * r / 3.0;
    *a33 = r / H;
    return;
  case MG_DECAY_QUADRATIC: {
    double r2 = r * r;
    *a = H * r2 * r2 * r / 5.0;
    *a33 = 4.0 * r2 * r / (3.0 * H);
    return;
  }
  case MG_DECAY_SINH: {
    double g = c->g, x = 2.0 * g * D;
    if (x < 4.0) {
      double sx = x > 0.0 ? sinh(x) / x : 1.0;
      *a = 2.0 * c->q * H * r * r * r * mg_sinh_minus_x_over_x3(x) / c->R2;
      *a33 = c->q * r * (sx + 1.0) / (2.0 * H * c->R2);
    } else {
      double qs = -exp(-2.0 * g * h0) * expm1(-2.0 * x) / 2.0; /* q sinh(x) */
      *a = (qs - x * c->q) / (g * c->omq2);
      *a33 = g * (qs + x * c->q) / c->omq2;
    }
    return;
  }
  }
  *a = *a33 = NAN;
}

/* --------------------------------------------------------------- x1-quadrature */

enum { MG_W_A = 0, MG_W_AHP, MG_W_AHP2, MG_W_A33 };

typedef struct {
  const mg_geom *G;
  mg_decay_consts dc;
  int which;
  int bad;      /* 0 ok, 1 layer vanishes (D < 0), 2 non-finite, 3 spline evaluation failed */
  int bad_gsl;  /* GSL status when bad == 3 */
  double bad_u; /* first phase where it happened */
} mg_ctx;

static void mg_flag(mg_ctx *c, int what, double u) {
  if (!c->bad) {
    c->bad = what;
    c->bad_u = u;
  }
}

static double mg_profile_at(mg_ctx *c, double u) {
  const mg_geom *G = c->G;
  double phi;
  switch (G->profile) {
  case MG_PROFILE_NONE:
    return 0.0;
  case MG_PROFILE_SINE: {
    phi = G->phase0 + u;
    double sn = sin(M_PI * (phi - floor(phi)));
    return 2.0 * G->A * sn * sn; /* A (1 - cos 2 pi phi), without the cancellation near phi = 0 */
  }
  case MG_PROFILE_TRIANGLE:
    phi = G->phase0 + u;
    phi -= floor(phi);
    return 4.0 * G->A * (phi <= 0.5 ? phi : 1.0 - phi);
  case MG_PROFILE_TABLE: {
    double v;
    int gs = gsl_spline_eval_e(G->prof.sp, mg_tab_x(&G->prof, u), G->prof.acc, &v);
    if (gs != GSL_SUCCESS) {
      if (!c->bad)
        c->bad_gsl = gs;
      mg_flag(c, 3, u);
      return 0.0;
    }
    return v;
  }
  }
  return NAN;
}

static double mg_slope_at(mg_ctx *c, double u) {
  const mg_geom *G = c->G;
  double phi = G->phase0 + u;
  phi -= floor(phi);
  switch (G->shape) {
  case MG_SHAPE_SINE:
    return cos(2.0 * M_PI * phi);
  case MG_SHAPE_SAWTOOTH:
    return (phi < 0.25 || phi > 0.75) ? 1.0 : -1.0;
  case MG_SHAPE_TABLE: {
    double v;
    int gs = gsl_spline_eval_deriv_e(G->shp.sp, mg_tab_x(&G->shp, u), G->shp.acc, &v);
    if (gs != GSL_SUCCESS) {
      if (!c->bad)
        c->bad_gsl = gs;
      mg_flag(c, 3, u);
      return 0.0;
    }
    return v;
  }
  }
  return NAN;
}

static double mg_integrand(double u, void *p) {
  mg_ctx *c = p;
  double h0 = mg_profile_at(c, u);
  double D = c->G->H - h0;
  if (!(D >= 0.0)) {
    mg_flag(c, isfinite(D) ? 1 : 2, u);
    return 0.0;
  }
  double a, a33, v;
  mg_decay_integrals(c->G->decay, &c->dc, h0, D, &a, &a33);
  switch (c->which) {
  case MG_W_A:
    v = a;
    break;
  case MG_W_AHP:
    v = a * mg_slope_at(c, u);
    break;
  case MG_W_AHP2: {
    double hp = mg_slope_at(c, u);
    v = a * hp * hp;
    break;
  }
  default:
    v = a33;
    break;
  }
  if (!isfinite(v)) {
    mg_flag(c, 2, u);
    return 0.0;
  }
  return v;
}

static int mg_cmp_double(const void *pa, const void *pb) {
  double a = *(const double *)pa, b = *(const double *)pb;
  return (a > b) - (a < b);
}

/* Break points in the phase u in [0, 1]: kinks of h0 and jumps of h' (and, for tables, every
 * knot, where the piecewise-cubic integrand changes polynomial).  Returns the count, with 0 and
 * 1 always first and last. */
static size_t mg_breaks(const mg_geom *G, double *pts) {
  size_t n = 0;
  pts[n++] = 0.0;
  pts[n++] = 1.0;
#define MG_ADD_PHASE(p)                                                                            \
  do {                                                                                             \
    double u_ = (p) - G->phase0;                                                                   \
    pts[n++] = u_ - floor(u_);                                                                     \
  } while (0)
  if (G->profile == MG_PROFILE_TRIANGLE) {
    MG_ADD_PHASE(0.0);
    MG_ADD_PHASE(0.5);
  }
  if (G->shape == MG_SHAPE_SAWTOOTH) {
    MG_ADD_PHASE(0.25);
    MG_ADD_PHASE(0.75);
  }
#undef MG_ADD_PHASE
  const mg_tab *tabs[2] = {G->has_prof ? &G->prof : NULL, G->has_shape ? &G->shp : NULL};
  for (int k = 0; k < 2; k++) {
    const mg_tab *t = tabs[k];
    if (!t)
      continue;
    for (size_t i = 0; i < t->n; i++) {
      double u = (t->sp->x[i] - t->x0) / t->span - t->offset;
      pts[n++] = u - floor(u);
    }
  }
  qsort(pts, n, sizeof *pts, mg_cmp_double);
  /* Drop duplicates and slivers (a knot a rounding error away from another break point). */
  size_t m = 1;
  for (size_t i = 1; i < n; i++)
    if (pts[i] - pts[m - 1] > 1e-13 && pts[i] < 1.0 - 1e-13)
      pts[m++] = pts[i];
  pts[m++] = 1.0;
  return m;
}

static const char *mg_which_name(int which) {
  static const char *names[] = {"<a>", "<a h'>", "<a h'^2>", "<a33>"};
  return names[which];
}

static int mg_integrate(mg_ctx *c, int which, double epsabs, const double *pts, size_t npts,
                        gsl_integration_workspace *w, size_t limit, double *res, char *msg,
                        size_t msglen) {
  gsl_function F = {mg_integrand, c};
  double abserr = 0.0;
  int gs;
  c->which = which;
  c->bad = 0;
  if (npts <= 2)
    gs = gsl_integration_qag(&F, 0.0, 1.0, epsabs, MG_EPSREL, limit, GSL_INTEG_GAUSS61, w, res,
                             &abserr);
  else
    gs = gsl_integration_qagp(&F, (double *)pts, npts, epsabs, MG_EPSREL, limit, w, res, &abserr);

  if (c->bad) {
    double x1 = (c->G->phase0 + c->bad_u) * c->G->l;
    switch (c->bad) {
    case 1:
      return mg_fail(msg, msglen, IC_EINVAL,
                     "surface.H = %g: the profile reaches below the layer (h0 > H) near x1 = %g",
                     c->G->H, x1);
    case 3:
      return mg_fail(msg, msglen, mg_status_from_gsl(c->bad_gsl),
                     "%s: spline evaluation failed near x1 = %g: gsl: %s", mg_which_name(which),
                     x1, gsl_strerror(c->bad_gsl));
    default:
      return mg_fail(msg, msglen, IC_ENONFINITE,
                     "%s: the integrand is not finite near x1 = %g (decay %s, H = %g)",
                     mg_which_name(which), x1,
                     c->G->decay == MG_DECAY_SINH ? "sinh" : "polynomial", c->G->H);
    }
  }
  if (gs != GSL_SUCCESS)
    return mg_fail(msg, msglen, mg_status_from_gsl(gs),
                   "%s: quadrature over the cell did not reach relative accuracy %g: gsl: %s "
                   "(value %.17g, error estimate %.3g)",
                   mg_which_name(which), MG_EPSREL, gsl_strerror(gs), *res, abserr);
  if (!isfinite(*res))
    return mg_fail(msg, msglen, IC_ENONFINITE, "%s: quadrature gave a non-finite value",
                   mg_which_name(which));
  return IC_OK;
}

int mg_averages_compute(const mg_surface *s, mg_averages *out, char *msg, size_t msglen) {
  mg_gsl_init();
  if (!out)
    return mg_fail(msg, msglen, IC_EINVAL, "mg_averages_compute: no output");
  mg_geom G;
  int st = mg_geom_build(s, &G, msg, msglen);
  if (st != IC_OK)
    return st;

  mg_ctx c;
  memset(&c, 0, sizeof c);
  c.G = &G;
  c.dc.H = G.H;
  if (G.decay == MG_DECAY_SINH) {
    double y = 2.0 * G.g * G.H, em = expm1(-y); /* em = -(1 - q) */
    c.dc.g = G.g;
    c.dc.q = exp(-y);
    c.dc.R2 = (em / y) * (em / y);
    c.dc.omq2 = em * em;
  }

  size_t maxpts = 6 + (G.has_prof ? G.prof.n : 0) + (G.has_shape ? G.shp.n : 0);
  double *pts = malloc(maxpts * sizeof *pts);
  size_t limit = 1000 + maxpts;
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(limit);
  if (!pts || !w) {
    free(pts);
    if (w)
      gsl_integration_workspace_free(w);
    mg_geom_free(&G);
    return mg_fail(msg, msglen, IC_ENOMEM, "mg_averages_compute: out of memory");
  }
  size_t npts = mg_breaks(&G, pts);

  mg_averages r;
  st = mg_integrate(&c, MG_W_A, 0.0, pts, npts, w, limit, &r.a, msg, msglen);
  if (st == IC_OK)
    st = mg_integrate(&c, MG_W_AHP2, 0.0, pts, npts, w, limit, &r.a_hp2, msg, msglen);
  if (st == IC_OK)
    st = mg_integrate(&c, MG_W_A33, 0.0, pts, npts, w, limit, &r.a33, msg, msglen);
  if (st == IC_OK) {
    /* <a h'> is a signed integral that may vanish (h a function of h0 gives exactly 0), so a
     * purely relative tolerance can be unreachable: GSL's error floor is ~50 eps int|a h'|.
     * Its natural scale is the Cauchy-Schwarz bound |<a h'>| <= sqrt(<a> <a h'^2>); the
     * absolute tolerance is set far below it. */
    double scale = sqrt(r.a) * sqrt(r.a_hp2);
    st = mg_integrate(&c, MG_W_AHP, MG_EPSREL * scale, pts, npts, w, limit, &r.a_hp, msg,
                      msglen);
  }

  gsl_integration_workspace_free(w);
  free(pts);
  mg_geom_free(&G);
  if (st != IC_OK)
    return st;
  *out = r;
  mg_clear(msg, msglen);
  return IC_OK;
}

/* ------------------------------------------------------------------------ eq. (15) */

int mg_parameters(const mg_averages *avg, double mu, double lambda, double *t, double *k,
                  char *msg, size_t msglen) {
  if (!avg || !t || !k)
    return mg_fail(msg, msglen, IC_EINVAL, "mg_parameters: null argument");
  if (!isfinite(mu) || !(mu > 0.0))
    return mg_fail(msg, msglen, IC_EINVAL, "shear modulus mu = %g: must be finite and > 0 (Pa)",
                   mu);
  if (!isfinite(lambda) || !(lambda + 2.0 * mu > 0.0))
    return mg_fail(msg, msglen, IC_EINVAL,
                   "Lame constant lambda = %g: must be finite with lambda + 2 mu > 0 (Pa)", lambda);
  if (!isfinite(avg->a) || !isfinite(avg->a_hp) || !isfinite(avg->a_hp2) || !isfinite(avg->a33))
    return mg_fail(msg, msglen, IC_ENONFINITE,
                   "cell averages not finite: <a> = %g, <a h'> = %g, <a h'^2> = %g, <a33> = %g",
                   avg->a, avg->a_hp, avg->a_hp2, avg->a33);
  if (avg->a < 0.0 || avg->a_hp2 < 0.0 || avg->a33 < 0.0)
    return mg_fail(msg, msglen, IC_EINVAL,
                   "cell averages of squares must be >= 0: <a> = %g, <a h'^2> = %g, <a33> = %g",
                   avg->a, avg->a_hp2, avg->a33);

  double bracket;
  if (avg->a_hp2 <= 1e-300 * avg->a) {
    /* No micro-shape where the layer is (h' = 0 wherever a lives): the correction term of (15)
     * is absent, t = mu <a> / 2.  Cauchy-Schwarz then forces <a h'> to vanish as well; a
     * non-zero one means the averages are inconsistent. */
    if (fabs(avg->a_hp) > sqrt(avg->a) * sqrt(avg->a_hp2))
      return mg_fail(msg, msglen, IC_EINVAL,
                     "cell averages inconsistent: <a h'> = %g with <a h'^2> = %g and <a> = %g "
                     "violates |<a h'>| <= sqrt(<a> <a h'^2>)",
                     avg->a_hp, avg->a_hp2, avg->a);
    bracket = avg->a;
  } else {
    /* a_hp * (a_hp / a_hp2) rather than a_hp^2 / a_hp2: no under- or overflow of the square. */
    double corr = avg->a_hp * (avg->a_hp / avg->a_hp2);
    bracket = avg->a - corr;
    if (!isfinite(bracket))
      return mg_fail(msg, msglen, IC_ENONFINITE,
                     "eq. (15): <a h'>^2/<a h'^2> is not finite (<a h'> = %g, <a h'^2> = %g)",
                     avg->a_hp, avg->a_hp2);
    /* Cauchy-Schwarz makes the bracket >= 0 for exact averages.  A negative value means the
     * averages are inconsistent (or rounding has eaten all of t); neither gives a t one could
     * trust, and clamping to 0 would silently turn the scene into a Winkler one. */
    if (bracket < 0.0)
      return mg_fail(msg, msglen, IC_EINVAL,
                     "eq. (15): <a h'>^2/<a h'^2> = %.17g exceeds <a> = %.17g, so t < 0; the "
                     "averages violate Cauchy-Schwarz",
                     corr, avg->a);
  }
  double tt = 0.5 * mu * bracket;
  double kk = (lambda + 2.0 * mu) * avg->a33;
  if (!isfinite(tt) || !isfinite(kk))
    return mg_fail(msg, msglen, IC_ENONFINITE, "eq. (15): t = %g, k = %g not finite", tt, kk);
  *t = tt;
  *k = kk;
  mg_clear(msg, msglen);
  return IC_OK;
}

/* ------------------------------------------------------------ sampling h0 (explicit solver) */

int mg_profile_sample(const mg_surface *s, double x0, double dx, size_t n, double *h0,
                      double *period, double *hmax, char *msg, size_t msglen) {
  mg_gsl_init();
  mg_geom G;
  int st = mg_geom_build(s, &G, msg, msglen);
  if (st != IC_OK)
    return st;
  mg_ctx c = {.G = &G};
  /* profile_at's phase u counts from the integration origin X0 = phase0 l, so the point x
   * has u = x / l - phase0 (the analytic profiles: phase0 = 0, a crest at x = 0; a table:
   * its own abscissae) */
  for (size_t i = 0; i < n && !c.bad; i++)
    h0[i] = mg_profile_at(&c, (x0 + ((double)i + 0.5) * dx) / G.l - G.phase0);
  if (period)
    *period = G.l;
  if (hmax)
    *hmax = G.hmax;
  if (c.bad)
    st = mg_fail(msg, msglen, IC_EINVAL, "surface.table: evaluating the spline failed: gsl: %s",
                 gsl_strerror(c.bad_gsl));
  mg_geom_free(&G);
  return st;
}
