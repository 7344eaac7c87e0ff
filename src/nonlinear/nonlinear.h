/* src/nonlinear/nonlinear.h — what a nonlinear solve reports (no SUNDIALS header needed:
 * the result keeps it). */
#ifndef IC_NONLINEAR_H
#define IC_NONLINEAR_H

typedef struct {
  long nni, nli, npe, nfe, nje; /* KINSOL counters */
  double fnorm;
  int flag;
  int continuation_steps;  /* > 0 when Newton needed continuation in load */
  int bracket_iterations;
  int polished;            /* Newton stalled at rounding level; Brent finished it */
} ic_nonlinear_stats;

#endif
