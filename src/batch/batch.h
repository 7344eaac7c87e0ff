/* src/batch/batch.h — batch mode (batch.c): the one hook it needs in report.c. */
#ifndef IC_BATCH_H
#define IC_BATCH_H

#include <stdio.h>

#include "impcontact.h"

/* The cores the calling thread may run on (its affinity mask), what jobs = 0 takes. */
long ic_batch_cores(void);

#endif
