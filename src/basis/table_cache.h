/* src/basis/table_cache.h — tables that depend on a small integer alone (a basis size), made
 * once per process and key, shared read-only by every solve on every thread, and freed when
 * the library is unloaded (or the process ends).  The mapped scheme's geometries and the
 * asymmetric contact's mapped Cauchy blocks are such tables.
 *
 *   static void *entry[CACHE_N + 1];
 *   static ic_table_cache cache = IC_TABLE_CACHE(entry, release);
 *   const thing *t = ic_table_cache_get(&cache, n, make, &args);  // NULL: n beyond the cache
 *                                                                 // or make failed (*made)
 */
#ifndef IC_TABLE_CACHE_H
#define IC_TABLE_CACHE_H

#include <stddef.h>

typedef struct ic_table_cache {
  void **entry;              /* nkeys slots, NULL until made */
  size_t nkeys;
  void (*release)(void *);   /* frees one entry at unload */
  struct ic_table_cache *next; /* the caches in use, freed together */
  int listed;
} ic_table_cache;

#define IC_TABLE_CACHE(slots, release_fn) \
  { (slots), sizeof(slots) / sizeof *(slots), (release_fn), NULL, 0 }

/* The entry of key, made by make(key, arg) the first time (under one lock for all caches).
 * NULL where key is beyond the cache or the lock is unavailable (*cached = 0: the caller
 * makes and frees its own), or where make failed (*cached = 1). */
const void *ic_table_cache_get(ic_table_cache *c, size_t key, void *(*make)(size_t key, void *arg), void *arg,
                               int *cached);

#endif
