/* src/output/report.c — the last pipeline stage: a result's report, written from its record
 * (record.h) by the writer of the format asked for. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output/record.h"
#include "result/result.h"

int ic_result_write(const ic_result *r, FILE *f, ic_format format) {
  if (r->status) return r->status;
  const ic_writer *w = ic_writer_for(format);
  ic_record rec;
  if (ic_record_make(r, w->samples, &rec)) return IC_ENOMEM;
  w->report(f, &rec);
  ic_record_free(&rec);
  return ferror(f) ? IC_EIO : IC_OK;
}

/* Batch mode's output line: the --format=json report in one line, between the caller's
 * leading and trailing members (tail may be NULL; strings hold no newline: ic_json_string
 * escapes them). */
int ic_report_json_line(const ic_result *r, FILE *f, const char *lead, const char *tail) {
  if (r->status) return r->status;
  ic_record rec;
  if (ic_record_make(r, 0, &rec)) return IC_ENOMEM;
  size_t len = strlen(lead) + 4, tlen = (tail ? strlen(tail) : 0) + 8;
  char *open = malloc(len), *close = malloc(tlen);
  if (!open || !close) {
    free(open);
    free(close);
    ic_record_free(&rec);
    return IC_ENOMEM;
  }
  snprintf(open, len, "{%s, ", lead);
  snprintf(close, tlen, "%s%s}\n", tail ? ", " : "", tail ? tail : "");
  ic_json_report(f, &rec, &(ic_json_layout){open, ", ", close});
  free(open);
  free(close);
  ic_record_free(&rec);
  return ferror(f) ? IC_EIO : IC_OK;
}
