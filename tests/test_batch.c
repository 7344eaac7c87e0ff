/* tests/test_batch.c — the batch API: ic_batch_run hands every set back once, in input
 * order, from the calling thread, with the answer of a lone ic_solve; it stops cleanly when
 * the iterator or the callback says so; ic_batch_jsonl and ic_batch_scan_output in memory.
 *
 * The sets alternate slow full-problem solves and closed-form Hertz lines (surface.profile =
 * none), so with several threads they finish out of order and the reorder buffer matters.
 */
#include "config.h"

#include <pthread.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "batch/batch.h"
#include "util/util.h"
#include "impcontact.h"
#include "tap.h"

#define NSETS 40

typedef struct {
  char id[16];
  const char *keys[3], *values[3];
  char load[32];
  size_t n;
  const char *error;
  int want_status; /* IC_OK or an input error */
  double lam;      /* from a lone ic_solve */
} set;

static set sets[NSETS];

static void make_sets(void) {
  for (int i = 0; i < NSETS; i++) {
    set *s = &sets[i];
    snprintf(s->id, sizeof s->id, "s%d", i);
    snprintf(s->load, sizeof s->load, "%g", 2e4 * (1 + i));
    s->keys[0] = "load.P", s->values[0] = s->load, s->n = 1;
    if (i % 2) s->keys[1] = "surface.profile", s->values[1] = "none", s->n = 2; /* Hertz: fast */
    s->want_status = IC_OK;
    if (i == 7) s->keys[1] = "load.PP", s->values[1] = "1", s->n = 2, s->want_status = IC_EINVAL;
    if (i == 12) s->error = "t:13: bad JSON", s->want_status = IC_EINVAL;
    if (i == 21) s->keys[0] = "material.nu", s->values[0] = "0.7", s->want_status = IC_EINVAL;
  }
}

typedef struct {
  size_t next, delivered, max_in_flight, stop_after, fail_at;
  int out_of_order, wrong_thread, wrong_id, wrong_status, wrong_value, in_callback, reentered;
  pthread_t caller;
} run_state;

static int next_set(void *data, ic_batch_item *it) {
  run_state *r = data;
  if (!pthread_equal(pthread_self(), r->caller)) r->wrong_thread++;
  if (r->fail_at && r->next == r->fail_at) return -1;
  if (r->next == NSETS) return 0;
  if (r->next - r->delivered + 1 > r->max_in_flight) r->max_in_flight = r->next - r->delivered + 1;
  set *s = &sets[r->next++];
  it->id = s->id;
  it->where = NULL;
  it->n = s->n;
  it->keys = s->keys;
  it->values = s->values;
  it->error = s->error;
  return 1;
}

static int got_result(void *data, const ic_batch_outcome *o) {
  run_state *r = data;
  if (r->in_callback++) r->reentered++;
  if (!pthread_equal(pthread_self(), r->caller)) r->wrong_thread++;
  if (o->index != r->delivered) r->out_of_order++;
  const set *s = &sets[o->index < NSETS ? o->index : 0];
  if (strcmp(o->id, s->id)) r->wrong_id++;
  if ((o->status == IC_OK) != (s->want_status == IC_OK) || (o->status && !o->message[0]) ||
      (o->status == IC_OK) != (o->result != NULL))
    r->wrong_status++;
  double lam;
  if (o->result && (ic_result_get(o->result, "lam", &lam) || memcmp(&lam, &s->lam, sizeof lam)))
    r->wrong_value++;
  r->delivered++;
  r->in_callback--;
  return r->stop_after && r->delivered == r->stop_after ? IC_EIO : IC_OK;
}

static ic_scene *base_scene(void) {
  ic_scene *sc = NULL;
  if (ic_scene_new(&sc) || ic_scene_load_default(sc)) exit(99);
  return sc;
}

static int run(const ic_scene *base, int jobs, size_t queue, run_state *r, char *msg, size_t len) {
  memset(r, 0, sizeof *r);
  r->caller = pthread_self();
  ic_batch_options opt = {.jobs = jobs, .queue = queue};
  return ic_batch_run(base, next_set, r, got_result, r, &opt, msg, len);
}

typedef struct {
  char *text;
  size_t len, calls, header;
} sink;

static int collect(void *data, const char *text, size_t len, const ic_batch_outcome *o) {
  sink *k = data;
  char *n = realloc(k->text, k->len + len + 1);
  if (!n) return IC_ENOMEM;
  memcpy(n + k->len, text, len);
  k->text = n, k->len += len, k->text[k->len] = '\0';
  k->calls++;
  if (!o) k->header++;
  return IC_OK;
}

/* jobs = 0 counts the cores of the affinity mask (taskset, a Slurm or cgroup cpuset), not the
 * machine's: pinned to one core, it is one. */
static void cores_of_the_mask(void) {
  cpu_set_t all, one;
  if (sched_getaffinity(0, sizeof all, &all) != 0) {
    tap_ok(1, "jobs = 0: # SKIP no affinity mask here");
    return;
  }
  int first = 0;
  while (first < CPU_SETSIZE && !CPU_ISSET(first, &all)) first++;
  CPU_ZERO(&one);
  CPU_SET(first, &one);
  long before = ic_available_cores();
  int pinned = sched_setaffinity(0, sizeof one, &one) == 0;
  long after = ic_available_cores();
  if (pinned) sched_setaffinity(0, sizeof all, &all);
  tap_ok(before == CPU_COUNT(&all) && (!pinned || after == 1),
         "jobs = 0: the affinity mask's cores (%ld of them; pinned to one core: %ld)", before, after);
}

int main(void) {
  (void)tap_rel;
  cores_of_the_mask();
  make_sets();
  ic_scene *base = base_scene();
  for (int i = 0; i < NSETS; i++) { /* the answers alone */
    ic_scene *c = base_scene();
    int st = IC_OK;
    for (size_t k = 0; k < sets[i].n && st == IC_OK; k++) st = ic_scene_set(c, sets[i].keys[k], sets[i].values[k]);
    ic_result *r = NULL;
    if (st == IC_OK && !sets[i].error && (st = ic_solve(c, &r)) == IC_OK) ic_result_get(r, "lam", &sets[i].lam);
    ic_result_free(r);
    ic_scene_free(c);
  }

  char msg[1024];
  const int jobs[] = {1, 2, 4, 0};
  for (size_t j = 0; j < sizeof jobs / sizeof *jobs; j++) {
    run_state r;
    int st = run(base, jobs[j], 0, &r, msg, sizeof msg);
    tap_ok(st == IC_OK && r.delivered == NSETS, "jobs %d: IC_OK, %zu of %d sets handed back (%s)", jobs[j],
           r.delivered, NSETS, msg);
    tap_ok(!r.out_of_order && !r.wrong_id, "jobs %d: in input order, ids passed back (%d out of order)",
           jobs[j], r.out_of_order);
    tap_ok(!r.wrong_thread && !r.reentered, "jobs %d: next and on_result only from the calling thread, "
           "one at a time", jobs[j]);
    tap_ok(!r.wrong_status, "jobs %d: the three bad sets fail with a message, the others succeed", jobs[j]);
    tap_ok(!r.wrong_value, "jobs %d: every lam bit-identical to a lone ic_solve", jobs[j]);
    if (jobs[j] == 4)
      tap_ok(r.max_in_flight <= 64, "jobs 4: at most 16 * jobs = 64 sets in flight (%zu)", r.max_in_flight);
  }
  run_state r;
  int st = run(base, 3, 5, &r, msg, sizeof msg);
  tap_ok(st == IC_OK && r.delivered == NSETS && !r.out_of_order && r.max_in_flight <= 5,
         "jobs 3, queue 5: all in order, at most 5 in flight (%zu)", r.max_in_flight);

  /* stopping */
  memset(&r, 0, sizeof r);
  r.caller = pthread_self();
  r.fail_at = 9;
  ic_batch_options o4 = {.jobs = 4};
  st = ic_batch_run(base, next_set, &r, got_result, &r, &o4, msg, sizeof msg);
  tap_ok(st == IC_EIO && msg[0] && r.delivered <= 9 && !r.out_of_order,
         "next returning -1: IC_EIO (%s), no set beyond it handed back (%zu)", msg, r.delivered);
  memset(&r, 0, sizeof r);
  r.caller = pthread_self();
  r.stop_after = 6;
  st = ic_batch_run(base, next_set, &r, got_result, &r, &o4, msg, sizeof msg);
  tap_ok(st == IC_EIO && r.delivered == 6, "on_result returning IC_EIO: the batch stops with it after 6 (%zu)",
         r.delivered);

  /* bad arguments */
  ic_batch_options bad = {.jobs = -2};
  tap_ok(ic_batch_run(base, next_set, &r, got_result, &r, &bad, msg, sizeof msg) == IC_EINVAL && msg[0],
         "jobs = -2: IC_EINVAL (%s)", msg);
  tap_ok(ic_batch_run(base, NULL, &r, got_result, &r, NULL, msg, sizeof msg) == IC_EINVAL, "next NULL: IC_EINVAL");
  ic_scene *sw = base_scene();
  ic_scene_add_sweep(sw, "load.P", "1e4,2e4");
  tap_ok(ic_batch_run(sw, next_set, &r, got_result, &r, NULL, msg, sizeof msg) == IC_EINVAL &&
         strstr(msg, "sweep"), "a base with sweep axes: IC_EINVAL (%s)", msg);
  ic_scene_free(sw);

  /* JSON Lines in memory, and scanning its output for resume */
  static const char in_text[] =
      "{\"id\": 1, \"load.P\": 5e4}\n"
      "{\"id\": \"two\", \"load.P\": \"1e5\", \"surface.profile\": \"none\"}\n"
      "{\"id\": 3, \"load.P\": }\n"
      "{\"load.P\": 2e5}\n";
  FILE *in = fmemopen((void *)in_text, sizeof in_text - 1, "r");
  sink k = {0};
  ic_batch_counts cnt;
  ic_batch_jsonl_options jo = {.jobs = 2, .format = IC_FORMAT_JSON};
  st = ic_batch_jsonl(base, in, "mem", collect, &k, &jo, &cnt, msg, sizeof msg);
  fclose(in);
  tap_ok(st == IC_OK && cnt.lines == 4 && cnt.solved == 3 && cnt.invalid == 1 && k.calls == 4 && !k.header,
         "ic_batch_jsonl: 4 lines, 3 solved, 1 invalid, 4 output lines");
  tap_ok(k.text && !strncmp(k.text, "{\"id\": 1, \"problem\": \"full\"", 27) && strstr(k.text, "\n{\"id\": \"two\", ") &&
         strstr(k.text, "\n{\"id\": 3, \"error\": \"mem:3: bad JSON: expected a value at column 21\", \"status\": 2}\n") &&
         strstr(k.text, "\n{\"id\": 4, \"problem\""), "ic_batch_jsonl: ids as given (or the line number), errors inline");
  if (k.text) {
    size_t full = k.len;
    char *torn = malloc(full + 20);
    memcpy(torn, k.text, full);
    memcpy(torn + full, "{\"id\": 5, \"proble", 17);
    FILE *prev = fmemopen(torn, full + 17, "r");
    ic_batch_idset *ids = NULL;
    long long keep = -1;
    st = ic_batch_scan_output(prev, &ids, &keep, msg, sizeof msg);
    fclose(prev);
    tap_ok(st == IC_OK && ic_batch_idset_count(ids) == 4 && keep == (long long)full,
           "ic_batch_scan_output: 4 ids, the torn fifth line cut (keep %lld of %zu)", keep, full);
    /* the same input again, skipping those: nothing left to do */
    in = fmemopen((void *)in_text, sizeof in_text - 1, "r");
    sink k2 = {0};
    jo.skip = ids;
    st = ic_batch_jsonl(base, in, "mem", collect, &k2, &jo, &cnt, msg, sizeof msg);
    fclose(in);
    tap_ok(st == IC_OK && cnt.skipped == 4 && k2.calls == 0, "ic_batch_jsonl with skip: all 4 skipped");
    ic_batch_idset_free(ids);
    free(k2.text);
    free(torn);
  }
  free(k.text);

  /* TSV: the header once */
  in = fmemopen((void *)in_text, sizeof in_text - 1, "r");
  sink t = {0};
  ic_batch_jsonl_options to = {.jobs = 1, .format = IC_FORMAT_TSV};
  st = ic_batch_jsonl(base, in, "mem", collect, &t, &to, &cnt, msg, sizeof msg);
  fclose(in);
  tap_ok(st == IC_OK && t.header == 1 && t.calls == 5 && t.text && !strncmp(t.text, "id\tstatus\terror\t", 16),
         "ic_batch_jsonl TSV: a header, then 4 rows");
  free(t.text);
  ic_scene_free(base);
  return tap_done();
}
