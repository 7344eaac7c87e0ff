/* src/convergence.c — convergence study: n, estimate, true error and time per method. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "result.h"
#include "util.h"

int ic_convergence_write(const ic_scene *sc, FILE *f, ic_format format, char *msg, size_t msglen) {
  (void)sc, (void)f, (void)format;
  snprintf(msg, msglen, "--convergence is not implemented yet");
  return IC_EUNSUP;
}
