/* bench/estimate-sim/collect-enriched.c — the level sequences behind the enriched scheme's
 * estimate (scheme/spectral.c: tail_order): lam and p*_max at n = 8..47 and the truth (the mapped
 * scheme at K = 192) for the stress matrix's cells in its range, the 24-scene grid, 400
 * log-uniform cells of alpha0 in 0.01..1e3, beta0 in 1e-3..10 and test_honesty's cells in
 * range; read by sim-enriched.py.  Built as collect-mapped.c is (its header). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "impcontact.h"
#include "level/solver.h"
static const size_t Ns[] = {8,11,15,19,23,27,31,35,39,43,47};
#define NN (sizeof Ns/sizeof *Ns)
static void cell(const char *tag, double a, double b) {
  ic_level L; double tl=NAN, tp=NAN, sm;
  if (!ic_level_init(&L, &ic_disc_mapped, 192, ic_punch_cylinder())) { if (!ic_level_solve_linear(&L,b,a)) { tl=L.x[L.m-1]; tp=ic_level_pressure_max(&L,&sm);} ic_level_free(&L); }
  printf("%s\t%.17g\t%.17g\t%.17g\t%.17g", tag, a, b, tl, tp);
  for (size_t i = 0; i < NN; i++) {
    double lam = NAN, pm = NAN;
    if (!ic_level_init(&L, &ic_disc_enriched, Ns[i], ic_punch_cylinder())) {
      if (ic_level_solve_linear(&L, b, a) == IC_OK) { lam = L.x[L.m-1]; pm = ic_level_pressure_max(&L, &sm); }
      ic_level_free(&L);
    }
    printf("\t%.17g\t%.17g", lam, pm);
  }
  printf("\n"); fflush(stdout);
}
int main(void) {
  static const double as[] = {1e-2,0.1,1,10,100,1000}, bs[] = {1e-3,1,10};
  for (int i=0;i<6;i++) for (int j=0;j<3;j++) cell("stress", as[i], bs[j]);
  static const double ga[] = {0.05,0.1,0.25,0.5,1,2}, gb[] = {0.5,1,2,5};
  for (int i=0;i<6;i++) for (int j=0;j<4;j++) cell("grid", ga[i], gb[j]);
  srand(777);
  for (int c=0;c<400;c++) { double a = pow(10.0,-2.0+5.0*rand()/(double)RAND_MAX), b = pow(10.0,-3.0+4.0*rand()/(double)RAND_MAX); cell("rand", a, b); }
  /* test_honesty's grid: alpha0 log-uniform [1e-3,1e2], beta0 [1e-2,1e3]; keep the enriched range */
  unsigned long long seed = 20261215ULL;
  for (int c=0;c<40;c++){ seed = seed*6364136223846793005ULL+1442695040888963407ULL; double u1=(double)(seed>>11)/9007199254740992.0; seed = seed*6364136223846793005ULL+1442695040888963407ULL; double u2=(double)(seed>>11)/9007199254740992.0; double a=pow(10.0,-3.0+5.0*u1), b=pow(10.0,-2.0+5.0*u2); if (a>=0.01 && b<=10) cell("honesty",a,b);}
  return 0;
}
