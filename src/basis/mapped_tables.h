/* src/basis/mapped_tables.h — the mapped scheme's tables that depend on nothing but its map
 * parameter (scheme/mapped.c: MAP_A), tabulated in mapped_tables.c so that a fresh process
 * neither computes them nor touches fresh pages for them.
 *
 * mapped_tables.c is generated: `tests/test_mapped_tables --write > src/basis/mapped_tables.c`
 * (make mapped-tables), from ic_mapped_inverse_tables and ic_mapped_cauchy_block; the
 * same program, run by make check, recomputes every table and compares. */
#ifndef IC_MAPPED_TABLES_H
#define IC_MAPPED_TABLES_H

#include <stddef.h>

#define IC_MAPPED_INV_CELLS 1024

/* The map parameter the tables were made for (scheme/mapped.c uses them only for its own). */
extern const double ic_mapped_table_a;
/* g(t) and g'(t) at t = j pi/(2 IC_MAPPED_INV_CELLS), g(pi/2) = pi/2 exactly: map_inverse's start. */
extern const double ic_mapped_inv_th[IC_MAPPED_INV_CELLS + 1], ic_mapped_inv_dg[IC_MAPPED_INV_CELLS + 1];

/* The Cauchy block of K (K x K, column k: cos((2k+1) t_i) + C_k(t_i)) for the K a ladder
 * starts from; the list ends with K = 0. */
typedef struct {
  size_t K;
  const double *block;
} ic_mapped_block;
extern const ic_mapped_block ic_mapped_blocks[];

/* What the tables hold, computed (scheme/mapped.c), and the scheme's map parameter. */
double ic_mapped_parameter(void);
void ic_mapped_inverse_tables(double *th, double *dg);
int ic_mapped_cauchy_block(size_t K, double *C);

#endif
