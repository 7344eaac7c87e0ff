/* src/result/kind.h — the interface of a kind of contact problem, as a table (in the spirit
 * of FFTW's problem kinds): what the pipeline, the result and the reports ask of a kind
 * without knowing which it is.  The kinds themselves are in problem/ (problem/kind.h). */
#ifndef IC_RESULT_KIND_H
#define IC_RESULT_KIND_H

#include "result/result.h"

/* The groups of values a kind reports beside the common ones (output/record.c lists every
 * name for every result, present where its kind reports it). */
enum {
  IC_REPORTS_PEAK = 1 << 0,  /* max p*, p_max, its plane references and estimate */
  IC_REPORTS_EDGE = 1 << 1,  /* complete contact's edge coefficient and centre pressure */
  IC_REPORTS_ENDS = 1 << 2   /* both ends, the centre, the tilt and the moment */
};

typedef struct ic_problem_kind {
  const char *name;
  unsigned reports; /* IC_REPORTS_* */
  /* The discretised (or closed-form) solve: lam, rho, max p*, the estimates, n; the
   * message on failure. */
  int (*solve)(ic_result *r);
  /* After solve: a0, P, p_max and the plane-boundary references, in physical units where
   * the scene is physical (the layer's alpha0, beta0, kappa are set before). */
  int (*finish)(ic_result *r);
  /* x (m, or s in nondimensional scenes' units of a0) of the contact's s in [-1, 1] */
  double (*abscissa)(const ic_result *r, double s);
  /* the plane-boundary reference's pressure for the same load at the contact's s, in the
   * tables' units (Pa at the same x, or p* for nondimensional scenes) */
  double (*plane_pressure)(const ic_result *r, double s);
  /* The solution for the checks and the reports: p*(s) (0 outside the contact), at many s,
   * the right-hand side lam f(s) of the equation at any s (the gap beyond the contact), the
   * modes of the expansion (the density of the sign check's samples), and whether p* is even
   * by construction (the gap's side s < -1 is then the mirror of s > 1's).  The last four are
   * asked only of a discretised solution (ic_result.have_level). */
  double (*pstar)(const ic_result *r, double s);
  void (*pstar_many)(const ic_result *r, const double *s, double *p, size_t count);
  double (*gap_rhs)(const ic_result *r, double s);
  size_t (*modes)(const ic_result *r);
  int (*mirrored)(const ic_result *r);
  /* NULL, or frees the kind's own solution (ic_result.kind_solution) */
  void (*release)(ic_result *r);
  /* the value that stands for the peak, which must be finite: max p*, or complete
   * contact's edge coefficient (its p* is infinite at the corners) */
  double (*peak)(const ic_result *r);
  /* output.flat_layer's baseline means something for it (the centred full problem) */
  int flat_layer;
  /* NULL where the registry's schemes solve it (the convergence study compares them), else
   * why the study does not apply */
  const char *no_study;
  /* the method the reports name (ic_result_method) */
  const char *(*method)(const ic_result *r);
  /* what the reports call the contact (JSON "contact"), or NULL where they say nothing */
  const char *contact;
} ic_problem_kind;

#endif
