/* src/cli/progress.h — progress on standard error: the sweep's bar and a long
 * single solve's watchdog line. */
#ifndef IC_CLI_PROGRESS_H
#define IC_CLI_PROGRESS_H

#include <stddef.h>
#include <threads.h>

#include "impcontact.h"

/* A progress bar on standard error, redrawn in place (an ic_progress_fn). */
void show_progress(size_t done, size_t total, void *data);

/* A long single solve says on standard error that it is still running: a
 * thread wakes after a delay and redraws one line until the solve ends, then
 * erases it.  The library is not involved; the line shows the elapsed time. */
typedef struct {
  mtx_t m;
  cnd_t c;
  thrd_t t;
  int done;
  double delay;
  const char *what;
  char detail[128]; /* where the solve is, when it says (watch_explicit), under m */
} watch;

/* Start the thread; scene names the solve in the line (NULL: the default
 * scene, "-": standard input).  0 if no thread could be started (no line then). */
int watch_start(watch *w, const char *scene);
/* End the thread and erase its line. */
void watch_stop(watch *w);
/* The explicit solve's progress (an ic_explicit_progress_fn, data the watch): the level,
 * iteration and share of the work join the line. */
void watch_explicit(const ic_explicit_progress *pg, void *data);
/* Set the line's detail (after the scene's name). */
void watch_note(watch *w, const char *detail);

#endif
