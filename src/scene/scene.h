/* src/scene/scene.h — scene files: the key table, parsing, per-key validation.
 *
 * A scene is an INI file: "[section]", "key = value", '#' comments, SI units.
 * Every key the library knows is one row of a table (scene.c); the parser,
 * the validation, "did you mean" suggestions and the documentation test all
 * read that one table.
 */
#ifndef IC_SCENE_H
#define IC_SCENE_H

#include <stddef.h>

#include "impcontact.h"

typedef enum {
  IC_K_MODEL_ALPHA0,
  IC_K_MODEL_BETA0,
  IC_K_MODEL_KAPPA,
  IC_K_LAYER_T,
  IC_K_LAYER_K,
  IC_K_MATERIAL_E,
  IC_K_MATERIAL_NU,
  IC_K_MATERIAL_MU,
  IC_K_PUNCH_R,
  IC_K_PUNCH_PROFILE,
  IC_K_PUNCH_EXPONENT,
  IC_K_PUNCH_COEFFICIENT,
  IC_K_PUNCH_FLAT_HALFWIDTH,
  IC_K_PUNCH_TABLE,
  IC_K_PUNCH_TILT,
  IC_K_PUNCH_E,
  IC_K_PUNCH_NU,
  IC_K_LOAD_A0,
  IC_K_LOAD_P,
  IC_K_LOAD_M,
  IC_K_LOAD_ECCENTRICITY,
  IC_K_SURFACE_PROFILE,
  IC_K_SURFACE_AMPLITUDE,
  IC_K_SURFACE_PERIOD,
  IC_K_SURFACE_H,
  IC_K_SURFACE_SHAPE,
  IC_K_SURFACE_DECAY,
  IC_K_SURFACE_DECAY_GAMMA,
  IC_K_SURFACE_TABLE,
  IC_K_SURFACE_SHAPE_TABLE,
  IC_K_SURFACE_FOLD,
  IC_K_SURFACE_DETREND,
  IC_K_SOLVER_METHOD,
  IC_K_SOLVER_N,
  IC_K_SOLVER_TOL,
  IC_K_SOLVER_N_MAX,
  IC_K_SOLVER_NONLINEAR,
  IC_K_OUTPUT_PRESSURE,
  IC_K_OUTPUT_POINTS,
  IC_K_OUTPUT_FLAT_LAYER,
  IC_K_EXPLICIT_POINTS_PER_PERIOD,
  IC_K_EXPLICIT_CELLS_PER_WIDTH,
  IC_K_EXPLICIT_TOL,
  IC_K_EXPLICIT_LOAD_CURVE,
  IC_NKEYS
} ic_key;

typedef enum { IC_ORIGIN_UNSET = 0, IC_ORIGIN_DEFAULT, IC_ORIGIN_FILE, IC_ORIGIN_OVERRIDE } ic_origin;

typedef struct {
  ic_origin origin;
  double num;      /* numbers, integers, booleans (0/1) */
  int choice;      /* index into the key's choice list */
  char *text;      /* the value as written */
  char *where;     /* "file:line" or "-s" for overrides */
} ic_value;

/* One axis of a parameter sweep: a numeric key and its values. */
#define IC_MAX_SWEEPS 8
typedef struct {
  ic_key key;
  double *values;
  size_t count;
  int choice;  /* a choice key: values are indices into its choice list */
  char *where; /* "file:line" or "--sweep" */
} ic_sweep_axis;

struct ic_scene {
  ic_value v[IC_NKEYS];
  char *dir;       /* directory of the scene file, for relative table paths */
  char *name;      /* the scene file as named in messages (NULL: built-in or -s only) */
  ic_sweep_axis sweeps[IC_MAX_SWEEPS];
  size_t nsweeps;
  char msg[1024];
};

/* Is the key set by any origin / set by the user (file or override)? */
int ic_scene_user_set(const ic_scene *sc, ic_key k);
double ic_scene_num(const ic_scene *sc, ic_key k);
int ic_scene_choice(const ic_scene *sc, ic_key k);
const char *ic_scene_text(const ic_scene *sc, ic_key k);
const char *ic_scene_name(ic_key k);   /* "section.key" */

/* Write "where: section.key = value: what" into msg and return IC_EINVAL. */
int ic_scene_fail(const ic_scene *sc, char *msg, size_t len, ic_key k, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

/* A deep copy (sweeps included). */
int ic_scene_clone(const ic_scene *sc, ic_scene **out);
/* Is k a numeric key (can be swept over ranges)? */
int ic_scene_key_numeric(ic_key k);
/* The name of choice number `choice` of a choice key (NULL if none). */
const char *ic_scene_choice_name(ic_key k, int choice);

/* Choice lists (index = value of ic_scene_choice). */
/* solver.method: its first choice is auto; the others are scheme names (ic_scheme_by_name). */
enum { IC_METHOD_AUTO = 0 };
enum { IC_NONLINEAR_KINSOL = 0, IC_NONLINEAR_BRACKET };
enum { IC_PUNCH_CYLINDER = 0, IC_PUNCH_POWER, IC_PUNCH_FLAT, IC_PUNCH_TABLE };
enum { IC_PROFILE_NONE = 0, IC_PROFILE_SINE, IC_PROFILE_TRIANGLE, IC_PROFILE_TABLE };
enum { IC_SHAPE_SINE = 0, IC_SHAPE_SAWTOOTH, IC_SHAPE_TABLE };
enum { IC_DECAY_LINEAR = 0, IC_DECAY_QUADRATIC, IC_DECAY_SINH };

#endif
