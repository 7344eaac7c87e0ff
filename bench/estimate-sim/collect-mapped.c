/* bench/estimate-sim/collect-mapped.c — the level sequences behind the mapped scheme's
 * estimate (scheme/mapped.c: mapped_estimate, clean_regime): lam and p*_max of the simplified
 * problem at K = 4..192 for the stress matrix, the 24-scene grid, test_mapped's seeded grid
 * and 400 log-uniform cells, one TSV line per cell, read by sim-mapped.py.  Not built by
 * make: from a configured build tree,
 *   cc -O2 -std=c11 -Iinclude -Isrc bench/estimate-sim/collect-mapped.c .libs/libimpcontact.a \
 *     $(pkg-config --libs gsl) -lsundials_kinsol -lsundials_nvecserial -lumfpack -lm -pthread \
 *     -o collect-mapped && ./collect-mapped > mapped.tsv
 * (srand(12345): glibc's rand; another libc gives other random cells). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "impcontact.h"
#include "level/solver.h"
static const size_t Ks[] = {4,8,12,16,20,24,28,32,40,48,56,64,80,96,112,128,160,192};
#define NK (sizeof Ks/sizeof *Ks)
static void cell(const char *tag, double a, double b) {
  printf("%s\t%.17g\t%.17g", tag, a, b);
  for (size_t i = 0; i < NK; i++) {
    ic_level L; double lam = NAN, pm = NAN, sm;
    if (!ic_level_init(&L, &ic_disc_mapped, Ks[i], ic_punch_cylinder())) {
      if (ic_level_solve_linear(&L, b, a) == IC_OK) { lam = L.x[L.m-1]; pm = ic_level_pressure_max(&L, &sm); }
      ic_level_free(&L);
    }
    printf("\t%.17g\t%.17g", lam, pm);
  }
  printf("\n"); fflush(stdout);
}
int main(void) {
  static const double as[] = {1e-4,1e-3,1e-2,0.1,1,10,100,1000}, bs[] = {1e-3,1,1e2,1e4,1e5};
  for (int i=0;i<8;i++) for (int j=0;j<5;j++) cell("stress", as[i], bs[j]);
  static const double ga[] = {0.05,0.1,0.25,0.5,1,2}, gb[] = {0.5,1,2,5};
  for (int i=0;i<6;i++) for (int j=0;j<4;j++) cell("grid", ga[i], gb[j]);
  unsigned seed = 16;
  for (int c=0;c<24;c++) { seed = seed*1103515245u+12345u; double a = pow(10.0,-4.0+7.0*(double)(seed>>8&0xffff)/65535.0);
    seed = seed*1103515245u+12345u; double b = pow(10.0,-3.0+8.0*(double)(seed>>8&0xffff)/65535.0); cell("tmapped", a, b); }
  srand(12345);
  for (int c=0;c<400;c++) { double a = pow(10.0,-4.0+7.0*rand()/(double)RAND_MAX), b = pow(10.0,-3.0+8.0*rand()/(double)RAND_MAX); cell("rand", a, b); }
  return 0;
}
