/* src/result/result.c — the result object: warnings, accessors, status words. */
#include "config.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "result/kind.h"
#include "result/result.h"
#include "util/util.h"

void ic_result_warn(ic_result *r, const char *fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  ic_warning_add(r->warnings, &r->nwarnings, IC_MAX_WARNINGS, buf);
}

void ic_result_free(ic_result *r) {
  if (!r) return;
  if (r->have_level) ic_level_free(&r->level);
  if (r->have_complete) ic_complete_free(&r->complete);
  if (r->kind && r->kind->release) r->kind->release(r);
  ic_plan_unref(r->plan);
  for (size_t i = 0; i < r->nwarnings; i++) free(r->warnings[i]);
  free(r);
}

const char *ic_result_message(const ic_result *r) { return r ? r->msg : "out of memory"; }

const char *ic_result_method(const ic_result *r) {
  if (!r || !r->kind) return "";
  return r->kind->method(r);
}

size_t ic_result_warning_count(const ic_result *r) { return r->nwarnings; }

const char *ic_result_warning(const ic_result *r, size_t i) {
  return i < r->nwarnings ? r->warnings[i] : NULL;
}

int ic_result_pressure(const ic_result *r, double s, double *p) {
  if (r->status) return r->status;
  *p = r->kind->pstar(r, s);
  return IC_OK;
}

const char *ic_strerror(int status) {
  switch (status) {
  case IC_OK: return "success";
  case IC_EINVAL: return "invalid input";
  case IC_ENOMEM: return "out of memory";
  case IC_EIO: return "input/output error";
  case IC_ENOCONV: return "iteration did not converge";
  case IC_ESING: return "singular or too ill-conditioned system";
  case IC_ETOL: return "requested tolerance not met";
  case IC_ENONFINITE: return "non-finite value (NaN or Inf) computed";
  case IC_EUNSUP: return "unsupported combination of options";
  case IC_ENOTFOUND: return "no such value";
  default: return "unknown error";
  }
}

int ic_status_is_input_error(int status) {
  return status == IC_EINVAL || status == IC_EIO || status == IC_EUNSUP;
}

const char *ic_version(void) { return PACKAGE_VERSION; }
