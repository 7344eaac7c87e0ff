/* src/impcontact.c — the command-line tool: a thin layer over include/impcontact.h.
 *
 * Exit status: 0 success, 1 no trustworthy answer (solver failure, tolerance
 * not met, ill-conditioning), 2 usage or input error, or an output that cannot
 * be written.
 */
#include "config.h"

#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <threads.h>
#include <time.h>
#include <sys/file.h>
#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "impcontact.h"

enum { EXIT_SOLVER = 1, EXIT_USAGE = 2 };

static const char *prog = "impcontact";

static void usage(FILE *f) {
  fprintf(f,
          "Usage: %s [OPTION]... [SCENE]\n"
          "Contact of a rigid cylinder on an elastic half-space with boundary micro-undulations.\n"
          "SCENE is an INI scene file ('-' reads standard input); without one the built-in\n"
          "default scene (steel cylinder, sine micro-undulations, load 1e5 N/m) is solved.\n"
          "\n"
          "  -s, --set SECTION.KEY=VALUE  set or override a scene key (repeatable)\n"
          "  -f, --format=FORMAT          text (default), json, or tsv (pressure table)\n"
          "  -o, --output=FILE            write the report to FILE instead of stdout (a file\n"
          "                               atomically; links followed, pipes and devices directly)\n"
          "      --convergence            table of n, error estimate, error and time per method\n"
          "      --sweep SECTION.KEY=LIST sweep a numeric key over LIST (a,b,c or start:stop:count\n"
          "                               or start:stop:count:log), or a choice key over a list\n"
          "                               of its values (surface.profile=sine,triangle);\n"
          "                               repeat for a grid\n"
          "      --progress, --no-progress  force the sweep's progress bar, or a long solve's\n"
          "                               progress line, on standard error on or off\n"
          "                               (default: on when standard error is a terminal)\n"
          "      --batch FILE             solve one line of JSON overrides per line of FILE ('-':\n"
          "                               standard input) on the scene; write JSON Lines (or TSV)\n"
          "      --jobs N                 batch: solve on N threads (0: one per core; default 1)\n"
          "      --shard K/N              batch: take only lines K, K+N, K+2N, ... (1 <= K <= N)\n"
          "      --resume OUT             batch: skip ids already in OUT, append the rest to OUT\n"
          "      --list-keys              list every scene key with its unit and range\n"
          "  -q, --quiet                  do not repeat warnings on standard error\n"
          "  -h, --help                   show this help and exit\n"
          "  -V, --version                show the version and exit\n"
          "\n"
          "Exit status: 0 success; 1 no trustworthy answer (solver failure, tolerance not met,\n"
          "ill-conditioned system); 2 usage or input error, or the output cannot be written.\n"
          "A batch runs every line and exits 0 if all succeeded, else 2 if any line had an\n"
          "input error, else 1.\n"
          "See impcontact(1) and the scene format in impcontact(5).\n",
          prog);
}

typedef struct {
  char **items;
  size_t n;
} strlist;

static int parse_format(const char *s, ic_format *fmt) {
  if (!strcmp(s, "text")) *fmt = IC_FORMAT_TEXT;
  else if (!strcmp(s, "json")) *fmt = IC_FORMAT_JSON;
  else if (!strcmp(s, "tsv")) *fmt = IC_FORMAT_TSV;
  else return -1;
  return 0;
}

/* Where -o sends the report.  A regular file or a new path is replaced
 * atomically: the report goes to a temporary file beside it, which is renamed
 * into place only when complete, so a failed run leaves no file or the old
 * one.  Everything else is treated as a shell redirection would treat it, so
 * that the node itself survives: a symbolic link is followed to its target
 * (a dangling one creates the target), and a pipe or device is opened and
 * written directly, never renamed over.  The target is examined before the
 * solve (a bad -o fails at once, not after a long solve) and written after
 * it, the whole report at once. */
enum { OUT_STDOUT, OUT_REPLACE, OUT_DIRECT, OUT_FD };
typedef struct {
  int kind;
  int fd;           /* OUT_FD: the standard output or error that the path names */
  const char *name; /* the -o operand, as messages name it */
  char *target;     /* the file written: name with its symbolic links followed */
  int exists;       /* target exists (st is its status) */
  struct stat st;
} output;

static void output_fail(const output *o, const char *what, int err) {
  fprintf(stderr, "%s: %s: %s%s%s\n", prog, o->name, what ? what : "", what ? ": " : "", strerror(err));
}

/* Directory part of path ("." for a bare name), malloc'd. */
static char *dir_of(const char *path) {
  const char *slash = strrchr(path, '/');
  if (!slash) return strdup(".");
  if (slash == path) return strdup("/");
  return strndup(path, (size_t)(slash - path));
}

/* Follow the symbolic links of the last component of path, as open(2) would. */
static char *follow_links(const char *path, struct stat *st, int *exists, int *err) {
  char *cur = strdup(path);
  for (int hops = 0; cur; hops++) {
    if (lstat(cur, st) != 0) {
      if (errno == ENOENT) {
        *exists = 0;
        return cur;
      }
      *err = errno;
      break;
    }
    if (!S_ISLNK(st->st_mode)) {
      *exists = 1;
      return cur;
    }
    if (hops >= 40) {
      *err = ELOOP;
      break;
    }
    char link[4096];
    ssize_t len = readlink(cur, link, sizeof link - 1);
    if (len < 0 || (size_t)len >= sizeof link - 1) {
      *err = len < 0 ? errno : ENAMETOOLONG;
      break;
    }
    link[len] = '\0';
    char *next;
    if (link[0] == '/' || !strchr(cur, '/')) {
      next = strdup(link);
    } else {
      char *dir = dir_of(cur);
      next = dir ? malloc(strlen(dir) + (size_t)len + 2) : NULL;
      if (next) sprintf(next, "%s/%s", dir, link);
      free(dir);
    }
    free(cur);
    cur = next;
  }
  if (!cur) *err = ENOMEM;
  free(cur);
  return NULL;
}

/* Create the temporary file beside o->target; -1 with errno set on failure. */
static int make_temp(const output *o, char **tmp) {
  size_t n = strlen(o->target) + 16;
  if (!(*tmp = malloc(n))) return -1;
  snprintf(*tmp, n, "%s.tmpXXXXXX", o->target);
  int fd = mkstemp(*tmp);
  if (fd < 0) {
    int e = errno;
    free(*tmp);
    *tmp = NULL;
    errno = e;
  }
  return fd;
}

static void report_temp_failure(const output *o, int err) {
  if (!o->exists) {
    output_fail(o, "cannot create output file", err);
    return;
  }
  char *dir = dir_of(o->target), what[4200];
  snprintf(what, sizeof what, "cannot be replaced: no file can be created beside it in %s",
           dir ? dir : "its directory");
  output_fail(o, what, err);
  free(dir);
}

/* Before the solve: what is path, and can it be written?  Messages on stderr. */
static int output_plan(output *o, const char *path) {
  memset(o, 0, sizeof *o);
  o->kind = OUT_STDOUT;
  o->name = path;
  if (!path || !strcmp(path, "-")) return 0;
  if (!path[0]) {
    fprintf(stderr, "%s: -o '': the output file name is empty\n", prog);
    return -1;
  }
  int err = 0;
  struct stat lst;
  if (lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode) && stat(path, &o->st) == 0) {
    /* A link that resolves is judged by what the kernel reaches through it,
     * which also covers /dev/stdout and /proc/self/fd/N, whose link texts
     * ("pipe:[123]") are no paths. */
    o->exists = 1;
    for (int fd = STDOUT_FILENO; fd <= STDERR_FILENO; fd++) {
      struct stat fs;
      if (S_ISREG(o->st.st_mode) && fstat(fd, &fs) == 0 && fs.st_dev == o->st.st_dev &&
          fs.st_ino == o->st.st_ino) {
        /* the file the shell opened for us (perhaps for appending): write it there */
        o->kind = OUT_FD;
        o->fd = fd;
        return 0;
      }
    }
    o->target = S_ISREG(o->st.st_mode) ? realpath(path, NULL) : strdup(path);
    if (!o->target) err = errno;
  } else {
    o->target = follow_links(path, &o->st, &o->exists, &err);
  }
  if (!o->target) {
    output_fail(o, "cannot create output file", err);
    return -1;
  }
  mode_t m = o->st.st_mode;
  if (!o->exists || S_ISREG(m)) {
    o->kind = OUT_REPLACE;
    if (o->exists && access(o->target, W_OK) != 0) { /* as `>` would refuse it */
      output_fail(o, NULL, errno);
      return -1;
    }
    /* The one sure test that the directory takes the temporary file is to make one. */
    char *tmp;
    int fd = make_temp(o, &tmp);
    if (fd < 0) {
      report_temp_failure(o, errno);
      return -1;
    }
    close(fd);
    unlink(tmp);
    free(tmp);
    return 0;
  }
  if (S_ISDIR(m)) {
    output_fail(o, NULL, EISDIR);
    return -1;
  }
  if (S_ISSOCK(m)) {
    fprintf(stderr, "%s: %s: is a socket: cannot write the report to it\n", prog, path);
    return -1;
  }
  o->kind = OUT_DIRECT; /* pipe, character or block device */
  if (access(o->target, W_OK) != 0) {
    output_fail(o, NULL, errno);
    return -1;
  }
  return 0;
}

static int write_all(int fd, const char *buf, size_t len) {
  while (len > 0) {
    ssize_t w = write(fd, buf, len);
    if (w < 0) {
      if (errno == EINTR) continue;
      return -1;
    }
    buf += w, len -= (size_t)w;
  }
  return 0;
}

/* After a successful solve: the whole report, or nothing.  0 or -1 (message printed). */
static int output_write(const output *o, const char *buf, size_t len) {
  if (o->kind == OUT_STDOUT) {
    if (fwrite(buf, 1, len, stdout) != len || fflush(stdout) != 0 || ferror(stdout)) {
      fprintf(stderr, "%s: write error on standard output: %s\n", prog, strerror(errno));
      return -1;
    }
    return 0;
  }
  if (o->kind == OUT_FD) {
    signal(SIGPIPE, SIG_IGN);
    if (write_all(o->fd, buf, len) != 0) {
      output_fail(o, "write error", errno);
      return -1;
    }
    return 0;
  }
  if (o->kind == OUT_DIRECT) {
    /* A reader that went away is a write error with a message, not a silent death. */
    signal(SIGPIPE, SIG_IGN);
    int fd = open(o->target, O_WRONLY | O_TRUNC | O_NOCTTY);
    if (fd < 0) {
      output_fail(o, NULL, errno);
      return -1;
    }
    if (write_all(fd, buf, len) != 0) {
      output_fail(o, "write error", errno);
      close(fd);
      return -1;
    }
    if (close(fd) != 0) {
      output_fail(o, "write error", errno);
      return -1;
    }
    return 0;
  }
  char *tmp;
  int fd = make_temp(o, &tmp);
  if (fd < 0) {
    report_temp_failure(o, errno);
    return -1;
  }
  /* mkstemp makes 0600; the file should look as if `>` had made it, or keep
   * the replaced file's owner and mode (chown first: it clears set-id bits). */
  mode_t mode;
  if (o->exists) {
    if (fchown(fd, o->st.st_uid, o->st.st_gid) != 0 && fchown(fd, (uid_t)-1, o->st.st_gid) != 0) {
      /* not ours to give away: the new file stays the writer's */
    }
    mode = o->st.st_mode & 07777;
  } else {
    mode_t mask = umask(0);
    umask(mask);
    mode = 0666 & ~mask;
  }
  int err = 0;
  if (fchmod(fd, mode) != 0) err = errno;
  if (!err && write_all(fd, buf, len) != 0) err = errno;
  if (!err && fsync(fd) != 0) err = errno;
  if (close(fd) != 0 && !err) err = errno;
  if (err) {
    output_fail(o, "write error", err);
    unlink(tmp);
    free(tmp);
    return -1;
  }
  if (rename(tmp, o->target) != 0) {
    output_fail(o, "cannot write output file", errno);
    unlink(tmp);
    free(tmp);
    return -1;
  }
  free(tmp);
  return 0;
}

/* No report after all: a pipe's reader, if any, gets end-of-file rather than
 * waiting for a writer that never comes (as it would after `cmd > fifo`). */
static void output_abandon(output *o) {
  if (o->kind == OUT_DIRECT && S_ISFIFO(o->st.st_mode)) {
    int fd = open(o->target, O_WRONLY | O_NONBLOCK | O_NOCTTY);
    if (fd >= 0) close(fd);
  }
  free(o->target);
  o->target = NULL;
}

static void output_release(output *o) {
  free(o->target);
  o->target = NULL;
}

/* Apply "SECTION.KEY=X" items with fn; a malformed item sets *bad (usage error). */
static int apply_assignments(ic_scene *sc, const strlist *l, const char *opt, const char *what,
                             int (*fn)(ic_scene *, const char *, const char *), int *bad) {
  for (size_t i = 0; i < l->n; i++) {
    char *eq = strchr(l->items[i], '=');
    if (!eq) {
      fprintf(stderr, "%s: %s %s: expected SECTION.KEY=%s\n", prog, opt, l->items[i], what);
      *bad = 1;
      return IC_EINVAL;
    }
    *eq = '\0';
    int st = fn(sc, l->items[i], eq + 1);
    *eq = '=';
    if (st) return st;
  }
  return IC_OK;
}

/* Messages about -s and --sweep items name the option, as a scene file's name its line. */
static int set_cli(ic_scene *sc, const char *key, const char *value) {
  return ic_scene_set_origin(sc, key, value, "-s");
}
static int sweep_cli(ic_scene *sc, const char *key, const char *list) {
  return ic_scene_add_sweep_origin(sc, key, list, "--sweep");
}

/* A progress bar on standard error, redrawn in place. */
static void show_progress(size_t done, size_t total, void *data) {
  (void)data;
  int width = 40, filled = (int)((double)width * (double)done / (double)total);
  fprintf(stderr, "\r%s: [%.*s%*s] %zu/%zu", prog, filled, "########################################",
          width - filled, "", done, total);
  if (done == total) fputc('\n', stderr);
  fflush(stderr);
}

/* Warnings printed before the solve, so that the result's copies are not repeated. */
typedef struct {
  char **items;
  size_t n;
  int quiet;
} premise_list;

static void premise_print(const char *warning, void *data) {
  premise_list *l = data;
  if (!l->quiet) fprintf(stderr, "%s: warning: %s\n", prog, warning);
  char **grown = realloc(l->items, (l->n + 1) * sizeof *grown);
  if (!grown) return;
  l->items = grown;
  if ((l->items[l->n] = strdup(warning))) l->n++;
}

static int premise_seen(const premise_list *l, const char *warning) {
  for (size_t i = 0; i < l->n; i++)
    if (!strcmp(l->items[i], warning)) return 1;
  return 0;
}

static void premise_list_free(premise_list *l) {
  for (size_t i = 0; i < l->n; i++) free(l->items[i]);
  free(l->items);
}

/* `impcontact < scene` solves the default scene: say so, since nothing else
 * would.  Only input that is really there counts (a file with content, a pipe
 * with data or closed), not the empty or idle stdin of scripts and services. */
static void stdin_note(void) {
  struct stat st;
  if (isatty(STDIN_FILENO) || fstat(STDIN_FILENO, &st) != 0) return;
  int there = 0;
  if (S_ISREG(st.st_mode)) {
    there = st.st_size > 0;
  } else if (S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode)) {
    struct pollfd pfd = {.fd = STDIN_FILENO, .events = POLLIN};
    there = poll(&pfd, 1, 0) == 1 && (pfd.revents & POLLIN);
  }
  if (there)
    fprintf(stderr, "%s: note: standard input is ignored without a scene operand (the default scene "
                    "is solved); '-' reads the scene from it: %s [OPTION]... -\n",
            prog, prog);
}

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

static double since(const struct timespec *t0) {
  struct timespec t;
  timespec_get(&t, TIME_UTC);
  return (double)(t.tv_sec - t0->tv_sec) + 1e-9 * (double)(t.tv_nsec - t0->tv_nsec);
}

static int watch_main(void *arg) {
  watch *w = arg;
  struct timespec t0;
  timespec_get(&t0, TIME_UTC);
  int shown = 0;
  double next = w->delay;
  mtx_lock(&w->m);
  while (!w->done) {
    double whole = floor(next);
    struct timespec until = t0;
    until.tv_sec += (time_t)whole;
    until.tv_nsec += (long)((next - whole) * 1e9);
    if (until.tv_nsec >= 1000000000L) until.tv_sec++, until.tv_nsec -= 1000000000L;
    if (cnd_timedwait(&w->c, &w->m, &until) != thrd_timedout || w->done) continue;
    double t = since(&t0);
    int len = fprintf(stderr, "\r%s: solving %s ... %.1f s", prog, w->what, t);
    if (len > shown) shown = len;
    fflush(stderr);
    next = t + 0.2;
  }
  mtx_unlock(&w->m);
  if (shown) fprintf(stderr, "\r%*s\r", shown, ""), fflush(stderr);
  return 0;
}

static int watch_start(watch *w, const char *scene) {
  memset(w, 0, sizeof *w);
  w->delay = 1.0;
  /* For the tests: a solve long enough to see the line would slow them down. */
  const char *d = getenv("IMPCONTACT_PROGRESS_DELAY");
  if (d && *d) w->delay = fmax(0.0, atof(d));
  w->what = scene && strcmp(scene, "-") ? scene : scene ? "the scene" : "the default scene";
  if (mtx_init(&w->m, mtx_plain) != thrd_success) return 0;
  if (cnd_init(&w->c) != thrd_success) {
    mtx_destroy(&w->m);
    return 0;
  }
  if (thrd_create(&w->t, watch_main, w) != thrd_success) {
    cnd_destroy(&w->c);
    mtx_destroy(&w->m);
    return 0;
  }
  return 1;
}

static void watch_stop(watch *w) {
  mtx_lock(&w->m);
  w->done = 1;
  cnd_signal(&w->c);
  mtx_unlock(&w->m);
  thrd_join(w->t, NULL);
  cnd_destroy(&w->c);
  mtx_destroy(&w->m);
}

/* ------------------------------------------------------------------ batch */

typedef struct {
  const char *input;  /* --batch FILE */
  int jobs;
  size_t shard_k, shard_n;
  const char *resume; /* --resume OUT */
  int given;          /* any of --jobs, --shard, --resume */
} batch_args;

static int batch_option(batch_args *b, int c, const char *arg) {
  char *end;
  b->given = 1;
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

/* Option combinations with --batch, checked before any input is read. */
static int batch_check(const batch_args *b, ic_format fmt, int have_format, const char *outpath,
                       int grid, const char *scene) {
  const char *bad = NULL;
  if (!b->input) {
    if (b->given)
      bad = "--jobs, --shard and --resume need --batch";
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

static int run_batch(const ic_scene *sc, const batch_args *b, ic_format fmt, const char *outpath,
                     int quiet) {
  ic_batch_jsonl_options opt = {.jobs = b->jobs,
                                .format = fmt == IC_FORMAT_TSV ? IC_FORMAT_TSV : IC_FORMAT_JSON,
                                .shard_k = b->shard_k,
                                .shard_n = b->shard_n};
  batch_sink k = {.fd = -1, .quiet = quiet};
  ic_batch_idset *done = NULL;
  int stdin_input = !strcmp(b->input, "-");
  FILE *in = stdin_input ? stdin : fopen(b->input, "r");
  if (!in) {
    fprintf(stderr, "%s: %s: cannot open: %s\n", prog, b->input, strerror(errno));
    return EXIT_USAGE;
  }
  int rc = 0;
  output out = {.kind = OUT_STDOUT};
  char *buf = NULL;
  size_t len = 0;
  if (b->resume)
    rc = resume_open(b->resume, &k, &done);
  else if (outpath && strcmp(outpath, "-")) {
    rc = output_plan(&out, outpath);
    if (!rc && !(k.mem = open_memstream(&buf, &len))) {
      fprintf(stderr, "%s: out of memory\n", prog);
      rc = -1;
    }
  } else {
    fflush(stdout);
    k.fd = STDOUT_FILENO;
  }
  if (rc) {
    if (!stdin_input) fclose(in);
    output_release(&out);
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
  if (k.fd >= 0 && k.fd != STDOUT_FILENO) {
    if (fsync(k.fd) != 0 && st == IC_OK) st = IC_EIO, snprintf(msg, sizeof msg, "%s: %s", b->resume, strerror(errno));
    close(k.fd);
  } else if (k.mem) {
    if (fclose(k.mem) != 0 && st == IC_OK) st = IC_ENOMEM;
    if (st == IC_OK && output_write(&out, buf, len) != 0) {
      free(buf), output_release(&out), ic_batch_idset_free(done);
      return EXIT_USAGE; /* the message is out */
    }
    if (st) output_abandon(&out);
    free(buf);
  }
  output_release(&out);
  ic_batch_idset_free(done);
  if (st) {
    fprintf(stderr, "%s: batch stopped: %s\n", prog, msg[0] ? msg : ic_strerror(st));
    return ic_status_is_input_error(st) ? EXIT_USAGE : EXIT_SOLVER;
  }
  if (!quiet || n.failed || n.invalid) {
    fprintf(stderr, "%s: batch: %zu line%s solved, %zu without a trustworthy answer, %zu with an "
            "input error", prog, n.solved, n.solved == 1 ? "" : "s", n.failed, n.invalid);
    if (b->shard_n) fprintf(stderr, "; shard %zu/%zu of %zu lines", b->shard_k, b->shard_n, n.lines);
    if (b->resume) fprintf(stderr, "; %zu skipped (already in %s)", n.skipped, b->resume);
    fputc('\n', stderr);
  }
  return n.invalid ? EXIT_USAGE : n.failed ? EXIT_SOLVER : 0;
}

/* Everything after the option lists are allocated; main frees them on every path. */
static int run(int argc, char **argv, strlist sets, strlist sweeps) {
  static const struct option longopts[] = {
      {"set", required_argument, NULL, 's'},      {"format", required_argument, NULL, 'f'},
      {"output", required_argument, NULL, 'o'},   {"convergence", no_argument, NULL, 'C'},
      {"list-keys", no_argument, NULL, 'L'},      {"quiet", no_argument, NULL, 'q'},
      {"sweep", required_argument, NULL, 'W'},    {"progress", no_argument, NULL, 'P'},
      {"no-progress", no_argument, NULL, 'N'},
      {"batch", required_argument, NULL, 'B'},    {"jobs", required_argument, NULL, 'J'},
      {"shard", required_argument, NULL, 'K'},    {"resume", required_argument, NULL, 'R'},
      {"help", no_argument, NULL, 'h'},           {"version", no_argument, NULL, 'V'},
      {NULL, 0, NULL, 0}};
  ic_format fmt = IC_FORMAT_TEXT;
  const char *outpath = NULL;
  int convergence = 0, quiet = 0, c, have_format = 0;
  batch_args ba = {.jobs = 1};
  int progress = isatty(STDERR_FILENO);
  opterr = 0; /* our own messages: getopt's would name the libtool wrapper's path */
  while ((c = getopt_long(argc, argv, ":s:f:o:qhV", longopts, NULL)) != -1) {
    switch (c) {
    case 's': sets.items[sets.n++] = optarg; break;
    case 'f':
      if (parse_format(optarg, &fmt)) {
        fprintf(stderr, "%s: --format=%s: unknown format (expected text, json or tsv)\n", prog, optarg);
        return EXIT_USAGE;
      }
      have_format = 1;
      break;
    case 'o': outpath = optarg; break;
    case 'B': ba.input = optarg; break;
    case 'J':
    case 'K':
    case 'R':
      if (batch_option(&ba, c, optarg)) return EXIT_USAGE;
      break;
    case 'C': convergence = 1; break;
    case 'W': sweeps.items[sweeps.n++] = optarg; break;
    case 'P': progress = 1; break;
    case 'N': progress = 0; break;
    case 'q': quiet = 1; break;
    case 'L':
      for (size_t i = 0; ic_scene_key_name(i); i++) /* unit "-": dimensionless */
        printf("%-24s %-5s %s\n", ic_scene_key_name(i),
               *ic_scene_key_unit(i) ? ic_scene_key_unit(i) : "-", ic_scene_key_help(i));
      return 0;
    case 'h': usage(stdout); return 0;
    case 'V':
      printf("impcontact %s\n", ic_version());
      return 0;
    case ':':
      if (optopt)
        fprintf(stderr, "%s: option requires an argument -- '%c'\n", prog, optopt);
      else
        fprintf(stderr, "%s: option '%s' requires an argument\n", prog, argv[optind - 1]);
      fprintf(stderr, "Try '%s --help' for more information.\n", prog);
      return EXIT_USAGE;
    default:
      if (optopt)
        fprintf(stderr, "%s: invalid option -- '%c'\n", prog, optopt);
      else
        fprintf(stderr, "%s: unrecognized option '%s'\n", prog, argv[optind - 1]);
      fprintf(stderr, "Try '%s --help' for more information.\n", prog);
      return EXIT_USAGE;
    }
  }
  if (argc - optind > 1) {
    fprintf(stderr, "%s: more than one scene given (%s, %s)\n", prog, argv[optind], argv[optind + 1]);
    return EXIT_USAGE;
  }
  if (batch_check(&ba, fmt, have_format, outpath, convergence || sweeps.n,
                  optind < argc ? argv[optind] : NULL))
    return EXIT_USAGE;
  ic_scene *sc = NULL;
  if (ic_scene_new(&sc)) {
    fprintf(stderr, "%s: out of memory\n", prog);
    return EXIT_SOLVER;
  }
  int st = optind < argc ? ic_scene_read_file(sc, argv[optind]) : ic_scene_load_default(sc);
  int bad = 0;
  if (st == IC_OK) st = apply_assignments(sc, &sets, "-s", "VALUE", set_cli, &bad);
  if (st == IC_OK && !bad) st = apply_assignments(sc, &sweeps, "--sweep", "LIST", sweep_cli, &bad);
  if (bad) {
    ic_scene_free(sc);
    return EXIT_USAGE;
  }
  if (st) {
    fprintf(stderr, "%s: %s\n", prog, ic_scene_message(sc));
    ic_scene_free(sc);
    return ic_status_is_input_error(st) ? EXIT_USAGE : EXIT_SOLVER;
  }

  if (ba.input) {
    int rc = run_batch(sc, &ba, fmt, outpath, quiet);
    ic_scene_free(sc);
    return rc;
  }

  output out;
  if (output_plan(&out, outpath)) {
    ic_scene_free(sc);
    output_release(&out);
    return EXIT_USAGE;
  }
  if (optind == argc && !quiet) stdin_note();

  /* Everything is made in memory first: output appears only if all of it succeeds. */
  char msg[1024] = "";
  char *buf = NULL;
  size_t len = 0;
  FILE *mem = open_memstream(&buf, &len);
  ic_result *r = NULL;
  if (!mem) {
    st = IC_ENOMEM;
  } else if (ic_scene_sweep_count(sc) > 0 || convergence) {
    if (convergence)
      st = ic_convergence_write(sc, mem, fmt, msg, sizeof msg);
    else
      st = ic_sweep_write(sc, mem, fmt, progress ? show_progress : NULL, NULL, msg, sizeof msg);
    if (st && !msg[0]) snprintf(msg, sizeof msg, "%s", ic_strerror(st));
  } else {
    /* The scene's own premises, before a solve that absurd values can make long. */
    premise_list early = {.quiet = quiet};
    ic_scene_premises(sc, premise_print, &early);
    watch w;
    int watching = progress && watch_start(&w, optind < argc ? argv[optind] : NULL);
    st = ic_solve(sc, &r);
    if (watching) watch_stop(&w);
    if (st) {
      snprintf(msg, sizeof msg, "%s", ic_result_message(r));
    } else {
      if (!quiet)
        for (size_t i = 0; i < ic_result_warning_count(r); i++)
          if (!premise_seen(&early, ic_result_warning(r, i)))
            fprintf(stderr, "%s: warning: %s\n", prog, ic_result_warning(r, i));
      st = ic_result_write(r, mem, fmt);
      if (st) snprintf(msg, sizeof msg, "cannot format the report: %s", ic_strerror(st));
    }
    premise_list_free(&early);
  }
  if (mem && fclose(mem) != 0 && !st) {
    st = IC_ENOMEM;
    snprintf(msg, sizeof msg, "%s", ic_strerror(st));
  }
  ic_result_free(r);
  ic_scene_free(sc);
  if (st) {
    fprintf(stderr, "%s: %s\n", prog, msg);
    free(buf);
    output_abandon(&out);
    return ic_status_is_input_error(st) ? EXIT_USAGE : EXIT_SOLVER;
  }
  if (msg[0] && !quiet) fprintf(stderr, "%s: warning: %s\n", prog, msg); /* the sweep's summary */
  int bad_out = output_write(&out, buf, len);
  free(buf);
  output_release(&out);
  return bad_out ? EXIT_USAGE : 0;
}

int main(int argc, char **argv) {
  strlist sets = {0}, sweeps = {0};
  sets.items = calloc((size_t)argc + 1, sizeof(char *));
  sweeps.items = calloc((size_t)argc + 1, sizeof(char *));
  int rc = sets.items && sweeps.items ? run(argc, argv, sets, sweeps) : EXIT_SOLVER;
  free(sets.items);
  free(sweeps.items);
  return rc;
}
