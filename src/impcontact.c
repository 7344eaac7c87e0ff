/* src/impcontact.c — the command-line tool: a thin layer over include/impcontact.h.
 *
 * Exit status: 0 success, 1 no trustworthy answer (solver failure, tolerance
 * not met, ill-conditioning), 2 usage or input error.
 */
#include "config.h"

#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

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
          "                               or start:stop:count:log), or a choice key over a list\n"
          "                               of its values (surface.profile=sine,triangle);\n"
          "                               repeat for a grid\n"
          "      --progress, --no-progress  force the sweep's progress bar on standard error on or\n"
          "                               off (default: on when standard error is a terminal)\n"
          "      --list-keys              list every scene key with its unit and range\n"
          "  -q, --quiet                  do not repeat warnings on standard error\n"
          "  -h, --help                   show this help and exit\n"
          "  -V, --version                show the version and exit\n"
          "\n"
          "Exit status: 0 success; 1 no trustworthy answer (solver failure, tolerance not met,\n"
          "ill-conditioned system); 2 usage or input error.\n"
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

/* Everything after the option lists are allocated; main frees them on every path. */
static int run(int argc, char **argv, strlist sets, strlist sweeps) {
  static const struct option longopts[] = {
      {"set", required_argument, NULL, 's'},      {"format", required_argument, NULL, 'f'},
      {"output", required_argument, NULL, 'o'},   {"convergence", no_argument, NULL, 'C'},
      {"list-keys", no_argument, NULL, 'L'},      {"quiet", no_argument, NULL, 'q'},
      {"sweep", required_argument, NULL, 'W'},    {"progress", no_argument, NULL, 'P'},
      {"no-progress", no_argument, NULL, 'N'},
      {"help", no_argument, NULL, 'h'},           {"version", no_argument, NULL, 'V'},
      {NULL, 0, NULL, 0}};
  ic_format fmt = IC_FORMAT_TEXT;
  const char *outpath = NULL;
  int convergence = 0, quiet = 0, c;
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
      break;
    case 'o': outpath = optarg; break;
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
