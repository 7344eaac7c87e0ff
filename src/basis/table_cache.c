/* src/basis/table_cache.c — tables made once per process and key (table_cache.h). */
#include "config.h"

#include <threads.h>

#include "basis/table_cache.h"

/* One lock for every cache: entries are made a few times per process, and a make holding
 * it only delays another cache's first make. */
static mtx_t lock;
static once_flag once = ONCE_FLAG_INIT;
static int lock_ok;
static ic_table_cache *in_use;

static void lock_init(void) { lock_ok = mtx_init(&lock, mtx_plain) == thrd_success; }

const void *ic_table_cache_get(ic_table_cache *c, size_t key, void *(*make)(size_t key, void *arg), void *arg,
                               int *cached) {
  call_once(&once, lock_init);
  *cached = key < c->nkeys && lock_ok;
  if (!*cached) return NULL;
  mtx_lock(&lock);
  if (!c->listed) c->next = in_use, in_use = c, c->listed = 1;
  if (!c->entry[key]) c->entry[key] = make(key, arg);
  void *e = c->entry[key];
  mtx_unlock(&lock);
  return e;
}

/* The exit path that owns the entries: valgrind and the sanitizers see every block freed.
 * It runs after main returns (or at dlclose), when no solve is running. */
#if defined(__GNUC__)
__attribute__((destructor))
#endif
static void table_caches_free(void) {
  for (ic_table_cache *c = in_use; c; c = c->next)
    for (size_t k = 0; k < c->nkeys; k++)
      if (c->entry[k]) c->release(c->entry[k]), c->entry[k] = NULL;
  in_use = NULL;
  if (lock_ok) mtx_destroy(&lock), lock_ok = 0;
}
