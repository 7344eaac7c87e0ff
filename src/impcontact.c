/* src/impcontact.c — the command-line tool: a thin layer over include/impcontact.h.
 *
 * Exit status: 0 success, 1 no trustworthy answer (solver failure, tolerance
 * not met, ill-conditioning), 2 usage or input error.
 */
#include "config.h"

#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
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
          "  -o, --output=FILE            write the report to FILE (atomically) instead of stdout\n"
          "      --convergence            table of n, error estimate, error and time per method\n"
          "      --sweep SECTION.KEY=LIST sweep a numeric key over LIST (a,b,c or start:stop:count\n"
          "                               or start:stop:count:log); repeat for a grid\n"
          "      --progress, --no-progress  force the sweep's progress bar on standard error on or\n"
          "                               off (default: on when standard error is a terminal)\n"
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
          "ill-conditioned system); 2 usage or input error.  A batch runs every line and exits\n"
          "0 if all succeeded, else 2 if any line had an input error, else 1.\n"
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

/* Output goes to a temporary file beside the target and is renamed into
 * place only when complete: a failed run leaves no file, or the old one. */
typedef struct {
  FILE *f;
  char *target, *tmp;
} output;

static int output_open(output *o, const char *path) {
  memset(o, 0, sizeof *o);
  if (!path || !strcmp(path, "-")) {
    o->f = stdout;
    return 0;
  }
  size_t n = strlen(path) + 16;
  o->tmp = malloc(n);
  o->target = strdup(path);
  if (!o->tmp || !o->target) return -1;
  snprintf(o->tmp, n, "%s.tmpXXXXXX", path);
  int fd = mkstemp(o->tmp);
  if (fd < 0) {
    fprintf(stderr, "%s: %s: cannot create output file: %s\n", prog, path, strerror(errno));
    free(o->tmp), free(o->target);
    o->tmp = o->target = NULL;
    return -1;
  }
  o->f = fdopen(fd, "w");
  if (!o->f) {
    close(fd);
    unlink(o->tmp);
    return -1;
  }
  return 0;
}

static int output_close(output *o, int commit) {
  if (!o->tmp) {
    if (fflush(stdout) != 0 || ferror(stdout)) {
      fprintf(stderr, "%s: write error on standard output\n", prog);
      return -1;
    }
    return 0;
  }
  int bad = fflush(o->f) != 0 || ferror(o->f) || fsync(fileno(o->f)) != 0;
  bad |= fclose(o->f) != 0;
  int rc = 0;
  if (commit && !bad) {
    if (rename(o->tmp, o->target) != 0) {
      fprintf(stderr, "%s: %s: cannot write output file: %s\n", prog, o->target, strerror(errno));
      rc = -1;
      unlink(o->tmp);
    }
  } else {
    if (commit) fprintf(stderr, "%s: %s: write error\n", prog, o->target);
    unlink(o->tmp);
    rc = commit ? -1 : 0;
  }
  free(o->tmp), free(o->target);
  return rc;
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

/* A progress bar on standard error, redrawn in place. */
static void show_progress(size_t done, size_t total, void *data) {
  (void)data;
  int width = 40, filled = (int)((double)width * (double)done / (double)total);
  fprintf(stderr, "\r%s: [%.*s%*s] %zu/%zu", prog, filled, "########################################",
          width - filled, "", done, total);
  if (done == total) fputc('\n', stderr);
  fflush(stderr);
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
 * torn line but the one being written), or the -o file, renamed into place
 * at the end. */
typedef struct {
  int fd;         /* -1: use out.f */
  output out;
  size_t lines;
  int quiet;
} batch_sink;

static int write_all(int fd, const char *p, size_t n) {
  while (n > 0) {
    ssize_t w = write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return -1;
    p += w, n -= (size_t)w;
  }
  return 0;
}

static int batch_write(void *data, const char *text, size_t len, const ic_batch_outcome *o) {
  batch_sink *k = data;
  if (o && o->status && !k->quiet) fprintf(stderr, "%s: %s\n", prog, o->message);
  if (k->fd >= 0) {
    if (write_all(k->fd, text, len)) {
      fprintf(stderr, "%s: write error: %s\n", prog, strerror(errno));
      return IC_EIO;
    }
    if (++k->lines % 1024 == 0) fsync(k->fd); /* bounds the loss on a crash of the machine */
  } else if (fwrite(text, 1, len, k->out.f) != len)
    return IC_EIO;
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
  if (b->resume)
    rc = resume_open(b->resume, &k, &done);
  else if (outpath && strcmp(outpath, "-"))
    rc = output_open(&k.out, outpath);
  else {
    fflush(stdout);
    k.fd = STDOUT_FILENO;
  }
  if (rc) {
    if (!stdin_input) fclose(in);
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
  } else if (k.fd < 0 && output_close(&k.out, st == IC_OK))
    st = st ? st : IC_EIO;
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
      for (size_t i = 0; ic_scene_key_name(i); i++)
        printf("%-24s %s\n", ic_scene_key_name(i), ic_scene_key_help(i));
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
  if (st == IC_OK) st = apply_assignments(sc, &sets, "-s", "VALUE", ic_scene_set, &bad);
  if (st == IC_OK && !bad) st = apply_assignments(sc, &sweeps, "--sweep", "LIST", ic_scene_add_sweep, &bad);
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

  if (ic_scene_sweep_count(sc) > 0 || convergence) {
    /* Run into memory first: output appears only if the whole table succeeds. */
    char msg[1024] = "";
    char *buf = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&buf, &len);
    if (!mem)
      st = IC_ENOMEM;
    else if (convergence)
      st = ic_convergence_write(sc, mem, fmt, msg, sizeof msg);
    else
      st = ic_sweep_write(sc, mem, fmt, progress ? show_progress : NULL, NULL, msg, sizeof msg);
    if (mem) fclose(mem);
    ic_scene_free(sc);
    if (st) {
      fprintf(stderr, "%s: %s\n", prog, msg[0] ? msg : ic_strerror(st));
      free(buf);
      return ic_status_is_input_error(st) ? EXIT_USAGE : EXIT_SOLVER;
    }
    if (msg[0] && !quiet) fprintf(stderr, "%s: warning: %s\n", prog, msg);
    output out;
    if (output_open(&out, outpath)) {
      free(buf);
      return EXIT_USAGE;
    }
    fwrite(buf, 1, len, out.f);
    free(buf);
    return output_close(&out, 1) ? EXIT_SOLVER : 0;
  }

  output out;
  ic_result *r = NULL;
  st = ic_solve(sc, &r);
  ic_scene_free(sc);
  if (st) {
    fprintf(stderr, "%s: %s\n", prog, ic_result_message(r));
    ic_result_free(r);
    return ic_status_is_input_error(st) ? EXIT_USAGE : EXIT_SOLVER;
  }
  if (!quiet)
    for (size_t i = 0; i < ic_result_warning_count(r); i++)
      fprintf(stderr, "%s: warning: %s\n", prog, ic_result_warning(r, i));
  if (output_open(&out, outpath)) {
    ic_result_free(r);
    return EXIT_USAGE;
  }
  st = ic_result_write(r, out.f, fmt);
  ic_result_free(r);
  if (output_close(&out, st == IC_OK) || st) return EXIT_SOLVER;
  return 0;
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
