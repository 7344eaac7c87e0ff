/* src/cli/batch.h — the command-line tool's batch mode: --batch and its options. */
#ifndef IC_CLI_BATCH_H
#define IC_CLI_BATCH_H

#include "impcontact.h"

typedef struct {
  const char *input;  /* --batch FILE */
  int jobs;
  size_t shard_k, shard_n;
  const char *resume; /* --resume OUT */
  int given;          /* which of --jobs (1), --shard (2), --resume (4) */
} batch_args;

/* --jobs (c = 'J'), --shard ('K') or --resume ('R') with its argument;
 * -1 (message printed) if malformed. */
int batch_option(batch_args *b, int c, const char *arg);
/* Option combinations with --batch, checked before any input is read;
 * -1 (message printed) if bad.  grid: --sweep or --convergence given; explicit: --explicit
 * given (which takes --jobs for its transforms). */
int batch_check(const batch_args *b, ic_format fmt, int have_format, const char *outpath, int grid,
                int explicit_solve, const char *scene);
/* Solve every line of b->input on the scene sc and write the lines out; the exit status. */
int run_batch(const ic_scene *sc, const batch_args *b, ic_format fmt, const char *outpath,
              int quiet);

#endif
