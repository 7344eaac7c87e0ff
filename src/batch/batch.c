/* src/batch/batch.c — batch mode: many override sets on one base scene, solved on threads, handed back in input order.
 *
 * Two layers.  ic_batch_run is the engine: a bounded ring of in-flight sets
 * (queue = 16 * jobs by default, capped) that the calling thread fills from the
 * caller's iterator and empties in input order (the ring is the reorder
 * buffer), while worker threads take the sets in order and solve each on a
 * fresh copy of the base scene.  Memory is bounded by the ring whatever the
 * length of the input.  ic_batch_jsonl puts JSON Lines on top: a streamed
 * line reader, a strict parser for one flat JSON object per line, ids (given
 * or the line number), duplicate ids, shards and the ids to skip on resume,
 * and one output line (or TSV row) per input line.
 *
 * No warm start between sets: each answer depends on its own line only, so
 * the output is the same for every number of threads and every shard.
 */
#include "config.h"

#include <errno.h>
#include <math.h>
#include <sched.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>
#include <unistd.h>

#include "batch/batch.h"
#include "output/record.h"
#include "result/result.h"
#include "util/util.h"

/* ================================================================ engine */

enum { SLOT_FREE = 0, SLOT_READY, SLOT_RUNNING, SLOT_DONE };

typedef struct {
  int state;
  size_t index;
  char *mem; /* one block: the item's strings and pointer arrays */
  const char *id, *where, *error;
  const char **keys, **values;
  size_t n;
  int status;
  ic_result *r;
  size_t worker; /* the thread that solved it: it frees the result too */
  char message[1200];
} slot;

typedef struct {
  const ic_scene *base;
  slot *slots;
  size_t q;
  size_t head, tail, take; /* next to hand back, next to fill, next to solve */
  size_t ndone;            /* slots solved and not yet handed back */
  size_t want;             /* the calling thread sleeps until the head and this many are done */
  int stop;
  /* Results handed back, waiting for the thread that made them to free them:
   * glibc gives each thread its own arena, and a free from another thread
   * takes that arena's lock, which the owner holds in every malloc of its
   * solve (two futex calls a set at two threads, most of the system time). */
  ic_result **spent; /* jobs lists of q */
  size_t *nspent;
  size_t nworkers;
  mtx_t mu;
  cnd_t work, done;
  long jobs; /* 1: no threads, each set solved by the calling thread when read */
  thrd_t *threads;
  struct worker_arg *args;
  long started;
} engine;

typedef struct worker_arg {
  engine *e;
  size_t id;
} worker_arg;

static size_t slen(const char *s) { return s ? strlen(s) + 1 : 0; }

static const char *put(char **p, const char *s) {
  if (!s) return NULL;
  size_t n = strlen(s) + 1;
  memcpy(*p, s, n);
  const char *r = *p;
  *p += n;
  return r;
}

/* Copy the item into the slot: the iterator's strings live only until its next call. */
static int slot_fill(slot *s, const ic_batch_item *it, size_t index) {
  size_t bytes = slen(it->id) + slen(it->where) + slen(it->error) + 2 * it->n * sizeof(char *);
  for (size_t i = 0; i < it->n; i++) bytes += slen(it->keys[i]) + slen(it->values[i]);
  char *mem = malloc(bytes + 1);
  if (!mem) return IC_ENOMEM;
  s->mem = mem;
  s->keys = (const char **)(void *)mem;
  s->values = s->keys + it->n;
  char *p = mem + 2 * it->n * sizeof(char *);
  s->id = put(&p, it->id);
  s->where = put(&p, it->where);
  s->error = put(&p, it->error);
  for (size_t i = 0; i < it->n; i++) {
    s->keys[i] = put(&p, it->keys[i] ? it->keys[i] : "");
    s->values[i] = put(&p, it->values[i] ? it->values[i] : "");
  }
  s->n = it->n;
  s->index = index;
  s->status = IC_OK;
  s->r = NULL;
  s->message[0] = '\0';
  return IC_OK;
}

static void slot_clear(slot *s) {
  free(s->mem);
  ic_result_free(s->r);
  memset(s, 0, sizeof *s);
}

/* A message of the line's solve names the line, once. */
static void slot_message(slot *s, const char *m) {
  if (!s->where || !strncmp(m, s->where, strlen(s->where)))
    snprintf(s->message, sizeof s->message, "%s", m);
  else
    snprintf(s->message, sizeof s->message, "%s: %s", s->where, m);
}

static void slot_solve(const ic_scene *base, slot *s) {
  if (s->error) {
    s->status = IC_EINVAL;
    snprintf(s->message, sizeof s->message, "%s", s->error);
    return;
  }
  ic_scene *c = NULL;
  int st = ic_scene_clone(base, &c);
  /* set as from FILE:LINE: messages, and later cross-key ones (plan.c), cite the line */
  for (size_t i = 0; i < s->n && st == IC_OK; i++) {
    st = ic_scene_set_origin(c, s->keys[i], s->values[i], s->where);
    if (st == IC_EINVAL) slot_message(s, ic_scene_message(c));
  }
  if (st == IC_OK) {
    /* the flat-layer baseline doubles a line's cost: only where the line or the base asks */
    st = ic_solve_hinted(c, NULL, NULL, &s->r);
    if (!st && s->r->plan->flat_layer_set) ic_solve_flat_layer(c, s->r);
    if (st) {
      slot_message(s, s->r ? ic_result_message(s->r) : ic_strerror(st));
      ic_result_free(s->r);
      s->r = NULL;
    }
  }
  if (st == IC_ENOMEM && !s->message[0]) slot_message(s, "out of memory");
  s->status = st;
  ic_scene_free(c);
}

static int worker(void *arg) {
  engine *e = ((worker_arg *)arg)->e;
  size_t me = ((worker_arg *)arg)->id;
  ic_result **mine = e->spent + me * e->q, *drop[64];
  mtx_lock(&e->mu);
  for (;;) {
    while (!e->stop && e->take == e->tail) cnd_wait(&e->work, &e->mu);
    if (e->stop) break;
    slot *s = &e->slots[e->take++ % e->q];
    s->state = SLOT_RUNNING;
    s->worker = me;
    size_t nd = e->nspent[me] < 64 ? e->nspent[me] : 64;
    e->nspent[me] -= nd;
    memcpy(drop, mine + e->nspent[me], nd * sizeof *drop);
    mtx_unlock(&e->mu);
    for (size_t i = 0; i < nd; i++) ic_result_free(drop[i]);
    slot_solve(e->base, s);
    mtx_lock(&e->mu);
    s->state = SLOT_DONE;
    e->ndone++;
    if (e->want && e->ndone >= e->want && e->slots[e->head % e->q].state == SLOT_DONE)
      cnd_signal(&e->done);
  }
  mtx_unlock(&e->mu);
  return 0;
}

static int hand_back(slot *s, ic_batch_result_fn on_result, void *data) {
  ic_batch_outcome o = {s->index, s->id, s->status, s->status ? NULL : s->r,
                        s->status ? s->message : ""};
  return on_result(data, &o);
}

/* The number of threads and the ring's depth that opt asks for. */
static int engine_size(const ic_batch_options *opt, long *jobs_out, size_t *q_out, char *msg,
                       size_t msglen) {
  long jobs = opt ? opt->jobs : 1;
  if (jobs < 0) {
    snprintf(msg, msglen, "ic_batch_run: jobs = %ld: expected 0 (available cores) or more", jobs);
    return IC_EINVAL;
  }
  if (jobs == 0) jobs = ic_available_cores();
  if (jobs > 1024) jobs = 1024;
  /* A deep ring keeps the workers busy behind a slow head and lets the
   * calling thread sleep through half of it; each queued result holds some
   * 0.3 MB, hence the cap. */
  size_t q = 16 * (size_t)jobs;
  if (q > 256) q = 2 * (size_t)jobs > 256 ? 2 * (size_t)jobs : 256;
  if (opt && opt->queue) q = opt->queue;
  if (q < (size_t)jobs) q = (size_t)jobs;
  *jobs_out = jobs;
  *q_out = jobs > 1 ? q : 1;
  return IC_OK;
}

/* Join the workers and free everything, the results still waiting included. */
static void engine_stop(engine *e) {
  if (e->jobs > 1) {
    mtx_lock(&e->mu);
    e->stop = 1;
    cnd_broadcast(&e->work);
    mtx_unlock(&e->mu);
    for (long i = 0; i < e->started; i++) thrd_join(e->threads[i], NULL);
    for (size_t w = 0; w < e->nworkers; w++)
      for (size_t i = 0; i < e->nspent[w]; i++) ic_result_free(e->spent[w * e->q + i]);
    cnd_destroy(&e->done);
    cnd_destroy(&e->work);
    mtx_destroy(&e->mu);
  }
  for (size_t i = 0; i < e->q; i++) slot_clear(&e->slots[i]);
  free(e->slots);
  free(e->threads);
  free(e->args);
  free(e->spent);
  free(e->nspent);
}

/* The ring and, for more than one job, the workers.  On failure nothing is left to free. */
static int engine_start(engine *e, char *msg, size_t msglen) {
  e->slots = calloc(e->q, sizeof *e->slots);
  if (!e->slots) return IC_ENOMEM;
  if (e->jobs == 1) return IC_OK;
  size_t jobs = (size_t)e->jobs;
  e->threads = calloc(jobs, sizeof *e->threads);
  e->args = calloc(jobs, sizeof *e->args);
  e->spent = calloc(jobs * e->q, sizeof *e->spent);
  e->nspent = calloc(jobs, sizeof *e->nspent);
  e->nworkers = jobs;
  if (!e->threads || !e->args || !e->spent || !e->nspent || mtx_init(&e->mu, mtx_plain) != thrd_success ||
      cnd_init(&e->work) != thrd_success || cnd_init(&e->done) != thrd_success) {
    free(e->threads), free(e->args), free(e->spent), free(e->nspent), free(e->slots);
    return IC_ENOMEM;
  }
  for (; e->started < e->jobs; e->started++) {
    e->args[e->started] = (worker_arg){e, (size_t)e->started};
    if (thrd_create(&e->threads[e->started], worker, &e->args[e->started]) != thrd_success) break;
  }
  if (e->started == 0) {
    snprintf(msg, msglen, "cannot start solver threads");
    engine_stop(e);
    return IC_ENOMEM;
  }
  return IC_OK;
}

/* How many sets at the head are solved, waiting for them only when the ring
 * is full or the input has ended (eof). */
static size_t engine_done_at_head(engine *e, int eof) {
  if (e->jobs == 1) return 1; /* the one slot, solved when read */
  mtx_lock(&e->mu);
  slot *h = &e->slots[e->head % e->q];
  if (eof || e->tail - e->head == e->q) {
    /* Sleep until half the ring is done, not just the head: one wake-up
     * per q/2 sets instead of one per set (a futex and an IPI each). */
    size_t f = e->tail - e->head;
    e->want = eof ? 1 : f / 2 > 0 ? f / 2 : 1;
    while (h->state != SLOT_DONE || e->ndone < e->want) cnd_wait(&e->done, &e->mu);
    e->want = 0;
  }
  size_t k = 0;
  while (e->head + k < e->tail && e->slots[(e->head + k) % e->q].state == SLOT_DONE) k++;
  mtx_unlock(&e->mu);
  return k;
}

/* Hand the k solved sets at the head back in order (up to the first whose
 * handler fails) and free their slots. */
static int engine_hand_back(engine *e, size_t k, ic_batch_result_fn on_result, void *result_data,
                            char *msg, size_t msglen) {
  int st = IC_OK;
  size_t i = 0;
  while (i < k && st == IC_OK) {
    st = hand_back(&e->slots[(e->head + i++) % e->q], on_result, result_data);
    if (st && !msg[0]) snprintf(msg, msglen, "the batch was stopped: %s", ic_strerror(st));
  }
  if (e->jobs > 1) {
    mtx_lock(&e->mu); /* the workers read head and ndone */
    for (size_t j = 0; j < i; j++) {
      slot *h = &e->slots[(e->head + j) % e->q];
      if (h->r && e->nspent[h->worker] < e->q) { /* (a list never holds more than q) */
        e->spent[h->worker * e->q + e->nspent[h->worker]++] = h->r;
        h->r = NULL;
      }
    }
    e->ndone -= i;
    e->head += i;
    mtx_unlock(&e->mu);
  } else
    e->head += i;
  /* the workers never touch slots behind the head: clear them unlocked */
  for (size_t j = i; j-- > 0;) slot_clear(&e->slots[(e->head - 1 - j) % e->q]);
  return st;
}

/* Read the next set into the ring's tail (and solve it there for one job);
 * the end of the input sets *eof. */
static int engine_feed(engine *e, ic_batch_next_fn next, void *next_data, int *eof, char *msg,
                       size_t msglen) {
  ic_batch_item it = {0};
  int k = next(next_data, &it);
  if (k == 0) {
    *eof = 1;
    return IC_OK;
  }
  if (k < 0) {
    if (!msg[0]) snprintf(msg, msglen, "the batch input failed");
    return IC_EIO;
  }
  slot *s = &e->slots[e->tail % e->q];
  if (slot_fill(s, &it, e->tail)) {
    snprintf(msg, msglen, "out of memory");
    return IC_ENOMEM;
  }
  if (e->jobs == 1) {
    slot_solve(e->base, s);
    s->state = SLOT_DONE;
    e->tail++;
  } else {
    mtx_lock(&e->mu);
    s->state = SLOT_READY;
    e->tail++;
    cnd_signal(&e->work);
    mtx_unlock(&e->mu);
  }
  return IC_OK;
}

int ic_batch_run(const ic_scene *base, ic_batch_next_fn next, void *next_data,
                 ic_batch_result_fn on_result, void *result_data, const ic_batch_options *opt,
                 char *msg, size_t msglen) {
  char dummy[1];
  if (!msg || !msglen) msg = dummy, msglen = sizeof dummy;
  msg[0] = '\0';
  if (!base || !next || !on_result) {
    snprintf(msg, msglen, "ic_batch_run: base, next and on_result must not be NULL");
    return IC_EINVAL;
  }
  if (base->nsweeps) {
    snprintf(msg, msglen, "the base scene of a batch has sweep axes (a batch line sets single values)");
    return IC_EINVAL;
  }
  engine e = {.base = base};
  int st = engine_size(opt, &e.jobs, &e.q, msg, msglen);
  if (st == IC_OK) st = engine_start(&e, msg, msglen);
  if (st) return st;
  int eof = 0;
  while (st == IC_OK) {
    /* Hand back the sets done at the head as soon as they are, so results
     * flow out even while the input is slow.  Otherwise read the next set. */
    if (e.head != e.tail) {
      size_t k = engine_done_at_head(&e, eof);
      if (k) {
        st = engine_hand_back(&e, k, on_result, result_data, msg, msglen);
        continue;
      }
    } else if (eof)
      break;
    st = engine_feed(&e, next, next_data, &eof, msg, msglen);
  }
  engine_stop(&e);
  return st;
}

/* ================================================================ ids */

/* Ids seen so far (duplicates) or done earlier (resume), as their canonical
 * JSON text, with how often each occurred.  This set is the one thing that
 * grows with the input, so whole-number ids (what generators write, and the
 * line numbers standing in for missing ids) that are dense enough take one
 * bit each; other ids (strings, sparse numbers) and repeated ones go to a
 * hash table, some 50 bytes each. */
typedef struct chunk {
  struct chunk *next;
  size_t used, cap;
  char data[];
} chunk;

typedef struct {
  uint64_t h;
  const char *s;
  size_t n; /* how often */
} id_entry;

struct ic_batch_idset {
  size_t cap, count; /* hash table: slots, entries */
  id_entry *t;
  chunk *arena;
  unsigned char *bits; /* whole numbers seen (once, or more: then also in t) */
  size_t nbytes, nbits_set;
};

static uint64_t hash(const char *s) {
  uint64_t h = 1469598103934665603u; /* FNV-1a */
  for (; *s; s++) h = (h ^ (unsigned char)*s) * 1099511628211u;
  return h;
}

static int ids_new(ic_batch_idset **out) {
  ic_batch_idset *d = calloc(1, sizeof *d);
  if (!d) return IC_ENOMEM;
  d->cap = 64;
  if (!(d->t = calloc(d->cap, sizeof *d->t))) {
    free(d);
    return IC_ENOMEM;
  }
  *out = d;
  return IC_OK;
}

void ic_batch_idset_free(ic_batch_idset *d) {
  if (!d) return;
  for (chunk *c = d->arena, *n; c; c = n) n = c->next, free(c);
  free(d->t);
  free(d->bits);
  free(d);
}

size_t ic_batch_idset_count(const ic_batch_idset *d) { return d ? d->nbits_set + d->count : 0; }

/* The id as a whole number 0 <= v < 2^40 written canonically ("7", not "07"
 * or "7.0"), else -1. */
static long long whole(const char *s) {
  if (!*s || (s[0] == '0' && s[1]) || strlen(s) > 12) return -1;
  long long v = 0;
  for (; *s; s++) {
    if (*s < '0' || *s > '9') return -1;
    v = 10 * v + (*s - '0');
  }
  return v < (1ll << 40) ? v : -1;
}

static id_entry *table_find(const ic_batch_idset *d, const char *s, uint64_t h) {
  for (size_t i = h & (d->cap - 1); d->t[i].s; i = (i + 1) & (d->cap - 1))
    if (d->t[i].h == h && !strcmp(d->t[i].s, s)) return &d->t[i];
  return NULL;
}

static int bit_get(const ic_batch_idset *d, long long v) {
  return v >= 0 && (size_t)(v >> 3) < d->nbytes && (d->bits[v >> 3] >> (v & 7) & 1);
}

/* How often s occurred (0: never). */
static size_t ids_find(const ic_batch_idset *d, const char *s) {
  if (!d) return 0;
  id_entry *e = table_find(d, s, hash(s));
  if (e) return e->n;
  return bit_get(d, whole(s)) ? 1 : 0;
}

static id_entry *table_add(ic_batch_idset *d, const char *s, uint64_t h, size_t n) {
  if (2 * (d->count + 1) > d->cap) {
    size_t nc = 2 * d->cap;
    id_entry *nt = calloc(nc, sizeof *nt);
    if (!nt) return NULL;
    for (size_t i = 0; i < d->cap; i++)
      if (d->t[i].s) {
        size_t j = d->t[i].h & (nc - 1);
        while (nt[j].s) j = (j + 1) & (nc - 1);
        nt[j] = d->t[i];
      }
    free(d->t);
    d->t = nt, d->cap = nc;
  }
  size_t len = strlen(s) + 1;
  if (!d->arena || d->arena->used + len > d->arena->cap) {
    size_t cap = len > 16384 ? len : 16384;
    chunk *c = malloc(sizeof *c + cap);
    if (!c) return NULL;
    c->next = d->arena, c->used = 0, c->cap = cap;
    d->arena = c;
  }
  char *copy = d->arena->data + d->arena->used;
  memcpy(copy, s, len);
  d->arena->used += len;
  size_t i = h & (d->cap - 1);
  while (d->t[i].s) i = (i + 1) & (d->cap - 1);
  d->t[i].h = h, d->t[i].s = copy, d->t[i].n = n;
  d->count++;
  return &d->t[i];
}

/* Count one more occurrence of s; the new count, or 0 when out of memory. */
static size_t ids_add(ic_batch_idset *d, const char *s) {
  uint64_t h = hash(s);
  id_entry *e = table_find(d, s, h);
  if (e) return ++e->n;
  long long v = whole(s);
  if (bit_get(d, v)) return table_add(d, s, h, 2) ? 2 : 0; /* the second time */
  /* the bitmap stays under 64 KiB plus a byte per id seen: sparse ids go to the table */
  if (v >= 0 && (size_t)(v >> 3) < 65536 + (d->nbits_set + d->count)) {
    size_t need = (size_t)(v >> 3) + 1;
    if (need > d->nbytes) {
      size_t nb = d->nbytes ? d->nbytes : 4096;
      while (nb < need) nb *= 2;
      unsigned char *bits = realloc(d->bits, nb);
      if (!bits) return 0;
      memset(bits + d->nbytes, 0, nb - d->nbytes);
      d->bits = bits, d->nbytes = nb;
    }
    d->bits[v >> 3] |= (unsigned char)(1u << (v & 7));
    d->nbits_set++;
    return 1;
  }
  return table_add(d, s, h, 1) ? 1 : 0;
}

/* ================================================================ JSON */


enum { V_STRING, V_NUMBER, V_TRUE, V_FALSE, V_NULL };

#define MAX_MEMBERS 512

typedef struct {
  size_t n;
  char *key[MAX_MEMBERS];
  char *val[MAX_MEMBERS]; /* decoded string or the number's literal text */
  int kind[MAX_MEMBERS];
  char *buf; /* decoded strings */
  size_t cap;
} jobject;

typedef struct {
  const char *s;
  size_t len, pos;
  char *out; /* next free byte of the decoding buffer */
  char *err;
  size_t errlen;
} jparser;

static int jfail(jparser *p, const char *what) {
  snprintf(p->err, p->errlen, "bad JSON: %s at column %zu", what, p->pos + 1);
  return -1;
}

static void jws(jparser *p) {
  while (p->pos < p->len && (p->s[p->pos] == ' ' || p->s[p->pos] == '\t' || p->s[p->pos] == '\r' ||
                             p->s[p->pos] == '\n'))
    p->pos++;
}

static int hex4(const char *s, unsigned *v) {
  *v = 0;
  for (int i = 0; i < 4; i++) {
    char c = s[i];
    *v <<= 4;
    if (c >= '0' && c <= '9') *v |= (unsigned)(c - '0');
    else if (c >= 'a' && c <= 'f') *v |= (unsigned)(c - 'a' + 10);
    else if (c >= 'A' && c <= 'F') *v |= (unsigned)(c - 'A' + 10);
    else return -1;
  }
  return 0;
}

static void utf8(char **o, unsigned cp) {
  char *q = *o;
  if (cp < 0x80) *q++ = (char)cp;
  else if (cp < 0x800) *q++ = (char)(0xc0 | cp >> 6), *q++ = (char)(0x80 | (cp & 0x3f));
  else if (cp < 0x10000)
    *q++ = (char)(0xe0 | cp >> 12), *q++ = (char)(0x80 | ((cp >> 6) & 0x3f)), *q++ = (char)(0x80 | (cp & 0x3f));
  else
    *q++ = (char)(0xf0 | cp >> 18), *q++ = (char)(0x80 | ((cp >> 12) & 0x3f)),
    *q++ = (char)(0x80 | ((cp >> 6) & 0x3f)), *q++ = (char)(0x80 | (cp & 0x3f));
  *o = q;
}

/* A string at p->pos (the opening quote), decoded into p->out. */
static int jstring(jparser *p, char **val) {
  char *o = p->out;
  *val = o;
  p->pos++;
  for (;;) {
    if (p->pos >= p->len) return jfail(p, "unterminated string");
    unsigned char c = (unsigned char)p->s[p->pos];
    if (c == '"') break;
    if (c < 0x20) return jfail(p, "control character in a string");
    if (c != '\\') {
      *o++ = (char)c;
      p->pos++;
      continue;
    }
    if (p->pos + 1 >= p->len) return jfail(p, "unterminated string");
    char e = p->s[p->pos + 1];
    p->pos += 2;
    switch (e) {
    case '"': *o++ = '"'; break;
    case '\\': *o++ = '\\'; break;
    case '/': *o++ = '/'; break;
    case 'b': *o++ = '\b'; break;
    case 'f': *o++ = '\f'; break;
    case 'n': *o++ = '\n'; break;
    case 'r': *o++ = '\r'; break;
    case 't': *o++ = '\t'; break;
    case 'u': {
      unsigned cp, lo;
      if (p->pos + 4 > p->len || hex4(p->s + p->pos, &cp))
        return jfail(p, "\\u needs four hex digits");
      p->pos += 4;
      if (cp >= 0xdc00 && cp <= 0xdfff)
        return jfail(p, "lone low surrogate \\u escape");
      if (cp >= 0xd800 && cp <= 0xdbff) {
        if (p->pos + 6 > p->len || p->s[p->pos] != '\\' || p->s[p->pos + 1] != 'u' ||
            hex4(p->s + p->pos + 2, &lo) || lo < 0xdc00 || lo > 0xdfff)
          return jfail(p, "high surrogate \\u escape without its low half");
        p->pos += 6;
        cp = 0x10000 + ((cp - 0xd800) << 10) + (lo - 0xdc00);
      }
      if (cp == 0) return jfail(p, "\\u0000 (NUL) in a string");
      utf8(&o, cp);
      break;
    }
    default: return jfail(p, "unknown escape");
    }
  }
  p->pos++;
  *o++ = '\0';
  p->out = o;
  return 0;
}

/* A number by JSON's grammar; its text is copied as written. */
static int jnumber(jparser *p, char **val) {
  const char *s = p->s;
  size_t i = p->pos, n = p->len;
  if (i < n && s[i] == '-') i++;
  if (i < n && s[i] == '0') i++;
  else if (i < n && s[i] >= '1' && s[i] <= '9')
    while (i < n && s[i] >= '0' && s[i] <= '9') i++;
  else return jfail(p, "expected a value");
  if (i < n && s[i] == '.') {
    i++;
    if (!(i < n && s[i] >= '0' && s[i] <= '9')) return jfail(p, "bad number");
    while (i < n && s[i] >= '0' && s[i] <= '9') i++;
  }
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    i++;
    if (i < n && (s[i] == '+' || s[i] == '-')) i++;
    if (!(i < n && s[i] >= '0' && s[i] <= '9')) return jfail(p, "bad number");
    while (i < n && s[i] >= '0' && s[i] <= '9') i++;
  }
  *val = p->out;
  memcpy(p->out, s + p->pos, i - p->pos);
  p->out += i - p->pos;
  *p->out++ = '\0';
  p->pos = i;
  return 0;
}

static int word(jparser *p, const char *w) {
  size_t n = strlen(w);
  if (p->pos + n <= p->len && !memcmp(p->s + p->pos, w, n)) {
    p->pos += n;
    return 1;
  }
  return 0;
}

/* Is the text valid UTF-8 (no overlong forms, no surrogates)? */
static int valid_utf8(const unsigned char *s, size_t n) {
  for (size_t i = 0; i < n;) {
    unsigned c = s[i];
    size_t k = c < 0x80 ? 0 : (c & 0xe0) == 0xc0 ? 1 : (c & 0xf0) == 0xe0 ? 2 : (c & 0xf8) == 0xf0 ? 3 : 9;
    if (k == 9 || i + k >= n) return 0;
    unsigned cp = k == 0 ? c : k == 1 ? c & 0x1f : k == 2 ? c & 0x0f : c & 0x07;
    for (size_t j = 1; j <= k; j++) {
      if ((s[i + j] & 0xc0) != 0x80) return 0;
      cp = cp << 6 | (s[i + j] & 0x3f);
    }
    if ((k == 1 && cp < 0x80) || (k == 2 && cp < 0x800) || (k == 3 && (cp < 0x10000 || cp > 0x10ffff)) ||
        (cp >= 0xd800 && cp <= 0xdfff))
      return 0;
    i += k + 1;
  }
  return 1;
}

/* One flat object per line: strict JSON, members of string, number, true,
 * false or null; duplicate keys are an error.  0 or -1 with err set. */
static int parse_object(const char *s, size_t len, jobject *o, char *err, size_t errlen) {
  o->n = 0;
  if (o->cap < 2 * len + 16) {
    char *nb = realloc(o->buf, 2 * len + 16);
    if (!nb) {
      snprintf(err, errlen, "out of memory");
      return -1;
    }
    o->buf = nb, o->cap = 2 * len + 16;
  }
  jparser p = {s, len, 0, o->buf, err, errlen};
  if (!valid_utf8((const unsigned char *)s, len)) return (snprintf(err, errlen, "bad JSON: not valid UTF-8"), -1);
  jws(&p);
  if (p.pos == p.len) return (snprintf(err, errlen, "empty line"), -1);
  if (s[p.pos] != '{') return jfail(&p, "expected an object '{'");
  p.pos++;
  jws(&p);
  if (p.pos < p.len && s[p.pos] == '}') p.pos++;
  else
    for (;;) {
      jws(&p);
      if (p.pos >= p.len || s[p.pos] != '"')
        return jfail(&p, "expected a key in double quotes");
      if (o->n == MAX_MEMBERS) return (snprintf(err, errlen, "more than %d members", MAX_MEMBERS), -1);
      char *key, *val = NULL;
      if (jstring(&p, &key)) return -1;
      jws(&p);
      if (p.pos >= p.len || s[p.pos] != ':') return jfail(&p, "expected ':'");
      p.pos++;
      jws(&p);
      int kind;
      char c = p.pos < p.len ? s[p.pos] : '\0';
      if (c == '"') {
        kind = V_STRING;
        if (jstring(&p, &val)) return -1;
      } else if (c == '{' || c == '[') {
        snprintf(err, errlen, "%s: nested %s are not supported (a value is a number or a string)", key,
                 c == '{' ? "objects" : "arrays");
        return -1;
      } else if (word(&p, "true")) kind = V_TRUE;
      else if (word(&p, "false")) kind = V_FALSE;
      else if (word(&p, "null")) kind = V_NULL;
      else {
        kind = V_NUMBER;
        if (jnumber(&p, &val)) return -1;
      }
      for (size_t i = 0; i < o->n; i++)
        if (!strcmp(o->key[i], key)) {
          snprintf(err, errlen, "%s: duplicate key", key);
          return -1;
        }
      o->key[o->n] = key, o->val[o->n] = val, o->kind[o->n] = kind;
      o->n++;
      jws(&p);
      if (p.pos < p.len && s[p.pos] == ',') {
        p.pos++;
        continue;
      }
      if (p.pos < p.len && s[p.pos] == '}') {
        p.pos++;
        break;
      }
      return jfail(&p, "expected ',' or '}'");
    }
  jws(&p);
  if (p.pos != p.len) return jfail(&p, "text after the object");
  return 0;
}

/* The canonical text of an id member: a number as written, a string re-encoded. */
static int id_text(const jobject *o, size_t i, char *out, size_t outlen, char *err, size_t errlen) {
  int too_long = 0;
  if (o->kind[i] == V_NUMBER) {
    too_long = strlen(o->val[i]) + 1 > outlen - 1;
    snprintf(out, outlen, "%s", o->val[i]);
  } else if (o->kind[i] == V_STRING) {
    size_t k = 0;
    const char *c = o->val[i];
    out[k++] = '"';
    for (; *c && k + 8 < outlen; c++) {
      unsigned char u = (unsigned char)*c;
      if (u == '"' || u == '\\') out[k++] = '\\', out[k++] = (char)u;
      else if (u < 0x20) k += (size_t)snprintf(out + k, outlen - k, "\\u%04x", u);
      else out[k++] = (char)u;
    }
    out[k++] = '"';
    out[k] = '\0';
    too_long = *c != '\0';
  } else {
    snprintf(err, errlen, "id: expected a number or a string");
    return -1;
  }
  if (too_long) {
    snprintf(err, errlen, "id: longer than %zu characters", outlen - 10);
    return -1;
  }
  return 0;
}

/* ========================================================== line reader */

#define LINE_MAX_BYTES (1u << 20)

typedef struct {
  FILE *f;
  char *buf;
  size_t cap, len;
  int too_long, nul, complete; /* complete: ended by a newline */
} reader;

/* Next line into r->buf (without its newline); 0 at the end, -1 on a read error. */
static int read_line(reader *r) {
  r->len = 0, r->too_long = r->nul = r->complete = 0;
  int c, any = 0;
  while ((c = getc_unlocked(r->f)) != EOF) {
    any = 1;
    if (c == '\n') {
      r->complete = 1;
      break;
    }
    if (c == '\0') r->nul = 1;
    if (r->len >= LINE_MAX_BYTES) {
      r->too_long = 1; /* keep reading to the newline, storing nothing: memory stays bounded */
      continue;
    }
    if (r->len + 1 >= r->cap) {
      size_t nc = r->cap ? 2 * r->cap : 4096;
      char *nb = realloc(r->buf, nc);
      if (!nb) return -1;
      r->buf = nb, r->cap = nc;
    }
    r->buf[r->len++] = (char)c;
  }
  if (ferror(r->f)) return -1;
  if (!any) return 0;
  if (!r->buf && !(r->buf = malloc(r->cap = 64))) return -1;
  r->buf[r->len] = '\0';
  return 1;
}

/* ======================================================== JSON Lines */

#define ID_MAX 256

typedef struct {
  /* input */
  reader rd;
  const char *name;
  const ic_batch_jsonl_options *opt;
  size_t line;
  jobject obj;
  ic_batch_idset *seen, *taken; /* ids of all lines; of skipped ones */
  char id[ID_MAX + 2], where[600], error[1200];
  const char *keys[MAX_MEMBERS], *vals[MAX_MEMBERS];
  /* each handed-out line's overrides as a JSON object (NULL for a line that did not parse),
   * until its outcome echoes them: outcomes come in input order, so a queue */
  char **inputs;
  size_t in_head, in_tail, in_cap;
  /* output */
  ic_batch_write_fn write;
  void *write_data;
  ic_batch_counts *counts;
  char *out;
  size_t outlen;
  FILE *mem;
  int io_error;
  char *msg;
  size_t msglen;
} jsonl;

/* The line's overrides (all members but the id) as one JSON object, values as given. */
static char *inputs_json(const jobject *o, size_t idm) {
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  if (!f) return NULL;
  fputc('{', f);
  for (size_t i = 0, k = 0; i < o->n; i++) {
    if (i == idm) continue;
    fputs(k++ ? ", " : "", f);
    ic_json_string(f, o->key[i]);
    fputs(": ", f);
    switch (o->kind[i]) {
    case V_STRING: ic_json_string(f, o->val[i]); break;
    case V_NUMBER: fputs(o->val[i], f); break;
    case V_TRUE: fputs("true", f); break;
    case V_FALSE: fputs("false", f); break;
    default: fputs("null", f); break;
    }
  }
  fputc('}', f);
  if (fclose(f)) {
    free(buf);
    return NULL;
  }
  return buf;
}

/* Queue the echo of a handed-out line (text may be NULL: nothing to echo). */
static int inputs_push(jsonl *j, char *text) {
  if (j->in_tail == j->in_cap) {
    if (j->in_head > 0) { /* slide the live part down before growing */
      memmove(j->inputs, j->inputs + j->in_head, (j->in_tail - j->in_head) * sizeof *j->inputs);
      j->in_tail -= j->in_head, j->in_head = 0;
    }
    if (j->in_tail == j->in_cap) {
      size_t cap = j->in_cap ? 2 * j->in_cap : 64;
      char **q = realloc(j->inputs, cap * sizeof *q);
      if (!q) return -1;
      j->inputs = q, j->in_cap = cap;
    }
  }
  j->inputs[j->in_tail++] = text;
  return 0;
}

static char *inputs_pop(jsonl *j) { return j->in_head < j->in_tail ? j->inputs[j->in_head++] : NULL; }

/* The line's members but the id as the item's overrides (true/false as words); a null value
 * makes the line an error. */
static void line_overrides(jsonl *j, size_t idm, ic_batch_item *it) {
  size_t n = 0;
  for (size_t i = 0; i < j->obj.n; i++) {
    if (i == idm) continue;
    const char *v = j->obj.val[i];
    switch (j->obj.kind[i]) {
    case V_TRUE: v = "true"; break;
    case V_FALSE: v = "false"; break;
    case V_NULL:
      snprintf(j->error, sizeof j->error, "%s: %s = null: not a value (leave the key out to keep "
               "the scene's value)", j->where, j->obj.key[i]);
      it->error = j->error;
      return;
    default: break;
    }
    j->keys[n] = j->obj.key[i];
    j->vals[n++] = v;
  }
  it->n = n;
  it->keys = j->keys;
  it->values = j->vals;
}

static int jsonl_next(void *data, ic_batch_item *it) {
  jsonl *j = data;
  for (;;) {
    int k = read_line(&j->rd);
    if (k < 0) {
      snprintf(j->msg, j->msglen, "%s: %s", j->name, ferror(j->rd.f) ? strerror(errno) : "out of memory");
      return -1;
    }
    if (k == 0) return 0;
    j->line++;
    j->counts->lines++;
    const ic_batch_jsonl_options *o = j->opt;
    /* Every line is parsed for its id, also those of other shards: a duplicate
     * id is then the same error in every shard as in the unsharded run. */
    char err[900] = "";
    int bad = 0;
    size_t idm = SIZE_MAX;
    if (j->rd.too_long)
      snprintf(err, sizeof err, "line longer than %u bytes", LINE_MAX_BYTES), bad = 1;
    else if (j->rd.nul)
      snprintf(err, sizeof err, "NUL byte in the line"), bad = 1;
    else if (parse_object(j->rd.buf, j->rd.len, &j->obj, err, sizeof err))
      bad = 1;
    for (size_t i = 0; !bad && i < j->obj.n; i++)
      if (!strcmp(j->obj.key[i], "id")) idm = i;
    /* Without a usable id the line number stands in, so every line has one. */
    snprintf(j->id, sizeof j->id, "%zu", j->line);
    if (!bad && idm != SIZE_MAX && id_text(&j->obj, idm, j->id, sizeof j->id, err, sizeof err)) {
      bad = 1;
      snprintf(j->id, sizeof j->id, "%zu", j->line);
    }
    size_t times = ids_add(j->seen, j->id);
    if (!times) {
      snprintf(j->msg, j->msglen, "out of memory");
      return -1;
    }
    if (o->shard_n && (j->line - 1) % o->shard_n != o->shard_k - 1) continue;
    /* Resume: the earlier output holds each id as often as the lines with it
     * that were done (a duplicate's error line included); skip that many. */
    size_t done = ids_find(o->skip, j->id);
    if (done) {
      size_t t = ids_add(j->taken, j->id);
      if (!t) {
        snprintf(j->msg, j->msglen, "out of memory");
        return -1;
      }
      if (t <= done) {
        j->counts->skipped++;
        continue;
      }
    }
    if (!bad && times > 1)
      snprintf(err, sizeof err, "duplicate id %s (an earlier line has it)", j->id), bad = 1;
    snprintf(j->where, sizeof j->where, "%s:%zu", j->name, j->line);
    char *echo = bad ? NULL : inputs_json(&j->obj, idm);
    if ((!bad && !echo) || inputs_push(j, echo)) {
      free(echo);
      snprintf(j->msg, j->msglen, "out of memory");
      return -1;
    }
    memset(it, 0, sizeof *it);
    it->id = j->id;
    it->where = j->where;
    if (bad) {
      snprintf(j->error, sizeof j->error, "%s: %s", j->where, err);
      it->error = j->error;
      return 1;
    }
    line_overrides(j, idm, it);
    return 1;
  }
}

static void tsv_field(FILE *f, const char *s) {
  for (; *s; s++) fputc((unsigned char)*s < 0x20 ? ' ' : *s, f);
}

static void tsv_id(FILE *f, const char *id) {
  size_t n = strlen(id);
  if (n >= 2 && id[0] == '"') { /* a string id: its JSON escapes, no quotes */
    for (size_t i = 1; i + 1 < n; i++) fputc(id[i], f);
  } else
    fputs(id, f);
}

static int jsonl_emit(jsonl *j, const ic_batch_outcome *o) {
  fflush(j->mem);
  size_t len = (size_t)ftell(j->mem);
  int st = j->write(j->write_data, j->out, len, o);
  rewind(j->mem);
  return st;
}

static int jsonl_result(void *data, const ic_batch_outcome *o) {
  jsonl *j = data;
  FILE *f = j->mem;
  int input = o->status && ic_status_is_input_error(o->status);
  char *echo = inputs_pop(j);
  if (o->status == IC_OK) j->counts->solved++;
  else if (input) j->counts->invalid++;
  else j->counts->failed++;
  int st = IC_OK;
  if (j->opt->format == IC_FORMAT_TSV) {
    tsv_id(f, o->id);
    fprintf(f, "\t%d\t", o->status ? (input ? 2 : 1) : 0);
    if (o->status) {
      tsv_field(f, o->message);
      fputs("\tNA\tNA\tNA", f);
      for (size_t i = ic_tsv_batch_columns(); i-- > 0;) fputs("\tNA", f);
      fputs("\tNA", f);
    } else {
      ic_record rec;
      if (ic_record_make(o->result, 0, &rec)) {
        free(echo);
        return IC_ENOMEM;
      }
      fputc('\t', f);
      ic_tsv_batch_values(f, &rec);
      ic_record_free(&rec);
    }
    fprintf(f, "\t%s\n", echo ? echo : "NA");
  } else if (o->status) {
    fprintf(f, "{\"id\": %s, \"error\": ", o->id);
    ic_json_string(f, o->message);
    fprintf(f, ", \"status\": %d", input ? 2 : 1);
    if (echo) fprintf(f, ", \"inputs\": %s", echo);
    fputs("}\n", f);
  } else {
    char lead[ID_MAX + 16], *tail = NULL;
    snprintf(lead, sizeof lead, "\"id\": %s", o->id);
    if (echo && !(tail = malloc(strlen(echo) + 16))) st = IC_ENOMEM;
    if (tail) sprintf(tail, "\"inputs\": %s", echo);
    if (!st) st = ic_report_json_line(o->result, f, lead, tail);
    free(tail);
  }
  free(echo);
  if (st) return st;
  if (ferror(f)) return IC_ENOMEM;
  return jsonl_emit(j, o);
}

int ic_batch_jsonl(const ic_scene *base, FILE *in, const char *name, ic_batch_write_fn write,
                   void *write_data, const ic_batch_jsonl_options *opt, ic_batch_counts *counts,
                   char *msg, size_t msglen) {
  char dummy[1];
  if (!msg || !msglen) msg = dummy, msglen = sizeof dummy;
  msg[0] = '\0';
  ic_batch_counts cdummy;
  if (!counts) counts = &cdummy;
  memset(counts, 0, sizeof *counts);
  ic_batch_jsonl_options defaults = {.jobs = 1, .format = IC_FORMAT_JSON};
  if (!opt) opt = &defaults;
  if (!base || !in || !write) {
    snprintf(msg, msglen, "ic_batch_jsonl: base, in and write must not be NULL");
    return IC_EINVAL;
  }
  if (opt->format != IC_FORMAT_JSON && opt->format != IC_FORMAT_TSV) {
    snprintf(msg, msglen, "a batch writes JSON Lines or TSV");
    return IC_EINVAL;
  }
  if (opt->shard_n && (opt->shard_k < 1 || opt->shard_k > opt->shard_n)) {
    snprintf(msg, msglen, "shard %zu/%zu: expected 1 <= K <= N", opt->shard_k, opt->shard_n);
    return IC_EINVAL;
  }
  jsonl j = {.rd = {.f = in}, .name = name ? name : "<batch>", .opt = opt, .write = write,
             .write_data = write_data, .counts = counts, .msg = msg, .msglen = msglen};
  int st = ids_new(&j.seen);
  if (st == IC_OK) st = ids_new(&j.taken);
  if (st == IC_OK && !(j.mem = open_memstream(&j.out, &j.outlen))) st = IC_ENOMEM;
  if (st == IC_OK && opt->format == IC_FORMAT_TSV && !opt->no_header) {
    fputs("id\tstatus\terror\t", j.mem);
    ic_tsv_batch_header(j.mem);
    fputs("\tinputs\n", j.mem);
    st = ferror(j.mem) ? IC_ENOMEM : jsonl_emit(&j, NULL);
  }
  if (st == IC_OK) {
    ic_batch_options bo = {.jobs = opt->jobs};
    st = ic_batch_run(base, jsonl_next, &j, jsonl_result, &j, &bo, msg, msglen);
  } else if (!msg[0])
    snprintf(msg, msglen, "%s", ic_strerror(st));
  if (j.mem) fclose(j.mem);
  free(j.out);
  free(j.rd.buf);
  free(j.obj.buf);
  while (j.in_head < j.in_tail) free(j.inputs[j.in_head++]);
  free(j.inputs);
  ic_batch_idset_free(j.seen);
  ic_batch_idset_free(j.taken);
  return st;
}

/* The id of a line batch mode wrote: {"id": <number or string>, ...}.  Only
 * the start is read (the rest holds nested report members). */
static int output_id(const char *s, size_t len, jobject *o, char *id, size_t idlen) {
  char err[300];
  if (o->cap < 2 * len + 16) {
    char *nb = realloc(o->buf, 2 * len + 16);
    if (!nb) return -1;
    o->buf = nb, o->cap = 2 * len + 16;
  }
  jparser p = {s, len, 0, o->buf, err, sizeof err};
  if (len < 2 || s[len - 1] != '}' || !word(&p, "{\"id\":")) return -1;
  jws(&p);
  o->n = 1;
  o->key[0] = "id";
  if (p.pos < len && s[p.pos] == '"') {
    o->kind[0] = V_STRING;
    if (jstring(&p, &o->val[0])) return -1;
  } else {
    o->kind[0] = V_NUMBER;
    if (jnumber(&p, &o->val[0])) return -1;
  }
  if (p.pos >= len || (s[p.pos] != ',' && s[p.pos] != '}')) return -1;
  return id_text(o, 0, id, idlen, err, sizeof err);
}

int ic_batch_scan_output(FILE *prev, ic_batch_idset **ids, long long *keep, char *msg,
                         size_t msglen) {
  char dummy[1];
  if (!msg || !msglen) msg = dummy, msglen = sizeof dummy;
  msg[0] = '\0';
  *ids = NULL;
  *keep = 0;
  ic_batch_idset *d;
  int st = ids_new(&d);
  if (st) return st;
  reader rd = {.f = prev};
  jobject o = {0};
  size_t line = 0;
  for (;;) {
    int k = read_line(&rd);
    if (k < 0) {
      snprintf(msg, msglen, "%s", ferror(prev) ? strerror(errno) : "out of memory");
      st = IC_EIO;
      break;
    }
    if (k == 0 || !rd.complete) break; /* a torn last line is not kept */
    line++;
    char id[ID_MAX + 2];
    if (rd.too_long || rd.nul || output_id(rd.buf, rd.len, &o, id, sizeof id)) {
      snprintf(msg, msglen, "line %zu: not a batch output line (JSON Lines, each {\"id\": ...})", line);
      st = IC_EINVAL;
      break;
    }
    if (!ids_add(d, id)) {
      st = IC_ENOMEM;
      break;
    }
    *keep += (long long)rd.len + 1;
  }
  free(rd.buf);
  free(o.buf);
  if (st) {
    ic_batch_idset_free(d);
    *keep = 0;
    return st;
  }
  *ids = d;
  return IC_OK;
}
