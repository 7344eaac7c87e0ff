/* src/batch/batch.h — batch mode (batch.c): the one hook it needs in report.c. */
#ifndef IC_BATCH_H
#define IC_BATCH_H

#include <stdio.h>

#include "impcontact.h"

/* The --format=json report of a successful solve as one line: "{", lead (the
 * caller's first members, e.g. "\"id\": 7"), the report's members, "}\n". */
int ic_report_json_line(const ic_result *r, FILE *f, const char *lead, const char *tail);

/* The cores the calling thread may run on (its affinity mask), what jobs = 0 takes. */
long ic_batch_cores(void);

#endif
