/* src/level/complete.h — complete contact of a flat punch with sharp corners (complete.c): the
 * contact is the flat |x| <= b, the pressure square-root singular at its corners. */
#ifndef IC_COMPLETE_H
#define IC_COMPLETE_H

#include <stddef.h>

/* A solved complete contact: p*(s) = (1/sqrt(1-s^2)) sum_q c[q] T_{2q}(s), s = x/b. */
typedef struct {
  double *c;
  size_t m;             /* modes (n in the outputs) */
  double edge, centre;  /* sum c (= lim sqrt(1-s^2) p*), p*(0) */
  int have_estimate;
  double est_edge, est_centre; /* relative */
} ic_complete;

/* The m coefficients c_0 = 1/pi, c_2, ..., c_{2m-2} by collocation at alpha0, beta0
 * (evaluated at a0 = b).  IC_ESING, IC_ENOCONV (quadrature), IC_ENOMEM. */
int ic_complete_coefficients(double alpha0, double beta0, size_t m, double *c);
double ic_complete_edge(const double *c, size_t m);
/* p*(s): 0 outside the contact, INFINITY at its corners. */
double ic_complete_pstar(const double *c, size_t m, double s);
void ic_complete_free(ic_complete *cc);

#endif
