/* src/cli/batch.c — the command-line tool's batch mode: its options, where the
 * lines go (standard output, the --resume file, or the -o report), and the
 * closing counts.  The batch itself is the library's ic_batch_jsonl. */
#include "config.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/types.h>
#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "impcontact.h"
#include "cli/cli.h"
#include "cli/batch.h"
#include "cli/output.h"

int batch_option(batch_args *b, int c, const char *arg) {
  char *end;
  b->given |= c == 'J' ? 1 : c == 'K' ? 2 : 4;
  errno = 0;
  if (c == 'J') {
    long v = strtol(arg, &end, 10);
    if (end == arg || *end || errno || v < 0 || v > 1024) {
      fprintf(stderr, "%s: --jobs %s: expected a number of threads, 0 to 1024 (0: one per core)\n",
              prog, arg);
      return -1;
    }
    b->jobs = (int)v;
  } else if (c == 'K') {
    unsigned long k = strtoul(arg, &end, 10), n = 0;
    int ok = end != arg && *end == '/' && arg[0] != '-' && !errno;
    if (ok) {
      const char *t = end + 1;
      n = strtoul(t, &end, 10);
      ok = end != t && !*end && *t != '-' && !errno && k >= 1 && k <= n;
    }
    if (!ok) {
      fprintf(stderr, "%s: --shard %s: expected K/N with 1 <= K <= N (e.g. 2/8)\n", prog, arg);
      return -1;
    }
    b->shard_k = k, b->shard_n = n;
  } else
    b->resume = arg;
  return 0;
}

int batch_check(const batch_args *b, ic_format fmt, int have_format, const char *outpath, int grid,
                int explicit_solve, const char *scene) {
  const char *bad = NULL;
  if (!b->input) {
    if (b->given & (explicit_solve ? ~1 : ~0))
      bad = explicit_solve ? "--shard and --resume need --batch"
                           : "--jobs needs --batch or --explicit; --shard and --resume need --batch";
  } else if (grid)
    bad = "--batch cannot be combined with --sweep or --convergence";
  else if (have_format && fmt == IC_FORMAT_TEXT)
    bad = "--batch writes JSON Lines (--format=json, the default) or TSV (--format=tsv)";
  else if (b->resume && outpath)
    bad = "--resume OUT already names the output: leave out -o";
  else if (b->resume && fmt == IC_FORMAT_TSV)
    bad = "--resume needs JSON Lines output (leave out --format=tsv)";
  else if (!strcmp(b->input, "-") && scene && !strcmp(scene, "-"))
    bad = "the batch and the scene cannot both be standard input";
  else if (b->resume && !strcmp(b->resume, "-"))
    bad = "--resume needs a file (not standard output)";
  if (bad) {
    fprintf(stderr, "%s: %s\n", prog, bad);
    fprintf(stderr, "Try '%s --help' for more information.\n", prog);
  }
  return bad ? -1 : 0;
}

/* Where batch lines go: a descriptor written one whole line per write()
 * (standard output, or the --resume file: a job killed mid-batch leaves no
 * torn line but the one being written), or, for -o, memory, written to the
 * -o target as a whole at the end (as every other report is). */
typedef struct {
  int fd;         /* -1: collect in mem */
  FILE *mem;
  char *buf;      /* mem's text */
  size_t len;
  output out;     /* mem's destination */
  size_t lines;
  int quiet;
} batch_sink;

static int batch_write(void *data, const char *text, size_t len, const ic_batch_outcome *o) {
  batch_sink *k = data;
  if (o && o->status && !k->quiet) fprintf(stderr, "%s: %s\n", prog, o->message);
  if (k->fd >= 0) {
    if (write_all(k->fd, text, len)) {
      fprintf(stderr, "%s: write error: %s\n", prog, strerror(errno));
      return IC_EIO;
    }
    if (++k->lines % 1024 == 0) fsync(k->fd); /* bounds the loss on a crash of the machine */
  } else if (fwrite(text, 1, len, k->mem) != len)
    return IC_ENOMEM;
  return IC_OK;
}

/* Open --resume OUT: the ids of its complete lines are skipped, a torn last
 * line is cut away, and new lines are appended. */
static int resume_open(const char *path, batch_sink *k, ic_batch_idset **done) {
  int fd = open(path, O_RDWR | O_CREAT, 0666);
  if (fd < 0) {
    fprintf(stderr, "%s: %s: cannot open: %s\n", prog, path, strerror(errno));
    return -1;
  }
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    fprintf(stderr, "%s: %s: in use by another impcontact --resume\n", prog, path);
    close(fd);
    return -1;
  }
  int rd = dup(fd);
  FILE *f = rd >= 0 ? fdopen(rd, "r") : NULL;
  if (!f) {
    fprintf(stderr, "%s: %s: %s\n", prog, path, strerror(errno));
    if (rd >= 0) close(rd);
    close(fd);
    return -1;
  }
  char msg[1024];
  long long keep = 0;
  int st = ic_batch_scan_output(f, done, &keep, msg, sizeof msg);
  fclose(f);
  if (st) {
    fprintf(stderr, "%s: %s: %s\n", prog, path, msg);
    close(fd);
    return -1;
  }
  if (ftruncate(fd, (off_t)keep) != 0 || lseek(fd, 0, SEEK_END) < 0) {
    fprintf(stderr, "%s: %s: %s\n", prog, path, strerror(errno));
    ic_batch_idset_free(*done);
    close(fd);
    return -1;
  }
  k->fd = fd;
  return 0;
}

/* Open where the lines go: the --resume file, memory for -o, or standard output. */
static int batch_sink_open(batch_sink *k, const batch_args *b, const char *outpath,
                           ic_batch_idset **done) {
  if (b->resume) return resume_open(b->resume, k, done);
  if (outpath && strcmp(outpath, "-")) {
    if (output_plan(&k->out, outpath)) return -1;
    if (!(k->mem = open_memstream(&k->buf, &k->len))) {
      fprintf(stderr, "%s: out of memory\n", prog);
      return -1;
    }
    return 0;
  }
  fflush(stdout);
  k->fd = STDOUT_FILENO;
  return 0;
}

/* After the batch (status *st): the --resume file synced and closed, or the
 * -o report written whole, or abandoned if the batch stopped.  -1 if the
 * report could not be written (the message is out). */
static int batch_sink_close(batch_sink *k, const char *resume, int *st, char *msg, size_t msglen) {
  int lost = 0;
  if (k->fd >= 0 && k->fd != STDOUT_FILENO) {
    if (fsync(k->fd) != 0 && *st == IC_OK) {
      *st = IC_EIO;
      snprintf(msg, msglen, "%s: %s", resume, strerror(errno));
    }
    close(k->fd);
  } else if (k->mem) {
    if (fclose(k->mem) != 0 && *st == IC_OK) *st = IC_ENOMEM;
    if (*st == IC_OK && output_write(&k->out, k->buf, k->len) != 0)
      lost = 1;
    else if (*st)
      output_abandon(&k->out);
    free(k->buf);
  }
  output_release(&k->out);
  return lost ? -1 : 0;
}

/* The counts on standard error (quiet: only if a line had no answer) and the exit status. */
static int batch_summary(const batch_args *b, const ic_batch_counts *n, int quiet) {
  if (!quiet || n->failed || n->invalid) {
    fprintf(stderr, "%s: batch: %zu line%s solved, %zu without a trustworthy answer, %zu with an "
            "input error", prog, n->solved, n->solved == 1 ? "" : "s", n->failed, n->invalid);
    if (b->shard_n) fprintf(stderr, "; shard %zu/%zu of %zu lines", b->shard_k, b->shard_n, n->lines);
    if (b->resume) fprintf(stderr, "; %zu skipped (already in %s)", n->skipped, b->resume);
    fputc('\n', stderr);
  }
  return n->invalid ? EXIT_USAGE : n->failed ? EXIT_SOLVER : 0;
}

int run_batch(const ic_scene *sc, const batch_args *b, ic_format fmt, const char *outpath,
              int quiet) {
  ic_batch_jsonl_options opt = {.jobs = b->jobs,
                                .format = fmt == IC_FORMAT_TSV ? IC_FORMAT_TSV : IC_FORMAT_JSON,
                                .shard_k = b->shard_k,
                                .shard_n = b->shard_n};
  batch_sink k = {.fd = -1, .quiet = quiet, .out = {.kind = OUT_STDOUT}};
  ic_batch_idset *done = NULL;
  int stdin_input = !strcmp(b->input, "-");
  FILE *in = stdin_input ? stdin : fopen(b->input, "r");
  if (!in) {
    fprintf(stderr, "%s: %s: cannot open: %s\n", prog, b->input, strerror(errno));
    return EXIT_USAGE;
  }
  if (batch_sink_open(&k, b, outpath, &done)) {
    if (!stdin_input) fclose(in);
    output_release(&k.out);
    return EXIT_USAGE;
  }
  opt.skip = done;
#ifdef M_TRIM_THRESHOLD
  /* Every solve frees its factorisation; by default glibc would then hand the
   * top of the heap back to the kernel, one brk call and TLB flush per line:
   * a third of a batch's time on small scenes. */
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
#endif
  char msg[1024] = "";
  ic_batch_counts n;
  int st = ic_batch_jsonl(sc, in, stdin_input ? "<stdin>" : b->input, batch_write, &k, &opt, &n,
                          msg, sizeof msg);
  if (!stdin_input) fclose(in);
  int lost = batch_sink_close(&k, b->resume, &st, msg, sizeof msg);
  ic_batch_idset_free(done);
  if (lost) return EXIT_USAGE;
  if (st) {
    fprintf(stderr, "%s: batch stopped: %s\n", prog, msg[0] ? msg : ic_strerror(st));
    return ic_status_is_input_error(st) ? EXIT_USAGE : EXIT_SOLVER;
  }
  return batch_summary(b, &n, quiet);
}
