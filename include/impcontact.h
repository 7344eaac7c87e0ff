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

/* ---------------------------------------------------------------- scenes */

typedef struct ic_scene ic_scene;

IC_API int ic_scene_new(ic_scene **out);
IC_API void ic_scene_free(ic_scene *sc);

/* Parse an INI scene file ("-" reads standard input).  Keys given earlier by
 * ic_scene_set are not overridden by the file; later ones override it. */
IC_API int ic_scene_read_file(ic_scene *sc, const char *path);
/* Parse scene text; name is used in messages (e.g. "<builtin>"). */
IC_API int ic_scene_read_string(ic_scene *sc, const char *text, const char *name);
/* Set "section.key" to value (as if written in a scene file; overrides). */
IC_API int ic_scene_set(ic_scene *sc, const char *section_key, const char *value);
/* The built-in default scene (the steel example). */
IC_API int ic_scene_load_default(ic_scene *sc);
/* Message of the last failure on this scene ("" if none). */
IC_API const char *ic_scene_message(const ic_scene *sc);

/* Add a sweep axis: section_key a numeric key, list "a,b,c", "start:stop:count" or
 * "start:stop:count:log".  The same as a line "section.key = list" in [sweep]. */
IC_API int ic_scene_add_sweep(ic_scene *sc, const char *section_key, const char *list);
/* Number of sweep axes ([sweep] lines and ic_scene_add_sweep calls). */
IC_API size_t ic_scene_sweep_count(const ic_scene *sc);

/* Known keys, for documentation and completion: i = 0, 1, ... until NULL. */
IC_API const char *ic_scene_key_name(size_t i);   /* "section.key" */
IC_API const char *ic_scene_key_help(size_t i);   /* one line: unit, default, range */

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

typedef enum { IC_FORMAT_TEXT = 0, IC_FORMAT_JSON = 1, IC_FORMAT_TSV = 2 } ic_format;

/* Write the report of a successful solve to the stream the caller owns. */
IC_API int ic_result_write(const ic_result *r, FILE *f, ic_format format);

/* ------------------------------------------------------------- sweeps */

/* Called after each grid point; done counts the points solved so far. */
typedef void (*ic_progress_fn)(size_t done, size_t total, void *data);

/* Solve every point of the sweep grid (all combinations of the axes, the
 * last axis fastest), each warm-started from its predecessor, and write one
 * table: TSV with a header line, JSON {"rows": [...]}, or aligned text.
 * Nothing is written unless every point succeeds.  On success msg is empty, or
 * summarises the points that raised warnings (each row counts its own). */
IC_API int ic_sweep_write(const ic_scene *sc, FILE *f, ic_format format, ic_progress_fn progress,
                          void *data, char *msg, size_t msglen);

/* ---------------------------------------------------- convergence study */

/* Table of n, error estimate, error against the finest solve and time for
 * every method; written in the given format. */
IC_API int ic_convergence_write(const ic_scene *sc, FILE *f, ic_format format, char *msg,
                                size_t msglen);

#ifdef __cplusplus
}
#endif

#endif
