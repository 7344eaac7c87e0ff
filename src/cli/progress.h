/* src/cli/progress.h — progress on standard error: the sweep's bar and a long
 * single solve's watchdog line. */
#ifndef IC_CLI_PROGRESS_H
#define IC_CLI_PROGRESS_H

#include <stddef.h>
#include <threads.h>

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
} watch;

/* Start the thread; scene names the solve in the line (NULL: the default
 * scene, "-": standard input).  0 if no thread could be started (no line then). */
int watch_start(watch *w, const char *scene);
/* End the thread and erase its line. */
void watch_stop(watch *w);

#endif
