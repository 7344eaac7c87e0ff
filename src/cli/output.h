/* src/cli/output.h — where -o sends the report, examined before the solve and
 * written after it, the whole report or nothing (see cli/output.c). */
#ifndef IC_CLI_OUTPUT_H
#define IC_CLI_OUTPUT_H

#include <stddef.h>
#include <sys/stat.h>

enum { OUT_STDOUT, OUT_REPLACE, OUT_DIRECT, OUT_FD };
typedef struct {
  int kind;
  int fd;           /* OUT_FD: the standard output or error that the path names */
  const char *name; /* the -o operand, as messages name it */
  char *target;     /* the file written: name with its symbolic links followed */
  int exists;       /* target exists (st is its status) */
  struct stat st;
} output;

/* Before the solve: what is path (NULL or "-": standard output), and can it be
 * written?  0, or -1 with the message printed. */
int output_plan(output *o, const char *path);
/* After a successful solve: the whole report, or nothing.  0 or -1 (message printed). */
int output_write(const output *o, const char *buf, size_t len);
/* No report after all (a pipe's reader is released); frees o. */
void output_abandon(output *o);
/* Frees o after output_write, or when output_plan failed. */
void output_release(output *o);

/* write(2) all of buf, through interruptions; -1 with errno set on failure. */
int write_all(int fd, const char *buf, size_t len);

#endif
