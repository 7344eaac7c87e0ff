/* src/problem/kind.h — the kinds of contact problem (their interface: result/kind.h).
 *
 *   centred     the contact (-a0, a0) of a symmetric punch: Hertz in closed form, or the
 *               plan's candidate schemes on their ladders (centred.c)
 *   asymmetric  a tilt or a moment: both ends and the centre as one system (asymmetric.c)
 *   complete    a flat with sharp corners: the contact is the flat, a0 = b (complete.c)
 *
 * The plan chooses the kind (ic_plan.kind); the pipeline calls solve, then finish, and
 * samples the pressure at the kind's abscissae. */
#ifndef IC_PROBLEM_KIND_H
#define IC_PROBLEM_KIND_H

#include "result/kind.h"

extern const ic_problem_kind ic_kind_centred, ic_kind_asymmetric, ic_kind_complete;

/* The centred contact's physical values after a solve (a0, P, P_H, p_max, the Hertz
 * and plane references): the asymmetric kind starts from them too. */
void ic_kind_centred_values(ic_result *r);
/* A solve that missed solver.tol (st = IC_ETOL) for a punch whose right-hand side is not
 * analytic: the message says why the schemes converge only algebraically. */
void ic_kind_rough_remark(ic_result *r, int st);
/* max p*, and x = s a0 (physical) or s: the centred kind's peak and abscissa. */
double ic_kind_centred_peak(const ic_result *r);
double ic_kind_centred_plane_pressure(const ic_result *r, double s);
double ic_kind_centred_abscissa(const ic_result *r, double s);

/* Complete contact's expansion (level/complete.h) on its climb: m = 8, 12, 16, 24, ... up to
 * n_max until both relative estimates (edge coefficient and centre pressure) meet tol; or the
 * fixed n_fixed (no estimate). */
int ic_complete_solve(double alpha0, double beta0, size_t n_fixed, size_t n_max, double tol,
                      ic_complete *out, char *msg, size_t len);

#endif
