/* tests/test_microgeometry.c — checks of the micro-geometry stage against hand-derived closed forms.
 *
 * Every expected value here is derived by hand (below, next to its use), not computed with the
 * library's own formulas.  Notation: c = cos(2 pi x1 / l), B = H - A, u = 2 x1 / l on the half
 * period of the triangle, D = H - h0 the remaining depth.  Moments used:
 *   <c^2> = 1/2, <c^4> = 3/8, <c^6> = 5/16, odd moments 0;
 *   int_0^1 u^j du = 1/(j+1);  int_0^{1/2} u^j du - int_{1/2}^1 u^j du = (2^-j - 1)/(j+1).
 * Linear decay:    a = D^3/(3H^2),  a33 = D/H^2.
 * Quadratic decay: a = D^5/(5H^4),  a33 = 4 D^3/(3H^4).
 * Sinh decay:      a = (sinh 2gD - 2gD)/(4g sinh^2 gH),  a33 = g (sinh 2gD + 2gD)/(4 sinh^2 gH).
 *
 * Output is TAP-like: "ok N - what" / "not ok N - what"; exit status 1 if anything failed.
 */
#define _POSIX_C_SOURCE 200809L /* mkstemp, fdopen */

#include "impcontact.h"
#include "micro/microgeometry.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static int n_test = 0, n_fail = 0;

static int ok(int cond, const char *fmt, ...)
{
  va_list ap;
  n_test++;
  if (!cond)
    n_fail++;
  printf("%s %d - ", cond ? "ok" : "not ok", n_test);
  va_start(ap, fmt);
  vprintf(fmt, ap);
  va_end(ap);
  printf("\n");
  return cond;
}

static double rel(double got, double want)
{
  if (want == 0.0)
    return fabs(got);
  return fabs(got - want) / fabs(want);
}

static int ok_rel(double got, double want, double tol, const char *what)
{
  double r = rel(got, want);
  int c = ok(isfinite(got) && r <= tol, "%s (rel. error %.2e <= %.0e)", what, r, tol);
  if (!c)
    printf("#   got %.17g, expected %.17g\n", got, want);
  return c;
}

static mg_surface surf(mg_profile_kind p, double A, double l, double H, mg_shape_kind sh,
                       mg_decay_kind d, double g)
{
  mg_surface s;
  memset(&s, 0, sizeof s);
  s.profile = p;
  s.amplitude = A;
  s.period = l;
  s.H = H;
  s.shape = sh;
  s.decay = d;
  s.decay_gamma = g;
  return s;
}

/* Compute averages and t, k; report failure as a test line. */
static int run(const mg_surface *s, double mu, double lam, mg_averages *av, double *t, double *k,
               const char *what)
{
  char msg[512] = "";
  int st = mg_averages_compute(s, av, msg, sizeof msg);
  if (st == IC_OK)
    st = mg_parameters(av, mu, lam, t, k, msg, sizeof msg);
  if (st != IC_OK) {
    ok(0, "%s: computes (status %d: %s)", what, st, msg);
    return 0;
  }
  return 1;
}

typedef struct {
  double a, a_hp, a_hp2, a33;
} expect;

static void compare(const char *what, const mg_averages *av, double t, double k,
                    const expect *e, double mu, double lam, double tol)
{
  char d[256];
  snprintf(d, sizeof d, "%s: <a>", what);
  ok_rel(av->a, e->a, tol, d);
  snprintf(d, sizeof d, "%s: <a h'>", what);
  ok_rel(av->a_hp, e->a_hp, tol, d);
  snprintf(d, sizeof d, "%s: <a h'^2>", what);
  ok_rel(av->a_hp2, e->a_hp2, tol, d);
  snprintf(d, sizeof d, "%s: <a33>", what);
  ok_rel(av->a33, e->a33, tol, d);
  double te = 0.5 * mu * (e->a - e->a_hp * e->a_hp / e->a_hp2);
  double ke = (lam + 2.0 * mu) * e->a33;
  snprintf(d, sizeof d, "%s: t = (mu/2)(<a> - <a h'>^2/<a h'^2>)", what);
  ok_rel(t, te, tol, d);
  snprintf(d, sizeof d, "%s: k = (lambda + 2 mu) <a33>", what);
  ok_rel(k, ke, tol, d);
}

/* ---------------------------------------------------------------- closed forms */

/* Sine profile h0 = A(1 - c), sine shape h' = c, so D = B + A c. */
static expect sine_sine_linear(double A, double H)
{
  double B = H - A, H2 = H * H;
  expect e;
  e.a = (B * B * B + 1.5 * B * A * A) / (3.0 * H2);               /* <D^3>     */
  e.a_hp = (1.5 * B * B * A + 0.375 * A * A * A) / (3.0 * H2);    /* <D^3 c>   */
  e.a_hp2 = (0.5 * B * B * B + 1.125 * B * A * A) / (3.0 * H2);   /* <D^3 c^2> */
  e.a33 = B / H2;                                                 /* <D>       */
  return e;
}

static expect sine_sine_quadratic(double A, double H)
{
  double B = H - A, H4 = H * H * H * H;
  double B2 = B * B, B3 = B2 * B, B4 = B3 * B, B5 = B4 * B, A2 = A * A, A3 = A2 * A,
         A4 = A3 * A, A5 = A4 * A;
  expect e;
  e.a = (B5 + 5.0 * B3 * A2 + 15.0 / 8.0 * B * A4) / (5.0 * H4);
  e.a_hp = (2.5 * B4 * A + 15.0 / 4.0 * B2 * A3 + 5.0 / 16.0 * A5) / (5.0 * H4);
  e.a_hp2 = (0.5 * B5 + 15.0 / 4.0 * B3 * A2 + 25.0 / 16.0 * B * A4) / (5.0 * H4);
  e.a33 = 4.0 * (B3 + 1.5 * B * A2) / (3.0 * H4);
  return e;
}

/* Triangle profile, sawtooth shape: on the half period u = 2 x1/l in [0,1], D = H - 2 A u,
 * h' = +1 for u < 1/2 and -1 for u > 1/2; the other half is the mirror image. */
static expect tri_saw_linear(double A, double H)
{
  double H2 = H * H, A2 = A * A, A3 = A2 * A;
  expect e;
  e.a = (H * H2 - 3.0 * H2 * A + 4.0 * H * A2 - 2.0 * A3) / (3.0 * H2);
  e.a_hp = (1.5 * H2 * A - 3.0 * H * A2 + 1.75 * A3) / (3.0 * H2);
  e.a_hp2 = e.a;
  e.a33 = (H - A) / H2;
  return e;
}

static expect tri_saw_quadratic(double A, double H)
{
  double H2 = H * H, H3 = H2 * H, H4 = H3 * H, H5 = H4 * H;
  double A2 = A * A, A3 = A2 * A, A4 = A3 * A, A5 = A4 * A;
  expect e;
  e.a = (H5 - 5.0 * H4 * A + 40.0 / 3.0 * H3 * A2 - 20.0 * H2 * A3 + 16.0 * H * A4 -
         16.0 / 3.0 * A5) /
        (5.0 * H4);
  e.a_hp = (2.5 * H4 * A - 10.0 * H3 * A2 + 17.5 * H2 * A3 - 15.0 * H * A4 + 31.0 / 6.0 * A5) /
           (5.0 * H4);
  e.a_hp2 = e.a;
  e.a33 = 4.0 * (H3 - 3.0 * H2 * A + 4.0 * H * A2 - 2.0 * A3) / (3.0 * H4);
  return e;
}

/* Triangle, sawtooth, sinh decay: int_0^v sinh(2g(H - 2Au)) du = [cosh 2gH - cosh 2g(H-2Av)]/(4gA),
 * int (1/2 .. 1) mirrored; the D-terms integrate to H - A (all) and A/2 (signed). */
static expect tri_saw_sinh(double A, double H, double g)
{
  double S = sinh(g * H), S2 = S * S;
  double c0 = cosh(2.0 * g * H), c1 = cosh(2.0 * g * (H - A)), c2 = cosh(2.0 * g * (H - 2.0 * A));
  expect e;
  e.a = ((c0 - c2) / (4.0 * g * A) - 2.0 * g * (H - A)) / (4.0 * g * S2);
  e.a_hp = ((c0 - 2.0 * c1 + c2) / (4.0 * g * A) - g * A) / (4.0 * g * S2);
  e.a_hp2 = e.a;
  e.a33 = g * ((c0 - c2) / (4.0 * g * A) + 2.0 * g * (H - A)) / (4.0 * S2);
  return e;
}

/* Same for g H >> 1: a = e^{-2 g h0}/(2g), a33 = g e^{-2 g h0}/2 to double precision (the
 * neglected terms are below e^{-400} relative for the values used). */
static expect tri_saw_sinh_large(double A, double g)
{
  double e1 = exp(-2.0 * g * A), e2 = exp(-4.0 * g * A);
  expect e;
  e.a = (1.0 - e2) / (8.0 * g * g * A);
  e.a_hp = (1.0 - 2.0 * e1 + e2) / (8.0 * g * g * A);
  e.a_hp2 = e.a;
  e.a33 = (1.0 - e2) / (8.0 * A);
  return e;
}

/* ------------------------------------------------------------------- tables */

static mg_table table_alloc(size_t n)
{
  mg_table t;
  t.n = n;
  t.x = malloc(n * sizeof *t.x);
  t.y = malloc(n * sizeof *t.y);
  if (!t.x || !t.y) {
    fprintf(stderr, "out of memory\n");
    exit(2);
  }
  return t;
}

/* N intervals of one period starting at x0: N+1 points, the last closing the period. */
static mg_table table_sample(size_t N, double x0, double l, double (*f)(double, const double *),
                             const double *par)
{
  mg_table t = table_alloc(N + 1);
  for (size_t i = 0; i <= N; i++) {
    t.x[i] = x0 + l * (double)i / (double)N;
    t.y[i] = f(t.x[i], par);
  }
  t.x[N] = x0 + l;
  t.y[N] = t.y[0];
  return t;
}

/* par = {A, l} */
static double f_sine_profile(double x, const double *p)
{
  return p[0] * (1.0 - cos(2.0 * M_PI * x / p[1]));
}
static double f_sine_shape(double x, const double *p)
{
  return p[1] / (2.0 * M_PI) * sin(2.0 * M_PI * x / p[1]);
}
/* h = h0 - <h0> for the sine profile, plus an offset the library must remove. */
static double f_minus_cos(double x, const double *p)
{
  return -p[0] * cos(2.0 * M_PI * x / p[1]) + 3.0 * p[0];
}
/* A profile without mirror symmetry (so <a h'> = 0 for h = h0 is not a symmetry accident). */
static double f_skew_profile(double x, const double *p)
{
  double th = 2.0 * M_PI * x / p[1];
  return p[0] * (1.0 - cos(th) + 0.3 * sin(2.0 * th) + 0.2 * (1.0 - cos(3.0 * th)));
}

static char tmpdir_template[512];

static char *write_temp(const char *text)
{
  const char *dir = getenv("TMPDIR");
  if (!dir || !*dir)
    dir = "/tmp";
  snprintf(tmpdir_template, sizeof tmpdir_template, "%s/test_mg_XXXXXX", dir);
  int fd = mkstemp(tmpdir_template);
  if (fd < 0)
    return NULL;
  FILE *f = fdopen(fd, "w");
  if (!f) {
    close(fd);
    unlink(tmpdir_template);
    return NULL;
  }
  fputs(text, f);
  fclose(f);
  return tmpdir_template;
}

/* Read TEXT as a table file; return status, message in msg, the path in path. */
static int read_text(const char *text, mg_table *t, char *msg, size_t msglen, char *path,
                     size_t pathlen)
{
  char *p = write_temp(text);
  if (!p) {
    snprintf(msg, msglen, "cannot create a temporary file");
    return -1;
  }
  snprintf(path, pathlen, "%s", p);
  int st = mg_table_read(p, t, msg, msglen);
  unlink(p);
  return st;
}

/* ---------------------------------------------------------------------- tests */

static const double E_steel = 210e9, nu_steel = 0.3;

static void lame(double E, double nu, double *mu, double *lam)
{
  *mu = E / (2.0 * (1.0 + nu));
  *lam = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
}

static void test_closed_forms(double mu, double lam)
{
  mg_averages av;
  double t, k;
  const double A = 1e-6, l = 1e-5, H = 1e-4;

  mg_surface s = surf(MG_PROFILE_SINE, A, l, H, MG_SHAPE_SINE, MG_DECAY_LINEAR, 0);
  expect e = sine_sine_linear(A, H);
  if (run(&s, mu, lam, &av, &t, &k, "sine/sine/linear"))
    compare("sine profile, sine shape, linear decay", &av, t, k, &e, mu, lam, 1e-12);

  s.decay = MG_DECAY_QUADRATIC;
  e = sine_sine_quadratic(A, H);
  if (run(&s, mu, lam, &av, &t, &k, "sine/sine/quadratic"))
    compare("sine profile, sine shape, quadratic decay", &av, t, k, &e, mu, lam, 1e-12);

  /* A large amplitude (A/H = 0.3) so that the A-terms matter at the 1e-12 level. */
  s = surf(MG_PROFILE_SINE, 0.3, 2.0, 1.0, MG_SHAPE_SINE, MG_DECAY_QUADRATIC, 0);
  e = sine_sine_quadratic(0.3, 1.0);
  if (run(&s, mu, lam, &av, &t, &k, "sine/sine/quadratic A/H=0.3"))
    compare("sine/sine/quadratic, A/H = 0.3", &av, t, k, &e, mu, lam, 1e-12);

  s = surf(MG_PROFILE_TRIANGLE, A, l, H, MG_SHAPE_SAWTOOTH, MG_DECAY_LINEAR, 0);
  e = tri_saw_linear(A, H);
  if (run(&s, mu, lam, &av, &t, &k, "triangle/sawtooth/linear"))
    compare("triangle profile, sawtooth shape, linear decay", &av, t, k, &e, mu, lam, 1e-12);

  s = surf(MG_PROFILE_TRIANGLE, 0.2, 1.0, 1.0, MG_SHAPE_SAWTOOTH, MG_DECAY_LINEAR, 0);
  e = tri_saw_linear(0.2, 1.0);
  if (run(&s, mu, lam, &av, &t, &k, "triangle/sawtooth/linear A/H=0.2"))
    compare("triangle/sawtooth/linear, A/H = 0.2", &av, t, k, &e, mu, lam, 1e-12);

  s = surf(MG_PROFILE_TRIANGLE, 0.2, 1.0, 1.0, MG_SHAPE_SAWTOOTH, MG_DECAY_QUADRATIC, 0);
  e = tri_saw_quadratic(0.2, 1.0);
  if (run(&s, mu, lam, &av, &t, &k, "triangle/sawtooth/quadratic"))
    compare("triangle profile, sawtooth shape, quadratic decay", &av, t, k, &e, mu, lam, 1e-12);

  /* sinh: g = 0.5 stays on the series branch (2gD < 4), g = 3 crosses it, g = 400 is the
   * g H >> 1 regime where sinh(gH) itself would overflow. */
  const double gs[] = {0.5, 3.0};
  for (int i = 0; i < 2; i++) {
    char what[96];
    snprintf(what, sizeof what, "triangle/sawtooth/sinh, g H = %g", gs[i]);
    s = surf(MG_PROFILE_TRIANGLE, 0.2, 1.0, 1.0, MG_SHAPE_SAWTOOTH, MG_DECAY_SINH, gs[i]);
    e = tri_saw_sinh(0.2, 1.0, gs[i]);
    if (run(&s, mu, lam, &av, &t, &k, what))
      compare(what, &av, t, k, &e, mu, lam, 1e-12);
  }
  s = surf(MG_PROFILE_TRIANGLE, 0.2, 1.0, 1.0, MG_SHAPE_SAWTOOTH, MG_DECAY_SINH, 400.0);
  e = tri_saw_sinh_large(0.2, 400.0);
  if (run(&s, mu, lam, &av, &t, &k, "triangle/sawtooth/sinh g H = 400"))
    compare("triangle/sawtooth/sinh, g H = 400 (no overflow)", &av, t, k, &e, mu, lam, 1e-12);
}

static void test_check_case(void)
{
  /* The check case. */
  double mu, lam;
  lame(E_steel, nu_steel, &mu, &lam);
  mg_surface s = surf(MG_PROFILE_SINE, 1e-6, 1e-5, 1e-4, MG_SHAPE_SINE, MG_DECAY_LINEAR, 0);
  mg_averages av;
  double t, k;
  if (!run(&s, mu, lam, &av, &t, &k, "check case"))
    return;
  expect e = sine_sine_linear(1e-6, 1e-4);
  double te = 0.5 * mu * (e.a - e.a_hp * e.a_hp / e.a_hp2), ke = (lam + 2.0 * mu) * e.a33;
  printf("# t = %.15g N/m  k = %.15g N/m^3  (closed form t = %.15g, k = %.15g)\n", t, k, te, ke);
  ok_rel(t, te, 1e-12, "check case E = 210e9, nu = 0.3, A = 1e-6, l = 1e-5, H = 1e-4: t");
  ok_rel(k, ke, 1e-12, "check case: k");
}

/* The paper's point (Sec. 3): t and k do not depend on the cell size l at fixed A, H and h'. */
static void test_period_independence(double mu, double lam)
{
  const double ls[] = {1e-5, 1e-3, 1.0}, A = 1e-6, H = 1e-4;
  struct {
    const char *name;
    mg_profile_kind p;
    mg_shape_kind sh;
    mg_decay_kind d;
    int table;
  } cases[] = {
      {"sine/sine/linear", MG_PROFILE_SINE, MG_SHAPE_SINE, MG_DECAY_LINEAR, 0},
      {"triangle/sawtooth/quadratic", MG_PROFILE_TRIANGLE, MG_SHAPE_SAWTOOTH, MG_DECAY_QUADRATIC,
       0},
      {"sine/sine/sinh (g H = 0.05)", MG_PROFILE_SINE, MG_SHAPE_SINE, MG_DECAY_SINH, 0},
      {"sine profile table (32)/sine shape table (32)/linear", MG_PROFILE_TABLE, MG_SHAPE_TABLE,
       MG_DECAY_LINEAR, 1},
  };
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    double t[3], k[3];
    int good = 1;
    for (int i = 0; i < 3 && good; i++) {
      double l = ls[i];
      mg_surface s = surf(cases[c].p, A, l, H, cases[c].sh, cases[c].d, 0.05 / H);
      mg_table tp = {0, NULL, NULL}, ts = {0, NULL, NULL};
      double par[2] = {A, l};
      if (cases[c].table) {
        /* h = (l / 2 pi) sin: h' = cos does not change with l. */
        tp = table_sample(32, 0.0, l, f_sine_profile, par);
        ts = table_sample(32, 0.0, l, f_sine_shape, par);
        s.profile_table = &tp;
        s.shape_table = &ts;
        s.period = 0.0;
      }
      mg_averages av;
      good = run(&s, mu, lam, &av, &t[i], &k[i], cases[c].name);
      mg_table_free(&tp);
      mg_table_free(&ts);
    }
    if (!good)
      continue;
    double dt = fmax(rel(t[1], t[0]), rel(t[2], t[0])), dk = fmax(rel(k[1], k[0]), rel(k[2], k[0]));
    ok(dt <= 1e-12 && dk <= 1e-12,
       "%s: t and k do not depend on l (l = 1e-5, 1e-3, 1: rel. spread t %.1e, k %.1e <= 1e-12)",
       cases[c].name, dt, dk);
  }
}

/* Sine profile sampled as a table (and, separately, the sine shape as a table): the periodic
 * spline reproduces the analytic results with fourth-order convergence. */
static void test_table_convergence(double mu, double lam)
{
  const double A = 1e-6, l = 1e-5, H = 1e-4;
  const size_t Ns[] = {16, 32, 64, 128};
  expect e = sine_sine_linear(A, H);
  double te = 0.5 * mu * (e.a - e.a_hp * e.a_hp / e.a_hp2);
  for (int which = 0; which < 3; which++) {
    const char *name = which == 0   ? "profile table"
                       : which == 1 ? "shape table"
                                    : "profile and shape tables";
    double err[4];
    int good = 1;
    for (int i = 0; i < 4 && good; i++) {
      double par[2] = {A, l};
      /* A shifted start (x0 = 0.3 l) checks that tables need not start at the phase origin. */
      double x0 = which == 2 ? 0.3 * l : 0.0;
      mg_table tp = table_sample(Ns[i], x0, l, f_sine_profile, par);
      mg_table ts = table_sample(Ns[i], which == 2 ? -0.45 * l : 0.0, l, f_sine_shape, par);
      mg_surface s = surf(MG_PROFILE_SINE, A, which == 1 ? l : 0.0, H, MG_SHAPE_SINE,
                          MG_DECAY_LINEAR, 0);
      if (which != 1) {
        s.profile = MG_PROFILE_TABLE;
        s.profile_table = &tp;
      }
      if (which != 0) {
        s.shape = MG_SHAPE_TABLE;
        s.shape_table = &ts;
      }
      mg_averages av;
      double t, k;
      good = run(&s, mu, lam, &av, &t, &k, name);
      if (good)
        err[i] = fmax(fmax(rel(av.a, e.a), rel(av.a_hp, e.a_hp)),
                      fmax(rel(av.a_hp2, e.a_hp2), rel(t, te)));
      mg_table_free(&tp);
      mg_table_free(&ts);
    }
    if (!good)
      continue;
    printf("# %s, sine sampled: max rel. error of <a>, <a h'>, <a h'^2>, t:", name);
    for (int i = 0; i < 4; i++)
      printf("  N=%zu %.3e", Ns[i], err[i]);
    printf("\n#   observed orders:");
    double minorder = 1e9;
    for (int i = 0; i + 1 < 4; i++) {
      double p = log2(err[i] / err[i + 1]);
      printf(" %.2f", p);
      if (p < minorder)
        minorder = p;
    }
    printf("\n");
    ok(minorder >= 3.5, "%s: error falls at the cubic spline's order (min observed %.2f >= 3.5)",
       name, minorder);
    ok(err[3] <= 1e-7, "%s: error at N = 128 is small (%.2e <= 1e-7)", name, err[3]);
  }
}

/* h a function of h0 gives <a h'> = 0; the shape effect needs an independent h. */
static void test_shape_function_of_profile(double mu, double lam)
{
  const double A = 1e-6, l = 1e-5, H = 1e-4;
  double par[2] = {A, l};
  mg_averages av;
  double t, k;

  /* Analytic sine profile, shape table h = -A cos(2 pi x/l) + 3A (mean removed by the library). */
  mg_table ts = table_sample(64, 0.0, l, f_minus_cos, par);
  mg_surface s = surf(MG_PROFILE_SINE, A, l, H, MG_SHAPE_TABLE, MG_DECAY_LINEAR, 0);
  s.shape_table = &ts;
  if (run(&s, mu, lam, &av, &t, &k, "h = h0 - <h0>")) {
    double scale = sqrt(av.a * av.a_hp2);
    ok(fabs(av.a_hp) <= 1e-14 * scale,
       "sine profile, h = h0 - <h0> (table with offset): <a h'> = %.2e = 0 (<= 1e-14 sqrt(<a><a "
       "h'^2>) = %.2e)",
       av.a_hp, 1e-14 * scale);
    ok_rel(t, 0.5 * mu * av.a, 1e-14, "  ... so t = mu <a>/2");
  }
  mg_table_free(&ts);

  /* A skew profile table, shape table the very same samples: a h' = (G(h0))' integrates to 0
   * over the period for any h0, not only by symmetry. */
  mg_table tp = table_sample(48, 0.0, l, f_skew_profile, par);
  s = surf(MG_PROFILE_TABLE, 0, 0, H, MG_SHAPE_TABLE, MG_DECAY_QUADRATIC, 0);
  s.profile_table = &tp;
  s.shape_table = &tp;
  if (run(&s, mu, lam, &av, &t, &k, "skew h0, h = h0")) {
    double scale = sqrt(av.a * av.a_hp2);
    ok(fabs(av.a_hp) <= 1e-14 * scale,
       "skew profile table, shape = same table: <a h'> = %.2e = 0 (<= %.2e)", av.a_hp,
       1e-14 * scale);
  }
  s.decay = MG_DECAY_SINH;
  s.decay_gamma = 3e4;
  if (run(&s, mu, lam, &av, &t, &k, "skew h0, h = h0, sinh")) {
    double scale = sqrt(av.a * av.a_hp2);
    ok(fabs(av.a_hp) <= 1e-14 * scale,
       "  ... also with sinh decay (g H = 3): <a h'> = %.2e = 0 (<= %.2e)", av.a_hp,
       1e-14 * scale);
  }
  mg_table_free(&tp);
}

static void test_degenerate(double mu, double lam)
{
  char msg[256];
  double t = -1, k = -1;
  mg_averages av = {2.5e-5, 0.0, 0.0, 1e4};
  int st = mg_parameters(&av, mu, lam, &t, &k, msg, sizeof msg);
  ok(st == IC_OK, "mg_parameters accepts <a h'^2> = 0 (status %d %s)", st, msg);
  ok_rel(t, 0.5 * mu * av.a, 1e-15, "<a h'^2> = 0: t = mu <a>/2");
  ok_rel(k, (lam + 2.0 * mu) * av.a33, 1e-15, "<a h'^2> = 0: k = (lambda + 2 mu) <a33>");

  av.a_hp = 1e-7;
  st = mg_parameters(&av, mu, lam, &t, &k, msg, sizeof msg);
  ok(st == IC_EINVAL, "<a h'> != 0 with <a h'^2> = 0 is rejected as inconsistent (%s)", msg);

  mg_averages bad = {1.0, 2.0, 1.0, 1.0}; /* <a h'>^2 = 4 > <a><a h'^2> = 1 */
  st = mg_parameters(&bad, mu, lam, &t, &k, msg, sizeof msg);
  ok(st == IC_EINVAL && strstr(msg, "Cauchy"), "t < 0 (Cauchy-Schwarz violated) is an error, not "
                                               "clamped (%s)",
     msg);
  st = mg_parameters(&av, -1.0, lam, &t, &k, msg, sizeof msg);
  ok(st == IC_EINVAL, "mu <= 0 is rejected (%s)", msg);
  mg_averages nan = {NAN, 0, 1, 1};
  st = mg_parameters(&nan, mu, lam, &t, &k, msg, sizeof msg);
  ok(st == IC_ENONFINITE, "non-finite averages are rejected (%s)", msg);

  /* Whole pipeline: a constant shape table has h' = 0, so <a h'^2> = 0 and t = mu <a>/2. */
  mg_table ts = table_alloc(6);
  for (size_t i = 0; i < 6; i++) {
    ts.x[i] = 1e-5 * (double)i / 5.0;
    ts.y[i] = 4e-7;
  }
  mg_surface s = surf(MG_PROFILE_SINE, 1e-6, 1e-5, 1e-4, MG_SHAPE_TABLE, MG_DECAY_LINEAR, 0);
  s.shape_table = &ts;
  mg_averages a2;
  if (run(&s, mu, lam, &a2, &t, &k, "constant shape table")) {
    expect e = sine_sine_linear(1e-6, 1e-4);
    ok(a2.a_hp2 == 0.0 && a2.a_hp == 0.0, "constant shape table: <a h'> = <a h'^2> = 0");
    ok_rel(t, 0.5 * mu * e.a, 1e-12, "constant shape table: t = mu <a>/2 with the sine <a>");
  }
  mg_table_free(&ts);

  /* Plane boundary (profile none): h0 = 0, a = H/3 for the linear decay, <a h'> = 0,
   * <a h'^2> = (H/3) <cos^2> = H/6, <a33> = 1/H. */
  s = surf(MG_PROFILE_NONE, 0, 0, 1e-4, MG_SHAPE_SINE, MG_DECAY_LINEAR, 0);
  if (run(&s, mu, lam, &a2, &t, &k, "plane")) {
    ok_rel(a2.a, 1e-4 / 3.0, 1e-13, "plane boundary: <a> = H/3");
    ok(fabs(a2.a_hp) <= 1e-15 * a2.a, "plane boundary: <a h'> = 0");
    ok_rel(a2.a_hp2, 1e-4 / 6.0, 1e-13, "plane boundary: <a h'^2> = H/6");
    ok_rel(t, 0.5 * mu * 1e-4 / 3.0, 1e-13, "plane boundary: t = mu H/6");
  }
}

static void test_sinh_limit(double mu, double lam)
{
  const double A = 1e-6, l = 1e-5, H = 1e-4;
  mg_surface s = surf(MG_PROFILE_SINE, A, l, H, MG_SHAPE_SINE, MG_DECAY_LINEAR, 0);
  mg_averages av;
  double tl, kl;
  if (!run(&s, mu, lam, &av, &tl, &kl, "linear reference"))
    return;
  const double gH[] = {1e-1, 1e-2, 1e-3, 1e-4};
  double dprev = 0.0;
  int good = 1;
  printf("# sinh -> linear as g -> 0, rel. difference max(t, k):");
  for (int i = 0; i < 4; i++) {
    s.decay = MG_DECAY_SINH;
    s.decay_gamma = gH[i] / H;
    double t, k;
    if (!run(&s, mu, lam, &av, &t, &k, "sinh small g")) {
      good = 0;
      break;
    }
    double d = fmax(rel(t, tl), rel(k, kl));
    printf("  gH=%g %.3e", gH[i], d);
    /* d = d_lin (1 + O((gH)^2)): the difference must be below (gH)^2 and shrink like it. */
    if (!(d <= gH[i] * gH[i]) || (i > 0 && !(d <= dprev * 2e-2)))
      good = 0;
    dprev = d;
  }
  printf("\n");
  ok(good, "sinh decay tends to the linear decay as gamma -> 0, like (gamma H)^2");
}

static int msg_has(const char *msg, const char *key) { return strstr(msg, key) != NULL; }

static void expect_einval(const mg_surface *s, const char *key, const char *what)
{
  char msg[512] = "", msg2[512] = "";
  mg_averages av;
  int st = mg_surface_check(s, msg, sizeof msg);
  int st2 = mg_averages_compute(s, &av, msg2, sizeof msg2);
  int good = st == IC_EINVAL && st2 == IC_EINVAL && msg_has(msg, key) && msg_has(msg2, key);
  ok(good, "%s is rejected naming %s", what, key);
  printf("#   %s\n", msg);
}

static void test_validation(void)
{
  const double A = 1e-6, l = 1e-5, H = 1e-4;
  mg_surface good = surf(MG_PROFILE_SINE, A, l, H, MG_SHAPE_SINE, MG_DECAY_LINEAR, 0);
  char msg[512];
  ok(mg_surface_check(&good, msg, sizeof msg) == IC_OK && msg[0] == '\0',
     "a good sine surface passes the check");

  mg_surface s = good;
  s.amplitude = -1e-7;
  expect_einval(&s, "surface.amplitude", "A < 0");
  s.amplitude = NAN;
  expect_einval(&s, "surface.amplitude", "A = NaN");
  s = good;
  s.period = 0.0;
  expect_einval(&s, "surface.period", "l = 0 (sine profile)");
  s.period = -1e-5;
  expect_einval(&s, "surface.period", "l < 0");
  s.period = INFINITY;
  expect_einval(&s, "surface.period", "l = Inf");
  s = good;
  s.H = 1e-6;
  expect_einval(&s, "surface.H", "H <= 2A");
  {
    char m[512];
    mg_surface_check(&s, m, sizeof m);
    ok(strcmp(m, "surface.H = 1e-06 m: layer depth must exceed the profile's maximum 2e-06 m (2A)") ==
           0,
       "H <= 2A message says what is expected");
  }
  s.H = 2e-6;
  expect_einval(&s, "surface.H", "H = 2A exactly");
  s.profile = MG_PROFILE_TRIANGLE;
  expect_einval(&s, "surface.H", "H = 2A (triangle)");
  s = good;
  s.H = NAN;
  expect_einval(&s, "surface.H", "H = NaN");
  s.H = 0.0;
  expect_einval(&s, "surface.H", "H = 0");
  s = good;
  s.decay = MG_DECAY_SINH;
  s.decay_gamma = 0.0;
  expect_einval(&s, "surface.decay_gamma", "sinh decay, gamma = 0");
  s.decay_gamma = -3.0;
  expect_einval(&s, "surface.decay_gamma", "sinh decay, gamma < 0");
  s.decay_gamma = NAN;
  expect_einval(&s, "surface.decay_gamma", "sinh decay, gamma = NaN");
  s = good;
  s.profile = (mg_profile_kind)42;
  expect_einval(&s, "surface.profile", "unknown profile kind");

  /* Tables. */
  double par[2] = {A, l};
  mg_table t = table_sample(16, 0.0, l, f_sine_profile, par);
  s = surf(MG_PROFILE_TABLE, 0, 0, H, MG_SHAPE_SINE, MG_DECAY_LINEAR, 0);
  s.profile_table = &t;
  ok(mg_surface_check(&s, msg, sizeof msg) == IC_OK, "a good profile table passes (%s)", msg);
  s.period = l * (1.0 + 1e-11);
  ok(mg_surface_check(&s, msg, sizeof msg) == IC_OK,
     "surface.period within 1e-9 of the table's span is accepted (%s)", msg);
  s.period = 1.01 * l;
  expect_einval(&s, "surface.table", "profile table span != surface.period");
  s.period = 0.0;
  s.profile_table = NULL;
  expect_einval(&s, "surface.table", "profile = table without a table");
  s.profile_table = &t;
  s.H = 1.5e-6;
  expect_einval(&s, "surface.H", "profile table reaching H");

  mg_table bad = table_alloc(17);
  memcpy(bad.x, t.x, 17 * sizeof *t.x);
  memcpy(bad.y, t.y, 17 * sizeof *t.y);
  s.H = H;
  s.profile_table = &bad;
  bad.n = 4;
  bad.x[3] = l;
  bad.y[3] = bad.y[0];
  expect_einval(&s, "surface.table", "a table of 4 points");
  bad.n = 17;
  bad.x[3] = t.x[3];
  bad.y[3] = t.y[3];
  bad.x[5] = bad.x[4];
  expect_einval(&s, "surface.table", "a table with x not increasing");
  bad.x[5] = t.x[5];
  bad.y[16] = bad.y[0] + 1e-7;
  expect_einval(&s, "surface.table", "a table not closing the period");
  bad.y[16] = t.y[16];
  bad.y[7] = NAN;
  expect_einval(&s, "surface.table", "a table with NaN");
  bad.y[7] = t.y[7];

  /* The spline may overshoot its knots: knots at most 1, spline above 1 between two equal peaks. */
  mg_table peak = table_alloc(9);
  const double pv[9] = {0, 0, 0, 1, 1, 0, 0, 0, 0};
  for (int i = 0; i < 9; i++) {
    peak.x[i] = (double)i;
    peak.y[i] = pv[i];
  }
  s = surf(MG_PROFILE_TABLE, 0, 0, 1.0 + 1e-6, MG_SHAPE_SINE, MG_DECAY_LINEAR, 0);
  s.profile_table = &peak;
  expect_einval(&s, "surface.H", "H above every knot but below the spline's overshoot");
  s.H = 1.5;
  ok(mg_surface_check(&s, msg, sizeof msg) == IC_OK, "  ... and H = 1.5 above it passes (%s)",
     msg);

  /* Shape tables. */
  s = good;
  s.shape = MG_SHAPE_TABLE;
  s.shape_table = NULL;
  expect_einval(&s, "surface.shape_table", "shape = table without a table");
  s.shape_table = &bad;
  bad.n = 3;
  expect_einval(&s, "surface.shape_table", "a shape table of 3 points");
  bad.n = 17;
  mg_table ts = table_sample(16, 0.0, 2.0 * l, f_sine_shape, par);
  s.shape_table = &ts;
  expect_einval(&s, "surface.shape_table", "shape table span != surface.period");
  mg_table_free(&ts);
  mg_table_free(&bad);
  mg_table_free(&peak);
  mg_table_free(&t);
}

static void test_table_read(void)
{
  char msg[512], path[512];
  mg_table t;
  int st = read_text("# x1  h0\n"
                     "0    0.0   # first\n"
                     "\n"
                     "  1\t1.0\r\n"
                     "2 0.5e0\n"
                     "   # comment only\n"
                     "3 -1\n"
                     "4 0\n",
                     &t, msg, sizeof msg, path, sizeof path);
  ok(st == IC_OK && t.n == 5 && t.x[1] == 1.0 && t.y[2] == 0.5 && t.y[3] == -1.0 && t.x[4] == 4.0,
     "mg_table_read reads two columns with comments, blank lines, tabs and CRLF (%s)", msg);
  mg_table_free(&t);
  ok(t.x == NULL && t.n == 0, "mg_table_free resets the table");

  struct {
    const char *text, *expect_loc, *what;
  } bad[] = {
      {"0 0\n1 1\n2 x\n3 1\n4 0\n", ":3:", "a non-number"},
      {"0 0\n1 1 7\n2 1\n3 1\n4 0\n", ":2:", "a third column"},
      {"0 0\n1\n2 1\n3 1\n4 0\n", ":2:", "a missing value"},
      {"0 0\n1 1\n1 1\n3 1\n4 0\n", ":3:", "x not increasing"},
      {"0 0\n1 nan\n2 1\n3 1\n4 0\n", ":2:", "a NaN"},
      {"0 0\n1 1\n2 1e999\n3 1\n4 0\n", ":3:", "an overflowing number"},
      {"# c\n0 0\n1 1\n2 0\n", ":4:", "too few rows"},
      {"0 0\n1 1\n2 1\n3.5 1\n\n4 0.5\n", ":6:", "a last row not repeating the first (uneven samples)"},
      {"0;0\n1;1\n2;1\n3;1\n4;0\n", ":1:", "semicolon separators"},
      {"x h\n0 0\n1 1\nx h\n3 1\n4 0\n", ":4:", "a second header line"},
  };
  /* CSV (a comma between the columns, blanks around it) and one header line read the same. */
  st = read_text("# from a spreadsheet\nx1_m,h0_m\n0,0\n1, 1\n2 ,0.5\n3,-1\n4,0\n", &t, msg, sizeof msg,
                 path, sizeof path);
  ok(st == IC_OK && t.n == 5 && t.x[1] == 1.0 && t.y[2] == 0.5 && t.y[3] == -1.0 && t.x[4] == 4.0,
     "mg_table_read reads CSV with a header line (%s)", msg);
  mg_table_free(&t);
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    st = read_text(bad[i].text, &t, msg, sizeof msg, path, sizeof path);
    char loc[600];
    snprintf(loc, sizeof loc, "%s%s", path, bad[i].expect_loc);
    ok(st == IC_EINVAL && strncmp(msg, loc, strlen(loc)) == 0 && t.n == 0 && t.x == NULL,
       "mg_table_read rejects %s as \"path%s what\"", bad[i].what, bad[i].expect_loc);
    printf("#   %s\n", msg);
  }
  st = mg_table_read("/nonexistent/dir/table.dat", &t, msg, sizeof msg);
  ok(st == IC_EIO && strstr(msg, "/nonexistent/dir/table.dat"),
     "a missing file gives IC_EIO naming the path (%s)", msg);

  /* A table read from a file drives the computation like the analytic profile. */
  char text[8192];
  size_t off = 0;
  const double A = 1e-6, l = 1e-5;
  off += (size_t)snprintf(text + off, sizeof text - off, "# sine profile, 64 intervals\n");
  for (int i = 0; i <= 64; i++) {
    double x = l * i / 64.0, y = i == 64 ? 0.0 : A * (1.0 - cos(2.0 * M_PI * i / 64.0));
    off += (size_t)snprintf(text + off, sizeof text - off, "%.17g %.17g\n", x, y);
  }
  st = read_text(text, &t, msg, sizeof msg, path, sizeof path);
  if (ok(st == IC_OK && t.n == 65, "a 65-row table file is read (%s)", msg)) {
    mg_surface s = surf(MG_PROFILE_TABLE, 0, 0, 1e-4, MG_SHAPE_SINE, MG_DECAY_LINEAR, 0);
    s.profile_table = &t;
    mg_averages av;
    st = mg_averages_compute(&s, &av, msg, sizeof msg);
    expect e = sine_sine_linear(A, 1e-4);
    /* 64 intervals: the convergence test above gives ~1.3e-7 at this resolution. */
    ok(st == IC_OK && rel(av.a, e.a) < 1e-6 && rel(av.a_hp, e.a_hp) < 1e-6,
       "averages from the file table agree with the sine closed form (%.1e, %.1e)",
       rel(av.a, e.a), rel(av.a_hp, e.a_hp));
  }
  mg_table_free(&t);
}

int main(void)
{
  double mu, lam;
  lame(E_steel, nu_steel, &mu, &lam);
  test_closed_forms(mu, lam);
  test_check_case();
  test_period_independence(mu, lam);
  test_table_convergence(mu, lam);
  test_shape_function_of_profile(mu, lam);
  test_degenerate(mu, lam);
  test_sinh_limit(mu, lam);
  test_validation();
  test_table_read();
  printf("1..%d\n", n_test);
  if (n_fail)
    printf("# %d of %d tests failed\n", n_fail, n_test);
  return n_fail ? 1 : 0;
}
