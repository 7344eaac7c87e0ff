/* src/cli/impcontact.c — the command-line tool: a thin layer over include/impcontact.h.
 * This file reads the options, builds the scene and runs one solve, sweep or
 * convergence study; cli/output.c writes the report (-o), cli/progress.c
 * shows progress, cli/batch.c runs --batch.
 *
 * Exit status: 0 success, 1 no trustworthy answer (solver failure, tolerance
 * not met, ill-conditioning), 2 usage or input error, or an output that cannot
 * be written.
 */
#include "config.h"

#include <getopt.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "impcontact.h"
#include "cli/cli.h"
#include "cli/batch.h"
#include "cli/output.h"
#include "cli/progress.h"

const char prog[] = "impcontact";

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
          "      --explicit               also solve the body explicitly (undulations drawn on a\n"
          "                               grid, no layer model) and report both side by side\n"
          "      --sweep SECTION.KEY=LIST sweep a numeric key over LIST (a,b,c or start:stop:count\n"
          "                               or start:stop:count:log), or a choice key over a list\n"
          "                               of its values (surface.profile=sine,triangle);\n"
          "                               repeat for a grid\n"
          "      --progress, --no-progress  force the sweep's progress bar, or a long solve's\n"
          "                               progress line, on standard error on or off\n"
          "                               (default: on when standard error is a terminal)\n"
          "      --batch FILE             solve one line of JSON overrides per line of FILE ('-':\n"
          "                               standard input) on the scene; write JSON Lines (or TSV)\n"
          "      --jobs N                 batch: solve on N threads; --explicit: N threads per\n"
          "                               transform (0: one per core; default 1)\n"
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

static int parse_format(const char *s, ic_format *fmt) { return ic_format_from_name(s, fmt) ? -1 : 0; }

/* "text, json or tsv": the library's formats, as the message of an unknown one lists them */
static void format_names(char *buf, size_t len) {
  size_t n = 0, l = 0;
  while (ic_format_name((ic_format)n)) n++;
  buf[0] = '\0';
  for (size_t i = 0; i < n && l < len; i++)
    l += (size_t)snprintf(buf + l, len - l, "%s%s", i == 0 ? "" : i + 1 == n ? " or " : ", ",
                          ic_format_name((ic_format)i));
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

/* What the command line asks for. */
typedef struct {
  ic_format fmt;
  int have_format; /* --format given */
  const char *outpath;
  int convergence, quiet, progress, explicit_solve;
  strlist sets, sweeps;
  batch_args batch;
  const char *scene; /* the operand; NULL: the default scene */
} cli_options;

static void list_keys(void) {
  for (size_t i = 0; ic_scene_key_name(i); i++) /* unit "-": dimensionless */
    printf("%-24s %-5s %s\n", ic_scene_key_name(i),
           *ic_scene_key_unit(i) ? ic_scene_key_unit(i) : "-", ic_scene_key_help(i));
}

/* getopt's ':' (missing argument) or '?' for the option just read, in getopt's words. */
static int option_error(int c, char **argv) {
  if (c == ':') {
    if (optopt)
      fprintf(stderr, "%s: option requires an argument -- '%c'\n", prog, optopt);
    else
      fprintf(stderr, "%s: option '%s' requires an argument\n", prog, argv[optind - 1]);
  } else {
    if (optopt)
      fprintf(stderr, "%s: invalid option -- '%c'\n", prog, optopt);
    else
      fprintf(stderr, "%s: unrecognized option '%s'\n", prog, argv[optind - 1]);
  }
  fprintf(stderr, "Try '%s --help' for more information.\n", prog);
  return EXIT_USAGE;
}

/* Read the options into o (whose lists hold argc items).  -1 to go on, else
 * the exit status: --help, --version and --list-keys are done here. */
static int parse_options(int argc, char **argv, cli_options *o) {
  static const struct option longopts[] = {
      {"set", required_argument, NULL, 's'},      {"format", required_argument, NULL, 'f'},
      {"output", required_argument, NULL, 'o'},   {"convergence", no_argument, NULL, 'C'},
      {"list-keys", no_argument, NULL, 'L'},      {"quiet", no_argument, NULL, 'q'},
      {"sweep", required_argument, NULL, 'W'},    {"progress", no_argument, NULL, 'P'},
      {"no-progress", no_argument, NULL, 'N'},    {"explicit", no_argument, NULL, 'X'},
      {"batch", required_argument, NULL, 'B'},    {"jobs", required_argument, NULL, 'J'},
      {"shard", required_argument, NULL, 'K'},    {"resume", required_argument, NULL, 'R'},
      {"help", no_argument, NULL, 'h'},           {"version", no_argument, NULL, 'V'},
      {NULL, 0, NULL, 0}};
  int c;
  opterr = 0; /* our own messages: getopt's would name the libtool wrapper's path */
  while ((c = getopt_long(argc, argv, ":s:f:o:qhV", longopts, NULL)) != -1) {
    switch (c) {
    case 's': o->sets.items[o->sets.n++] = optarg; break;
    case 'f':
      if (parse_format(optarg, &o->fmt)) {
        char names[64];
        format_names(names, sizeof names);
        fprintf(stderr, "%s: --format=%s: unknown format (expected %s)\n", prog, optarg, names);
        return EXIT_USAGE;
      }
      o->have_format = 1;
      break;
    case 'o': o->outpath = optarg; break;
    case 'B': o->batch.input = optarg; break;
    case 'J':
    case 'K':
    case 'R':
      if (batch_option(&o->batch, c, optarg)) return EXIT_USAGE;
      break;
    case 'C': o->convergence = 1; break;
    case 'X': o->explicit_solve = 1; break;
    case 'W': o->sweeps.items[o->sweeps.n++] = optarg; break;
    case 'P': o->progress = 1; break;
    case 'N': o->progress = 0; break;
    case 'q': o->quiet = 1; break;
    case 'L': list_keys(); return 0;
    case 'h': usage(stdout); return 0;
    case 'V':
      printf("impcontact %s\n", ic_version());
      return 0;
    default: return option_error(c, argv);
    }
  }
  /* An item without '=' first: "-s surface.amplitude 1e-6" leaves 1e-6 as a second scene */
  const strlist *lists[] = {&o->sets, &o->sweeps};
  for (size_t l = 0; l < 2; l++)
    for (size_t i = 0; i < lists[l]->n; i++)
      if (!strchr(lists[l]->items[i], '=')) {
        const char *opt = l ? "--sweep" : "-s", *what = l ? "LIST" : "VALUE";
        if (optind < argc)
          fprintf(stderr, "%s: %s %s: expected SECTION.KEY=%s, with '=' (did you mean %s %s=%s?)\n", prog, opt,
                  lists[l]->items[i], what, opt, lists[l]->items[i], argv[optind]);
        else
          fprintf(stderr, "%s: %s %s: expected SECTION.KEY=%s, with '='\n", prog, opt, lists[l]->items[i], what);
        return EXIT_USAGE;
      }
  if (argc - optind > 1) {
    fprintf(stderr, "%s: more than one scene given (%s, %s)\n", prog, argv[optind], argv[optind + 1]);
    return EXIT_USAGE;
  }
  o->scene = optind < argc ? argv[optind] : NULL;
  return -1;
}

/* The scene file (or the default scene) with the -s and --sweep items applied.
 * -1 with *out set, or the exit status (message printed). */
static int load_scene(cli_options *o, ic_scene **out) {
  ic_scene *sc = NULL;
  if (ic_scene_new(&sc)) {
    fprintf(stderr, "%s: out of memory\n", prog);
    return EXIT_SOLVER;
  }
  int st = o->scene ? ic_scene_read_file(sc, o->scene) : ic_scene_load_default(sc);
  int bad = 0;
  if (st == IC_OK) st = apply_assignments(sc, &o->sets, "-s", "VALUE", set_cli, &bad);
  if (st == IC_OK && !bad) st = apply_assignments(sc, &o->sweeps, "--sweep", "LIST", sweep_cli, &bad);
  if (bad) {
    ic_scene_free(sc);
    return EXIT_USAGE;
  }
  if (st) {
    fprintf(stderr, "%s: %s\n", prog, ic_scene_message(sc));
    ic_scene_free(sc);
    return ic_status_is_input_error(st) ? EXIT_USAGE : EXIT_SOLVER;
  }
  *out = sc;
  return -1;
}

/* --explicit: the explicit solution of the same scene beside the model's r, into mem. */
static int solve_explicit(const ic_scene *sc, const cli_options *o, const ic_result *r, FILE *mem, char *msg,
                          size_t msglen) {
  ic_explicit *e = NULL;
  watch w;
  int watching = o->progress && watch_start(&w, o->scene);
  ic_explicit_options xo = {o->batch.jobs, watching ? watch_explicit : NULL, &w};
  int st = ic_explicit_solve_with(sc, &xo, &e);
  if (watching) watch_note(&w, " (explicit: comparing with the model)");
  if (!st) st = ic_explicit_compare(sc, r, e);
  if (watching) watch_stop(&w);
  if (st) {
    snprintf(msg, msglen, "--explicit: %s", e && *ic_explicit_message(e) ? ic_explicit_message(e) : ic_strerror(st));
  } else {
    st = ic_explicit_write(r, e, mem, o->fmt);
    if (st) snprintf(msg, msglen, "cannot format the report: %s", ic_strerror(st));
  }
  ic_explicit_free(e);
  return st;
}

/* One solve, its report into mem.  The scene's premises are printed before
 * the solve (which absurd values can make long), and the result's warnings
 * after it, without repeating them. */
static int solve_single(const ic_scene *sc, const cli_options *o, FILE *mem, char *msg,
                        size_t msglen) {
  premise_list early = {.quiet = o->quiet};
  ic_scene_premises(sc, premise_print, &early);
  ic_result *r = NULL;
  watch w;
  int watching = o->progress && watch_start(&w, o->scene);
  int st = ic_solve(sc, &r);
  if (watching) watch_stop(&w);
  if (st) {
    snprintf(msg, msglen, "%s", ic_result_message(r));
  } else {
    if (!o->quiet)
      for (size_t i = 0; i < ic_result_warning_count(r); i++)
        if (!premise_seen(&early, ic_result_warning(r, i)))
          fprintf(stderr, "%s: warning: %s\n", prog, ic_result_warning(r, i));
    if (o->explicit_solve) {
      st = solve_explicit(sc, o, r, mem, msg, msglen);
    } else {
      st = ic_result_write(r, mem, o->fmt);
      if (st) snprintf(msg, msglen, "cannot format the report: %s", ic_strerror(st));
    }
  }
  premise_list_free(&early);
  ic_result_free(r);
  return st;
}

/* The whole report in memory (output appears only if all of it succeeds):
 * a sweep, the convergence study, or one solve.  *msg: the failure, or a
 * sweep's summary warning. */
static int make_report(const ic_scene *sc, const cli_options *o, char **buf, size_t *len,
                       char *msg, size_t msglen) {
  int st;
  FILE *mem = open_memstream(buf, len);
  if (!mem) return IC_ENOMEM;
  if (ic_scene_sweep_count(sc) > 0 || o->convergence) {
    if (o->convergence)
      st = ic_convergence_write(sc, mem, o->fmt, msg, msglen);
    else
      st = ic_sweep_write(sc, mem, o->fmt, o->progress ? show_progress : NULL, NULL, msg, msglen);
    if (st && !msg[0]) snprintf(msg, msglen, "%s", ic_strerror(st));
  } else {
    st = solve_single(sc, o, mem, msg, msglen);
  }
  if (fclose(mem) != 0 && !st) {
    st = IC_ENOMEM;
    snprintf(msg, msglen, "%s", ic_strerror(st));
  }
  return st;
}

/* Everything after the option lists are allocated; main frees them on every path. */
static int run(int argc, char **argv, cli_options *o) {
  int rc = parse_options(argc, argv, o);
  if (rc >= 0) return rc;
  if (batch_check(&o->batch, o->fmt, o->have_format, o->outpath, o->convergence || o->sweeps.n,
                  o->explicit_solve, o->scene))
    return EXIT_USAGE;
  ic_scene *sc = NULL;
  if ((rc = load_scene(o, &sc)) >= 0) return rc;
  if (o->explicit_solve && (o->convergence || o->batch.input || ic_scene_sweep_count(sc) > 0)) {
    fprintf(stderr, "%s: --explicit solves one scene: not with %s\n", prog,
            o->convergence ? "--convergence" : o->batch.input ? "--batch" : "a sweep (--sweep or [sweep])");
    ic_scene_free(sc);
    return EXIT_USAGE;
  }
  if (o->batch.input) {
    rc = run_batch(sc, &o->batch, o->fmt, o->outpath, o->quiet);
    ic_scene_free(sc);
    return rc;
  }
  output out;
  if (output_plan(&out, o->outpath)) {
    ic_scene_free(sc);
    output_release(&out);
    return EXIT_USAGE;
  }
  if (!o->scene && !o->quiet) stdin_note();
  char msg[1024] = "", *buf = NULL;
  size_t len = 0;
  int st = make_report(sc, o, &buf, &len, msg, sizeof msg);
  ic_scene_free(sc);
  if (st) {
    fprintf(stderr, "%s: %s\n", prog, msg);
    free(buf);
    output_abandon(&out);
    return ic_status_is_input_error(st) ? EXIT_USAGE : EXIT_SOLVER;
  }
  if (msg[0] && !o->quiet) fprintf(stderr, "%s: warning: %s\n", prog, msg); /* the sweep's summary */
  int bad_out = output_write(&out, buf, len);
  free(buf);
  output_release(&out);
  return bad_out ? EXIT_USAGE : 0;
}

/* One BLAS thread per solve thread (batch --jobs N runs N of them): the blocks are too small
 * for a threaded BLAS to gain, and its idle workers spin.  The program's choice, so it is made
 * here, and a user's own setting of the BLAS's variables is kept (impcontact(1), ENVIRONMENT). */
static void blas_policy(void) {
  static const char *const vars[] = {"OPENBLAS_NUM_THREADS", "GOTO_NUM_THREADS", "OMP_NUM_THREADS",
                                     "MKL_NUM_THREADS", "BLIS_NUM_THREADS"};
  for (size_t i = 0; i < sizeof vars / sizeof vars[0]; i++)
    if (getenv(vars[i])) {
      ic_set_blas_threads(0);
      return;
    }
  (void)ic_blas_set_program_threads(1); /* IC_EUNSUP: an unthreaded BLAS */
}

int main(int argc, char **argv) {
  blas_policy();
  cli_options o = {.fmt = IC_FORMAT_TEXT, .progress = isatty(STDERR_FILENO), .batch = {.jobs = 1}};
  o.sets.items = calloc((size_t)argc + 1, sizeof(char *));
  o.sweeps.items = calloc((size_t)argc + 1, sizeof(char *));
  int rc = o.sets.items && o.sweeps.items ? run(argc, argv, &o) : EXIT_SOLVER;
  free(o.sets.items);
  free(o.sweeps.items);
  return rc;
}
