/* include/impcontact.h — public interface of libimpcontact.
 *
 * Plane contact of a rigid cylinder on an elastic half-space whose boundary
 * carries periodic micro-undulations (two-parameter boundary layer model).
 *
 * Every call that can fail returns an int status: IC_OK (0) or one of the
 * IC_E* codes below; ic_strerror() names it.  Objects carry the detailed
 * message of their last failure (ic_scene_message, ic_result_message).  The
 * library never prints to stdout and never exits.  Distinct objects may be
 * used from distinct threads at the same time.
 */
#ifndef IMPCONTACT_H
#define IMPCONTACT_H

#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The package version; configure.ac's AC_INIT reads it from here (the one
 * place to change it), and tests/version.sh checks NEWS and debian/changelog
 * against it. */
#define IC_VERSION_MAJOR 0
#define IC_VERSION_MINOR 2
#define IC_VERSION_PATCH 0

/* The shared library is built with -fvisibility=hidden: exactly the functions
 * declared with IC_API below are its ABI.  A new public function needs IC_API
 * (tests/abi.sh fails otherwise) and an entry in debian/libimpcontact0.symbols
 * (make symbols). */
#if defined(__GNUC__) && __GNUC__ >= 4
#define IC_API __attribute__((visibility("default")))
#else
#define IC_API
#endif

enum {
  IC_OK = 0,
  IC_EINVAL = 1,   /* invalid scene, key or value */
  IC_ENOMEM = 2,   /* out of memory */
  IC_EIO = 3,      /* a file could not be read or written */
  IC_ENOCONV = 4,  /* an iteration did not converge */
  IC_ESING = 5,    /* singular or too ill-conditioned system */
  IC_ETOL = 6,     /* the requested tolerance could not be met */
  IC_ENONFINITE = 7, /* NaN or Inf met in a computed value */
  IC_EUNSUP = 8,   /* combination of options not supported */
  IC_ENOTFOUND = 9 /* no such key or value */
};

IC_API const char *ic_strerror(int status);
IC_API const char *ic_version(void);

/* Input/usage errors versus "no trustworthy answer": helps map to exit codes. */
IC_API int ic_status_is_input_error(int status);

/* ---------------------------------------------------------------- BLAS threads
 * UMFPACK factors the dense system blocks with the BLAS that libblas.so.3 is.  A threaded
 * BLAS (OpenBLAS, MKL, BLIS) gains nothing on blocks of this size and its workers spin between
 * calls, so each of the library's factorisations and solves runs with ic_set_blas_threads'
 * count, 1 by default, 0 to leave the BLAS as the program set it.  Where the BLAS has one
 * process-wide count (OpenBLAS with pthreads: Debian's), the library sets it while one of its
 * threads is inside UMFPACK and restores it when the last one leaves: a program that runs its
 * own BLAS calls concurrently with solves should set the count itself and pass 0 here.
 * Returns the previous count (-1 for n < 0, which changes nothing).  Thread-safe. */
IC_API int ic_set_blas_threads(int n);
/* The BLAS UMFPACK calls: "OpenBLAS", "MKL", "BLIS", "reference" or "unknown"; *threads (if
 * not NULL) gets its process-wide thread count now (1 where it has none). */
IC_API const char *ic_blas_name(int *threads);
/* For programs (not libraries): set the BLAS's process-wide thread count, as impcontact(1)
 * does at start unless OPENBLAS_NUM_THREADS, OMP_NUM_THREADS, MKL_NUM_THREADS or
 * BLIS_NUM_THREADS is set.  IC_EUNSUP when the BLAS has no such control, IC_EINVAL for n < 1. */
IC_API int ic_blas_set_program_threads(int n);

/* ---------------------------------------------------------------- scenes */

typedef struct ic_scene ic_scene;

IC_API int ic_scene_new(ic_scene **out);
IC_API void ic_scene_free(ic_scene *sc);

/* Parse an INI scene file ("-" reads standard input).  Keys given earlier by
 * ic_scene_set are not overridden by the file; later ones override it. */
IC_API int ic_scene_read_file(ic_scene *sc, const char *path);
/* Parse scene text; name is used in messages (e.g. "<builtin>"). */
IC_API int ic_scene_read_string(ic_scene *sc, const char *text, const char *name);
/* Set "section.key" to value (as if written in a scene file; overrides).
 * Messages name the place as "ic_scene_set"; ic_scene_set_origin names it origin
 * (e.g. "-s" for a command-line option, "config.ini:12" for a caller's own file). */
IC_API int ic_scene_set(ic_scene *sc, const char *section_key, const char *value);
IC_API int ic_scene_set_origin(ic_scene *sc, const char *section_key, const char *value,
                               const char *origin);
/* The built-in default scene (the steel example). */
IC_API int ic_scene_load_default(ic_scene *sc);
/* Message of the last failure on this scene ("" if none). */
IC_API const char *ic_scene_message(const ic_scene *sc);

/* Add a sweep axis: section_key a numeric key, list "a,b,c", "start:stop:count" or
 * "start:stop:count:log", or a choice key (surface.profile, solver.method, ...) and a
 * list of its values "sine,triangle".  The same as a line "section.key = list" in
 * [sweep].  Messages name the place as "ic_scene_add_sweep", or origin. */
IC_API int ic_scene_add_sweep(ic_scene *sc, const char *section_key, const char *list);
IC_API int ic_scene_add_sweep_origin(ic_scene *sc, const char *section_key, const char *list,
                                     const char *origin);
/* Number of sweep axes ([sweep] lines and ic_scene_add_sweep calls). */
IC_API size_t ic_scene_sweep_count(const ic_scene *sc);

/* Warnings that the scene's own values raise before any solve: an elastic
 * modulus or a load many orders of magnitude from anything physical.  fn is
 * called once per warning (the same texts reappear among the result's
 * warnings); returns their count, 0 also for an invalid scene (ic_solve
 * reports its error).  Lets a caller warn before a solve that such values
 * can make long. */
IC_API size_t ic_scene_premises(const ic_scene *sc, void (*fn)(const char *warning, void *data), void *data);

/* Known keys, for documentation and completion: i = 0, 1, ... until NULL. */
IC_API const char *ic_scene_key_name(size_t i);   /* "section.key" */
IC_API const char *ic_scene_key_help(size_t i);   /* one line: unit, default, range */
IC_API const char *ic_scene_key_unit(size_t i);   /* SI unit ("Pa", "N/m", ...; "" dimensionless) */
/* The values of a choice key (j = 0, 1, ... until NULL); NULL at once for other keys. */
IC_API const char *ic_scene_key_choices(size_t i, size_t j);

/* --------------------------------------------------------------- results */

typedef struct ic_result ic_result;

/* Solve the scene.  *out is allocated even on failure (except IC_ENOMEM),
 * carrying the failure message; free it with ic_result_free. */
IC_API int ic_solve(const ic_scene *sc, ic_result **out);
IC_API void ic_result_free(ic_result *r);
IC_API const char *ic_result_message(const ic_result *r);
/* The scheme that produced the answer ("enriched", "spectral", "paper",
 * "winkler", "closed-form"); the one solver.method = auto settled on. */
IC_API const char *ic_result_method(const ic_result *r);

/* Named scalar results ("lam", "a0", "alpha0", "time_s", ...).
 * IC_ENOTFOUND when the scene did not produce that value. */
IC_API int ic_result_get(const ic_result *r, const char *name, double *value);
/* Dimensionless pressure p*(s), |s| <= 1 (zero outside). */
IC_API int ic_result_pressure(const ic_result *r, double s, double *p);
/* Number and text of warnings (contact-assumption checks, model premises). */
IC_API size_t ic_result_warning_count(const ic_result *r);
IC_API const char *ic_result_warning(const ic_result *r, size_t i);
/* Every named value, for bindings and generic writers: i = 0 .. ic_result_value_count(r) - 1
 * (the same names, in report order, for every result; r may be NULL, which names them
 * alone).  *name gets the name and *value the value; returns IC_OK when the scene produced
 * it, IC_ENOTFOUND when not (or r is NULL), IC_EINVAL past the end (*name NULL).  Unlike ic_result_get it answers for a solve that failed with IC_ETOL
 * too: the last level solved, whose error estimate missed solver.tol: its lam, P_over_PH, n,
 * time_s and error_estimate.* (no value for other failures, nor the physical ones). */
IC_API size_t ic_result_value_count(const ic_result *r);
IC_API int ic_result_value(const ic_result *r, size_t i, const char **name, double *value);
/* SI unit of a named value ("m", "Pa", "N/m", "s", ...; "" dimensionless or unknown). */
IC_API const char *ic_result_unit(const char *name);

typedef enum { IC_FORMAT_TEXT = 0, IC_FORMAT_JSON = 1, IC_FORMAT_TSV = 2 } ic_format;

/* The format of a name ("text", "json", "tsv": the writers' names); IC_EINVAL for another.
 * ic_format_name gives a format's name, NULL past the last: format 0, 1, ... lists them. */
IC_API int ic_format_from_name(const char *name, ic_format *format);
IC_API const char *ic_format_name(ic_format format);

/* Write the report of a successful solve to the stream the caller owns. */
IC_API int ic_result_write(const ic_result *r, FILE *f, ic_format format);

/* ------------------------------------------------------------- sweeps */

/* Called after each grid point; done counts the points solved so far. */
typedef void (*ic_progress_fn)(size_t done, size_t total, void *data);

/* Solve every point of the sweep grid (all combinations of the axes, the
 * last axis fastest), each warm-started from its predecessor, and write one
 * table: TSV with a header line, JSON {"rows": [...]}, or aligned text.
 * Every point's scene is checked before the first solve (an invalid point is refused at once,
 * msg naming every invalid point); nothing is written unless every point succeeds.  On
 * success msg is empty, or
 * summarises the points that raised warnings (each row counts its own). */
IC_API int ic_sweep_write(const ic_scene *sc, FILE *f, ic_format format, ic_progress_fn progress,
                          void *data, char *msg, size_t msglen);

/* Called with each solved sweep point (index 0 .. total - 1, the order of ic_sweep_write's
 * rows); result is valid during the call.  Return IC_OK to go on; any other status stops the
 * sweep and ic_sweep_run returns it. */
typedef int (*ic_sweep_point_fn)(void *data, size_t index, size_t total, const ic_result *result);

/* The sweep of ic_sweep_write, warm starts and all, handing each point's result to fn
 * instead of writing a table.  Stops at the first point that fails: msg names it as
 * ic_sweep_write's does ("sweep point 3 (load.P = 2e5): ..."). */
IC_API int ic_sweep_run(const ic_scene *sc, ic_sweep_point_fn fn, void *data, char *msg, size_t msglen);

/* ------------------------------------------------------------- batches */

/* One set of overrides for the base scene: n pairs "section.key" = value
 * (text, as for ic_scene_set).  id is the caller's name for the set, passed
 * back untouched (may be NULL).  where (may be NULL) names the set in
 * messages instead of "-s", e.g. "study.jsonl:7".  error, if not NULL, marks
 * a set the caller could not read: it is not solved but reported, in its
 * place, with status IC_EINVAL and that message. */
typedef struct {
  const char *id;
  const char *where;
  size_t n;
  const char *const *keys;
  const char *const *values;
  const char *error;
} ic_batch_item;

/* Fill *item and return 1; return 0 at the end of the input, or -1 to stop
 * the batch (ic_batch_run then returns IC_EIO).  The item's strings need only
 * live until the next call: the engine copies them. */
typedef int (*ic_batch_next_fn)(void *data, ic_batch_item *item);

/* One finished set, handed back in input order. */
typedef struct {
  size_t index;             /* 0, 1, ...: position among the sets next gave */
  const char *id;           /* the item's id (NULL if it had none) */
  int status;               /* IC_OK, or why there is no answer (ic_status_is_input_error) */
  const ic_result *result;  /* the solve when status is IC_OK, else NULL; valid during the call */
  const char *message;      /* "" on success, else what failed (key, value, reason) */
} ic_batch_outcome;

/* Return IC_OK to go on; any other status stops the batch and ic_batch_run
 * returns it. */
typedef int (*ic_batch_result_fn)(void *data, const ic_batch_outcome *outcome);

typedef struct {
  int jobs;      /* solver threads: 1 solves in the calling thread; 0: one per available core */
  size_t queue;  /* sets in flight at most (read, solving or waiting for their turn);
                    0: 16 * jobs, at most 256 (or 2 * jobs) */
} ic_batch_options;

/* Solve the base scene with each override set from next, on opt->jobs threads
 * (opt NULL: one), and call on_result once per set, in input order, always
 * from the calling thread (next too), one call at a time.  Each set starts
 * from a fresh copy of base and a cold solve, so the outcomes do not depend
 * on jobs.  A failing set does not stop the batch.  Returns IC_OK when the
 * input was used up, IC_EINVAL for bad arguments (a base with sweep axes),
 * IC_ENOMEM, IC_EIO when next returned -1, or the status on_result stopped
 * with; msg says why. */
IC_API int ic_batch_run(const ic_scene *base, ic_batch_next_fn next, void *next_data,
                        ic_batch_result_fn on_result, void *result_data, const ic_batch_options *opt,
                        char *msg, size_t msglen);

/* JSON Lines on top of ic_batch_run (impcontact --batch): each input line is
 * one flat JSON object {"id": ..., "section.key": value, ...}; each output line
 * {"id": ..., <the members of the JSON report>, "inputs": {<the line's overrides>}} or
 * {"id": ..., "error": "...", "status": 1|2, "inputs": {...}} ("inputs" left out for a line
 * that did not parse); or, for IC_FORMAT_TSV, a header and one row per line, the overrides
 * in its last column. */
typedef struct ic_batch_idset ic_batch_idset;

/* Called with each whole output line (ending in a newline) in input order;
 * outcome is NULL for the TSV header.  Return IC_OK to go on. */
typedef int (*ic_batch_write_fn)(void *data, const char *text, size_t len,
                                 const ic_batch_outcome *outcome);

typedef struct {
  int jobs;                    /* as in ic_batch_options */
  ic_format format;            /* IC_FORMAT_JSON (JSON Lines) or IC_FORMAT_TSV */
  size_t shard_k, shard_n;     /* shard_n > 0: only input lines shard_k, shard_k + shard_n, ... (1-based) */
  const ic_batch_idset *skip;  /* ids already done (ic_batch_scan_output), or NULL */
  int no_header;               /* IC_FORMAT_TSV: leave the header out */
} ic_batch_jsonl_options;

typedef struct {
  size_t lines;     /* input lines read (all shards) */
  size_t solved;    /* lines of this shard with an answer */
  size_t failed;    /* ... without a trustworthy answer (status 1) */
  size_t invalid;   /* ... with an input error (status 2) */
  size_t skipped;   /* ... whose id was in opt->skip */
} ic_batch_counts;

/* Run the JSON Lines batch from in (named name in messages).  Returns as
 * ic_batch_run; counts (may be NULL) are filled in either way. */
IC_API int ic_batch_jsonl(const ic_scene *base, FILE *in, const char *name, ic_batch_write_fn write,
                          void *write_data, const ic_batch_jsonl_options *opt, ic_batch_counts *counts,
                          char *msg, size_t msglen);

/* Read an earlier JSON Lines output: the ids of its complete lines (a last
 * line without its newline is torn and does not count) into *ids, and in
 * *keep the length in bytes of those complete lines. */
IC_API int ic_batch_scan_output(FILE *prev, ic_batch_idset **ids, long long *keep, char *msg,
                                size_t msglen);
IC_API size_t ic_batch_idset_count(const ic_batch_idset *ids);
IC_API void ic_batch_idset_free(ic_batch_idset *ids);

/* ---------------------------------------------------- convergence study */

/* Table of n, error estimate, error against the finest solve and time for
 * every method; written in the given format. */
IC_API int ic_convergence_write(const ic_scene *sc, FILE *f, ic_format format, char *msg,
                                size_t msglen);

/* ------------------------------------------------------- explicit solution */

/* The same body solved without the layer model: the undulations of the scene's surface
 * profile drawn on a grid of explicit.points_per_period cells per period (at amplitude 0,
 * explicit.cells_per_width cells per Hertz half-width), the elastic half-plane's pressure
 * found by the constrained conjugate gradient of Polonsky & Keer with FFT convolutions
 * (doc/explicit.md).  A physical full-problem scene (load.P) with a surface profile; others
 * are refused with IC_EINVAL (IC_EUNSUP: a moment, or the sharp flat punch). */
typedef struct ic_explicit ic_explicit;

/* *out is allocated even on failure (except IC_ENOMEM), carrying the message. */
IC_API int ic_explicit_solve(const ic_scene *sc, ic_explicit **out);
/* Where a running explicit solve is: the grid level being solved (1 .. levels, the coarsest
 * first; a window that grows starts the count again with window > 1), its cells, the
 * conjugate gradient's iteration on it and its last relative change of the pressure (the
 * stop is explicit.tol), and done, the fraction of the window's work in [0, 1] (the levels
 * weighted by their cells, the current one's share by log(change) / log(tol)). */
typedef struct {
  size_t window, level, levels, cells, iteration;
  double change, done;
} ic_explicit_progress;
/* Called from the solving thread, after every iteration; it must return quickly. */
typedef void (*ic_explicit_progress_fn)(const ic_explicit_progress *pg, void *data);
typedef struct {
  int jobs;                         /* FFTW threads per transform: 1 (and the default: opt NULL)
                                       none; 0: one per available core */
  ic_explicit_progress_fn progress; /* NULL: none */
  void *data;
} ic_explicit_options;
/* ic_explicit_solve with options (opt may be NULL: ic_explicit_solve's defaults). */
IC_API int ic_explicit_solve_with(const ic_scene *sc, const ic_explicit_options *opt, ic_explicit **out);
IC_API void ic_explicit_free(ic_explicit *e);
IC_API const char *ic_explicit_message(const ic_explicit *e);
/* Named values: "a0" (half the distance of the outermost contact ends, m), "contact_left",
 * "contact_right" (m), "spots" (count), "contact_fraction" (contact length within the ends),
 * "a_moment" (2 sqrt(int x^2 p dx / P), m), "p_max" (peak local pressure, Pa), "p_period_max"
 * (peak of the pressure averaged over one period, Pa), "approach" (m), "grid_points",
 * "iterations", "time_s", "error_estimate.<quantity>" (relative), "order.a0" (observed),
 * "a0_extrapolated"; after ic_explicit_compare "a_moment_model" and, when found, "H_match".
 * IC_ENOTFOUND when not produced. */
IC_API int ic_explicit_get(const ic_explicit *e, const char *name, double *value);
/* Contact spots in increasing x: count, and spot i's ends (m). */
IC_API size_t ic_explicit_spot_count(const ic_explicit *e);
IC_API int ic_explicit_spot(const ic_explicit *e, size_t i, double *left, double *right);
/* The grid: its cell count, cell i centred at x0 + (i + 1/2) dx. */
IC_API size_t ic_explicit_grid(const ic_explicit *e, double *x0, double *dx);
/* The pressure at x (Pa; 0 outside the window) and its average over the period centred at x
 * (either pointer may be NULL; IC_ENOTFOUND for p_period at amplitude 0). */
IC_API int ic_explicit_pressure(const ic_explicit *e, double x, double *p, double *p_period);
/* The comparison with the model of the same scene: the model's a_moment, the layer depth
 * H_match at which the model's a_moment equals the explicit one (surface.H from just above the
 * profile's depth up to 100 times the scene's; absent when no root lies there), and the load
 * curve (explicit.load_curve loads).  Solves the model repeatedly. */
IC_API int ic_explicit_compare(const ic_scene *sc, const ic_result *model, ic_explicit *e);
/* Write the comparison report: the model's report (its usual members) and the explicit
 * solution beside it; JSON adds the object "explicit"; TSV is the table of quantities, or
 * with output.pressure = yes the pressures on the explicit grid. */
IC_API int ic_explicit_write(const ic_result *model, const ic_explicit *e, FILE *f, ic_format format);

#ifdef __cplusplus
}
#endif

#endif
