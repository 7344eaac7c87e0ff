/* src/batch/batch.h — batch mode (batch.c): the one hook it needs in report.c. */
#ifndef IC_BATCH_H
#define IC_BATCH_H

#include <stdio.h>

#include "impcontact.h"


#endif
