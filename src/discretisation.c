/* src/discretisation.c — allocation of a discretisation of any type. */
#include "config.h"

#include <string.h>

#include "discretisation.h"
#include "impcontact.h"

int ic_disc_init(ic_disc *d, const ic_disc_type *type, size_t n, const ic_punch *punch) {
  memset(d, 0, sizeof *d);
  if (n < type->n_min || n > type->n_max) return IC_EINVAL;
  /* Every scheme solves for a centred contact, where one of the end conditions
   * (25) is redundant; an asymmetric punch needs its centre as an unknown,
   * fixed by both (MATH §7).  The spectral schemes also keep only the even
   * half of the basis. */
  if (!ic_punch_symmetric(punch)) return IC_EUNSUP;
  d->punch = *punch;
  d->type = type;
  d->n = n;
  return type->init(d);
}

void ic_disc_release(ic_disc *d) {
  if (d->type && d->state) d->type->release(d);
  d->state = NULL;
}
