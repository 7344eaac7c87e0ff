/* tests/test_continuation.c — the nonlinear driver's continuation (ic_continue,
 * kinsol_driver.h), which the full problem (in load) and the asymmetric contact (in the
 * layer's stiffness) share: on a model solve that converges only from a start close enough
 * (a radius of convergence r about the last solved t), the steps reach the end, halve back
 * from the last solved t, grow after successes, stop after max_halvings, and refuse a failure
 * at the start itself. */
#include "config.h"

#include <math.h>
#include <stdio.h>

#include "impcontact.h"
#include "nonlinear/kinsol_driver.h"
#include "tap.h"

typedef struct {
  double r;       /* converges when |t - solved| <= r */
  double solved;  /* the last solved t (the state a failed solve leaves) */
  int fail_at_start, calls, firsts;
  double trace[64];
} model;

static int model_solve(double t, int first, void *data) {
  model *m = data;
  if (m->calls < 64) m->trace[m->calls] = t;
  m->calls++;
  m->firsts += first;
  if (first) return m->fail_at_start ? IC_ENOCONV : (m->solved = t, IC_OK);
  if (fabs(t - m->solved) > m->r) return IC_ENOCONV;
  m->solved = t;
  return IC_OK;
}

int main(void) {
  /* the load's: from -4 to 0 by 1/2, no growth; everything converges: 9 solves */
  model m = {.r = 1.0};
  ic_continuation load = {.from = -4.0, .to = 0.0, .step = 0.5, .grow = 1.0, .max_halvings = 20};
  int steps, st = ic_continue(&load, model_solve, &m, &steps);
  tap_ok(st == IC_OK && steps == 9 && m.calls == 9 && m.firsts == 1 && m.trace[8] == 0.0,
         "load continuation, every step converging: -4, -3.5, ..., 0 (%d solves)", steps);

  /* a radius of 0.2: the first step 0.5 fails, halves to 0.25 (fails), 0.125 (converges),
   * then keeps 0.125 (no growth) to the end */
  m = (model){.r = 0.2};
  st = ic_continue(&load, model_solve, &m, &steps);
  tap_ok(st == IC_OK && m.trace[1] == -3.5 && m.trace[2] == -3.75 && m.trace[3] == -3.875 && m.trace[4] == -3.75,
         "a failed step halves back from the last solved t (-3.5, -3.75, -3.875, then on: %g %g %g %g)",
         m.trace[1], m.trace[2], m.trace[3], m.trace[4]);
  tap_ok(m.solved == 0.0 && steps == 3 + 32, "... and reaches the end at the halved step (%d solves)", steps);

  /* the layer's: 0 to 1 from 1/8 growing by 1.5; the increments 1/8, 3/16, 9/32, then
   * clamped onto 1 */
  ic_continuation layer = {.from = 0.0, .to = 1.0, .step = 0.125, .grow = 1.5, .max_halvings = 12};
  m = (model){.r = 1.0};
  st = ic_continue(&layer, model_solve, &m, &steps);
  double want[] = {0.0, 0.125, 0.3125, 0.59375, 1.0};
  int same = steps == 5;
  for (int i = 0; same && i < 5; i++) same = m.trace[i] == want[i];
  tap_ok(st == IC_OK && same, "layer continuation: steps grow by 1.5 and the last lands on 1 (%d solves)", steps);

  /* a radius too small for max_halvings: the failing status, after 12 halvings */
  m = (model){.r = 1e-6};
  st = ic_continue(&layer, model_solve, &m, &steps);
  tap_ok(st == IC_ENOCONV && steps == 1 + 1 + 12, "too many halvings: IC_ENOCONV after 12 (%d solves)", steps);

  /* a failure at the start ends it at once */
  m = (model){.r = 1.0, .fail_at_start = 1};
  st = ic_continue(&layer, model_solve, &m, &steps);
  tap_ok(st == IC_ENOCONV && steps == 1, "a failure at the start is final (%d solve)", steps);
  return tap_done();
}
