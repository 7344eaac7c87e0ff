/* tests/test_full.c — the full problem: KINSOL against Brent, convergence in n,
 * the shape of a0/a_H over the load range, and what one level's Newton solve costs. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "impcontact.h"
#include "disc/discretisation.h"
#include "level/solver.h"
#include "solve.h"
#include "tap.h"

/* One level of the full problem (the default scene's layer: alpha0 = Ahat/rho, beta0 = Bhat rho)
 * from the start rho; its answer, Newton iterations, kernel assemblies and factorisations. */
static int level_full(size_t n, int bracket, double *rho, long *nni, unsigned long *kernels,
                      unsigned long *factors) {
  const ic_scaling sc = {0.41125, 1.64093, 1.0};
  ic_level L;
  ic_nonlinear_stats stats = {0};
  char msg[256] = "";
  if (ic_level_init(&L, &ic_disc_enriched, n, ic_punch_cylinder())) return -1;
  int st = ic_level_solve_full(&L, &sc, bracket, rho, &stats, msg, sizeof msg);
  *nni = stats.nni, *kernels = L.kernels, *factors = L.factors;
  ic_level_free(&L);
  return st;
}

/* The cost of a level: a level that starts from the answer of the level before (as the ladder's
 * levels do) assembles the kernel twice (at the start, where the linear solve and the first J v
 * need it, and where Newton's one step lands) and factors once (the linear solve's factors of
 * A are the preconditioner's); the first level, from the Hertz width, factors once in its first
 * ten Newton iterations (the preconditioner is renewed every 10).  And the answers are Brent's. */
static void level_cost(void) {
  double r1 = 1.0, r2, rb = 1.0;
  long nni1, nni2, nb;
  unsigned long k1, f1, k2, f2, kb, fb;
  int s1 = level_full(19, 0, &r1, &nni1, &k1, &f1);
  r2 = r1;
  int s2 = level_full(23, 0, &r2, &nni2, &k2, &f2);
  int sb = level_full(23, 1, &rb, &nb, &kb, &fb);
  printf("# n = 19 from rho = 1: rho %.15f, %ld Newton, %lu assemblies, %lu factorisations\n", r1, nni1, k1, f1);
  printf("# n = 23 from n = 19's: rho %.15f, %ld Newton, %lu assemblies, %lu factorisations\n", r2, nni2, k2, f2);
  tap_ok(s1 == IC_OK && s2 == IC_OK && sb == IC_OK, "one level of the full problem solves (%d, %d, %d)", s1, s2, sb);
  tap_ok(f1 == 1 && nni1 <= 10 && k1 == (unsigned long)nni1 + 1,
         "the first level factors once in %ld Newton iterations and assembles once per residual (%lu, %lu)",
         nni1, f1, k1);
  tap_ok(f2 == 1 && k2 <= 2, "a level started from the level before factors once and assembles twice (%lu, %lu)",
         f2, k2);
  tap_rel(r2, rb, 1e-12, "that level's a0/a_H equals Brent's to 1e-12");
}

int main(void) {
  level_cost();
  ic_result *rk, *rb;
  const char *k[] = {"solver.tol", "1e-10", NULL};
  const char *b[] = {"solver.tol", "1e-10", "solver.nonlinear", "bracket", NULL};
  int sk = test_solve_default(k, &rk), sb = test_solve_default(b, &rb);
  tap_ok(sk == IC_OK && sb == IC_OK, "default scene solves by kinsol and bracket (%d, %d)", sk, sb);
  double ak = test_get(rk, "a0_over_aH"), ab = test_get(rb, "a0_over_aH");
  tap_rel(ak, ab, 1e-10, "default scene: a0/a_H by KINSOL equals Brent's to 1e-10");
  printf("# a0/a_H = %.15f (kinsol), %.15f (bracket), n = %g, estimate %.2e\n", ak, ab, test_get(rk, "n"),
         test_get(rk, "error_estimate.a0"));
  tap_ok(ak > 1.0, "default scene: a0 exceeds the Hertz width (%.6f)", ak);
  ic_result_free(rk);
  ic_result_free(rb);

  /* Loads 1e-2 .. 1e8 N/m all converge; a0/a_H -> 1 at both ends with one maximum between. */
  double loads[11], rho[11];
  int ok = 1, nl = 0;
  for (int e = -2; e <= 8; e++) {
    char P[32];
    snprintf(P, sizeof P, "1e%d", e);
    const char *s[] = {"load.P", P, NULL};
    ic_result *r;
    int st = test_solve_default(s, &r);
    loads[nl] = pow(10, e);
    rho[nl] = test_get(r, "a0_over_aH");
    printf("# P = %-6s a0/a_H = %.12f  n = %g  newton = %g\n", P, rho[nl], test_get(r, "n"),
           test_get(r, "kinsol.nonlinear_iterations"));
    if (st != IC_OK) ok = 0, printf("# %s\n", ic_result_message(r));
    ic_result_free(r);
    nl++;
  }
  tap_ok(ok, "loads 1e-2 .. 1e8 N/m all converge");
  int imax = 0;
  for (int i = 1; i < nl; i++)
    if (rho[i] > rho[imax]) imax = i;
  int rise = 1, fall = 1;
  for (int i = 1; i <= imax; i++) rise &= rho[i] >= rho[i - 1];
  for (int i = imax + 1; i < nl; i++) fall &= rho[i] <= rho[i - 1];
  tap_ok(imax > 0 && imax < nl - 1 && rise && fall, "a0/a_H rises to one maximum (P = %g) and falls", loads[imax]);
  tap_ok(fabs(rho[0] - 1) < 1e-2 && fabs(rho[nl - 1] - 1) < fabs(rho[imax] - 1) / 2,
         "a0/a_H tends to 1 at both ends (%.6f, %.6f; max %.6f)", rho[0], rho[nl - 1], rho[imax]);
  return tap_done();
}
