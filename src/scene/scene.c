/* src/scene/scene.c — scene parsing and per-key validation (the first pipeline stage).
 *
 * The key table below is the single source of truth for which keys exist,
 * their type, unit, range and meaning.  Cross-key rules (which problem a
 * scene describes, conflicting keys) live in plan.c, which reads the parsed
 * scene.
 */
#include "config.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "scene/scene.h"
#include "util/util.h"

typedef enum { T_REAL, T_INT, T_CHOICE, T_BOOL, T_PATH } key_type;

/* Range flags: lower/upper bound, open (strict) or closed. */
enum { R_NONE = 0, R_LO = 1, R_LO_OPEN = 2, R_HI = 4, R_HI_OPEN = 8 };

typedef struct {
  const char *name;      /* section.key */
  key_type type;
  const char *unit;      /* "" for dimensionless */
  int range;
  double lo, hi;
  const char *const *choices; /* NULL-terminated, T_CHOICE only */
  const char *help;
} key_info;

static const char *const methods[] = {"auto", "spectral", "paper", "enriched", "mapped", "panel", NULL};
static const char *const nonlinears[] = {"kinsol", "bracket", NULL};
static const char *const punches[] = {"cylinder", "power", "flat", "table", NULL};
static const char *const profiles[] = {"none", "sine", "triangle", "table", NULL};
static const char *const shapes[] = {"sine", "sawtooth", "table", NULL};
static const char *const decays[] = {"linear", "quadratic", "sinh", NULL};

static const key_info keys[IC_NKEYS] = {
    [IC_K_MODEL_ALPHA0] = {"model.alpha0", T_REAL, "", R_LO, 0, 0, NULL,
                           "layer length scale over half-width, sqrt(2t/k)/a0; >= 0; "
                           "with model.beta0 selects the nondimensional simplified problem"},
    [IC_K_MODEL_BETA0] = {"model.beta0", T_REAL, "", R_LO, 0, 0, NULL,
                          "layer compliance a0 mu/(4 t (1-nu)); >= 0; 0 is Hertz"},
    [IC_K_MODEL_KAPPA] = {"model.kappa", T_REAL, "", R_LO, 0, 0, NULL,
                          "Winkler compliance mu/(2 k (1-nu) a0); >= 0; alone selects the "
                          "nondimensional Winkler problem"},
    [IC_K_LAYER_T] = {"layer.t", T_REAL, "N/m", R_LO, 0, 0, NULL,
                      "layer parameter t of eq. (15); >= 0; 0 is the Winkler model"},
    [IC_K_LAYER_K] = {"layer.k", T_REAL, "Pa/m", R_LO | R_LO_OPEN, 0, 0, NULL,
                      "layer parameter k of eq. (15); > 0"},
    [IC_K_MATERIAL_E] = {"material.E", T_REAL, "Pa", R_LO | R_LO_OPEN, 0, 0, NULL,
                         "Young's modulus; > 0"},
    [IC_K_MATERIAL_NU] = {"material.nu", T_REAL, "", R_LO | R_LO_OPEN | R_HI | R_HI_OPEN, -1,
                          0.5, NULL, "Poisson's ratio; -1 < nu < 0.5"},
    [IC_K_MATERIAL_MU] = {"material.mu", T_REAL, "Pa", R_LO | R_LO_OPEN, 0, 0, NULL,
                          "shear modulus; > 0; instead of material.E"},
    [IC_K_PUNCH_R] = {"punch.R", T_REAL, "m", R_LO, 0, 0, NULL,
                      "cylinder radius (> 0), or the flat punch's corner radius (>= 0; 0: sharp "
                      "corners, complete contact over the flat)"},
    [IC_K_PUNCH_PROFILE] = {"punch.profile", T_CHOICE, "", 0, 0, 0, punches,
                            "punch shape: cylinder (default; R), power (coefficient |x|^exponent), "
                            "flat (flat_halfwidth, corners of radius R), table (punch.table)"},
    [IC_K_PUNCH_EXPONENT] = {"punch.exponent", T_REAL, "", R_LO | R_LO_OPEN, 0, 0, NULL,
                             "power-law exponent k of g = coefficient |x|^k; > 0 (1 is the wedge)"},
    [IC_K_PUNCH_COEFFICIENT] = {"punch.coefficient", T_REAL, "", R_LO | R_LO_OPEN, 0, 0, NULL,
                                "power-law coefficient in m^(1-exponent) (wedge: cot of its half-angle); > 0"},
    [IC_K_PUNCH_FLAT_HALFWIDTH] = {"punch.flat_halfwidth", T_REAL, "m", R_LO, 0, 0, NULL,
                                   "half-width b of the flat punch's flat face; >= 0"},
    [IC_K_PUNCH_TABLE] = {"punch.table", T_PATH, "", 0, 0, 0, NULL,
                          "punch table file (x in m, g in m); not symmetric about x = 0: the asymmetric contact"},
    [IC_K_PUNCH_TILT] = {"punch.tilt", T_REAL, "rad", R_NONE, 0, 0, NULL,
                         "tilt of the punch, g(x) - tilt x; default 0; set (even to 0), the "
                         "contact is solved with both ends unknown"},
    [IC_K_PUNCH_E] = {"punch.E", T_REAL, "Pa", R_LO | R_LO_OPEN, 0, 0, NULL,
                      "Young's modulus of an elastic punch (with punch.nu); default: rigid"},
    [IC_K_PUNCH_NU] = {"punch.nu", T_REAL, "", R_LO | R_HI | R_HI_OPEN, 0, 0.5, NULL,
                       "Poisson's ratio of an elastic punch, 0 <= nu < 0.5 (with punch.E)"},
    [IC_K_LOAD_A0] = {"load.a0", T_REAL, "m", R_LO | R_LO_OPEN, 0, 0, NULL,
                      "prescribed contact half-width; > 0; selects the simplified problem"},
    [IC_K_LOAD_P] = {"load.P", T_REAL, "N/m", R_LO | R_LO_OPEN, 0, 0, NULL,
                     "load per unit length; > 0; selects the full problem"},
    [IC_K_LOAD_M] = {"load.M", T_REAL, "N", R_NONE, 0, 0, NULL,
                     "moment per unit length about x = 0 (M = P e); the punch is free to "
                     "rotate and its tilt is solved for; needs load.P"},
    [IC_K_LOAD_ECCENTRICITY] = {"load.eccentricity", T_REAL, "m", R_NONE, 0, 0, NULL,
                                "eccentricity e of the load about x = 0 (M = P e), instead of "
                                "load.M; needs load.P"},
    [IC_K_SURFACE_PROFILE] = {"surface.profile", T_CHOICE, "", 0, 0, 0, profiles,
                              "boundary profile h0: none (plane, Hertz), sine, triangle, table"},
    [IC_K_SURFACE_AMPLITUDE] = {"surface.amplitude", T_REAL, "m", R_LO, 0, 0, NULL,
                                "profile amplitude A (sine: A(1-cos), triangle: 0..2A); >= 0"},
    [IC_K_SURFACE_PERIOD] = {"surface.period", T_REAL, "m", R_LO | R_LO_OPEN, 0, 0, NULL,
                             "undulation period l; > 0"},
    [IC_K_SURFACE_H] = {"surface.H", T_REAL, "m", R_LO | R_LO_OPEN, 0, 0, NULL,
                        "depth of the boundary layer; > 2A"},
    [IC_K_SURFACE_SHAPE] = {"surface.shape", T_CHOICE, "", 0, 0, 0, shapes,
                            "micro-shape function h: sine (default), sawtooth, table"},
    [IC_K_SURFACE_DECAY] = {"surface.decay", T_CHOICE, "", 0, 0, 0, decays,
                            "decay function d(x2): linear (default), quadratic, sinh"},
    [IC_K_SURFACE_DECAY_GAMMA] = {"surface.decay_gamma", T_REAL, "1/m", R_LO | R_LO_OPEN, 0,
                                  0, NULL, "rate g of decay = sinh; > 0"},
    [IC_K_SURFACE_TABLE] = {"surface.table", T_PATH, "", 0, 0, 0, NULL,
                            "profile table file (x1 in m, h0 in m), one period"},
    [IC_K_SURFACE_SHAPE_TABLE] = {"surface.shape_table", T_PATH, "", 0, 0, 0, NULL,
                                  "micro-shape table file (x1 in m, h in m), one period"},
    [IC_K_SURFACE_FOLD] = {"surface.fold", T_BOOL, "", 0, 0, 0, NULL,
                           "the tables are scans over several periods: average their whole periods "
                           "into one (needs surface.period): yes or no (default no)"},
    [IC_K_SURFACE_DETREND] = {"surface.detrend", T_BOOL, "", 0, 0, 0, NULL,
                              "remove the tables' straight-line trend (a tilted specimen) first: yes "
                              "or no (default no)"},
    [IC_K_SOLVER_METHOD] = {"solver.method", T_CHOICE, "", 0, 0, 0, methods,
                            "discretisation: auto (enriched, mapped beyond its range, spectral beyond both; panel for a punch with non-smooth points), enriched, mapped, spectral, paper, panel"},
    [IC_K_SOLVER_N] = {"solver.n", T_INT, "", R_LO | R_HI, 2, 8191, NULL,
                       "fixed resolution; disables the automatic choice of n"},
    [IC_K_SOLVER_TOL] = {"solver.tol", T_REAL, "", R_LO | R_LO_OPEN | R_HI | R_HI_OPEN, 0, 1,
                         NULL, "relative error tolerance; default 1e-8"},
    [IC_K_SOLVER_N_MAX] = {"solver.n_max", T_INT, "", R_LO | R_HI, 8, 8191, NULL,
                           "largest n the automatic choice may use; default 2048 (paper: 4095)"},
    [IC_K_SOLVER_NONLINEAR] = {"solver.nonlinear", T_CHOICE, "", 0, 0, 0, nonlinears,
                               "full-problem solver: kinsol (default) or bracket"},
    [IC_K_OUTPUT_PRESSURE] = {"output.pressure", T_BOOL, "", 0, 0, 0, NULL,
                              "include the pressure table: yes or no (default no)"},
    [IC_K_OUTPUT_POINTS] = {"output.points", T_INT, "", R_LO | R_HI, 2, 100000, NULL,
                            "points of the pressure table; default 41"},
    [IC_K_OUTPUT_FLAT_LAYER] = {"output.flat_layer", T_BOOL, "", 0, 0, 0, NULL,
                                "also solve the same layer under a flat boundary (surface.amplitude = 0) "
                                "and report a0_flat_layer: yes or no (default yes for a single solve; "
                                "sweeps and batch lines only when set)"},
    [IC_K_EXPLICIT_POINTS_PER_PERIOD] = {"explicit.points_per_period", T_INT, "", R_LO | R_HI, 8, 65536, NULL,
                                         "--explicit: grid cells per undulation period; a multiple of 4; default 64"},
    [IC_K_EXPLICIT_CELLS_PER_WIDTH] = {"explicit.cells_per_width", T_INT, "", R_LO | R_HI, 16, 1048576, NULL,
                                       "--explicit at surface.amplitude = 0: grid cells per Hertz half-width a_H; default 1024"},
    [IC_K_EXPLICIT_TOL] = {"explicit.tol", T_REAL, "", R_LO | R_LO_OPEN | R_HI | R_HI_OPEN, 0, 1, NULL,
                           "--explicit: conjugate-gradient tolerance on the relative change of the pressure; default 1e-9"},
    [IC_K_EXPLICIT_LOAD_CURVE] = {"explicit.load_curve", T_INT, "", R_LO | R_HI, 0, 64, NULL,
                                  "--explicit: loads of the comparison's load curve (P/2^(k-1), k = 1..count); default 4; 0: none"},
};

const char *ic_scene_name(ic_key k) { return keys[k].name; }

const char *ic_scene_key_name(size_t i) { return i < IC_NKEYS ? keys[i].name : NULL; }

const char *ic_scene_key_help(size_t i) { return i < IC_NKEYS ? keys[i].help : NULL; }

const char *ic_scene_key_unit(size_t i) { return i < IC_NKEYS ? keys[i].unit : NULL; }

const char *ic_scene_key_choices(size_t i, size_t j) {
  if (i >= IC_NKEYS || !keys[i].choices) return NULL;
  for (size_t c = 0; keys[i].choices[c]; c++)
    if (c == j) return keys[i].choices[c];
  return NULL;
}

const char *ic_scene_choice_name(ic_key k, int choice) {
  return ic_scene_key_choices((size_t)k, (size_t)choice);
}

int ic_scene_new(ic_scene **out) {
  *out = calloc(1, sizeof **out);
  return *out ? IC_OK : IC_ENOMEM;
}

static void value_clear(ic_value *v) {
  free(v->text);
  free(v->where);
  memset(v, 0, sizeof *v);
}

void ic_scene_free(ic_scene *sc) {
  if (!sc) return;
  for (int k = 0; k < IC_NKEYS; k++) value_clear(&sc->v[k]);
  for (size_t i = 0; i < sc->nsweeps; i++) free(sc->sweeps[i].values), free(sc->sweeps[i].where);
  free(sc->dir);
  free(sc->name);
  free(sc);
}

const char *ic_scene_message(const ic_scene *sc) { return sc ? sc->msg : ""; }


int ic_scene_user_set(const ic_scene *sc, ic_key k) {
  return sc->v[k].origin == IC_ORIGIN_FILE || sc->v[k].origin == IC_ORIGIN_OVERRIDE;
}

double ic_scene_num(const ic_scene *sc, ic_key k) { return sc->v[k].num; }
int ic_scene_choice(const ic_scene *sc, ic_key k) { return sc->v[k].choice; }
const char *ic_scene_text(const ic_scene *sc, ic_key k) { return sc->v[k].text; }

int ic_scene_fail(const ic_scene *sc, char *msg, size_t len, ic_key k, const char *fmt, ...) {
  const ic_value *v = &sc->v[k];
  char what[600];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  if (v->origin == IC_ORIGIN_UNSET)
    snprintf(msg, len, "%s%s%s: %s", sc->name ? sc->name : "", sc->name ? ": " : "", keys[k].name, what);
  else
    snprintf(msg, len, "%s: %s = %s: %s", v->where ? v->where : "<scene>", keys[k].name,
             v->text ? v->text : "", what);
  return IC_EINVAL;
}

/* ------------------------------------------------------------ suggestions */

static size_t edit_distance(const char *a, const char *b) {
  size_t la = strlen(a), lb = strlen(b);
  if (la > 63 || lb > 63) return 99;
  size_t d[64][64];
  for (size_t i = 0; i <= la; i++) d[i][0] = i;
  for (size_t j = 0; j <= lb; j++) d[0][j] = j;
  for (size_t i = 1; i <= la; i++)
    for (size_t j = 1; j <= lb; j++) {
      size_t c = d[i - 1][j - 1] + (tolower((unsigned char)a[i - 1]) != tolower((unsigned char)b[j - 1]));
      if (d[i - 1][j] + 1 < c) c = d[i - 1][j] + 1;
      if (d[i][j - 1] + 1 < c) c = d[i][j - 1] + 1;
      d[i][j] = c;
    }
  return d[la][lb];
}

/* The likely keys for a misspelt name, written into buf as "a", "a or b" or "a, b or c"
 * (empty: nothing near).  In order of trust: the part after the dot matching a key's
 * exactly ("P" -> load.P: a key written without its section), a prefix of a key or
 * of the part after its dot ("surface.amp" -> surface.amplitude; several when the
 * prefix is ambiguous), then the nearest by edit distance, within a third of the length. */
static const char *suggest_keys(const char *name, char *buf, size_t len) {
  int cand[IC_NKEYS], nc = 0;
  size_t nl = strlen(name);
  const char *ndot = strchr(name, '.');
  buf[0] = '\0';
  if (!nl) return NULL;
  /* the exact tail in its section; the exact tail in another section (a key in the wrong
   * section: material.R -> punch.R, before a prefix in its own would give material.E);
   * then prefixes in its section */
  for (int pass = 0; pass < 3 && nc == 0; pass++)
    for (int k = 0; k < IC_NKEYS; k++) {
      const char *dot = strchr(keys[k].name, '.');
      const char *tail = ndot ? ndot + 1 : name;
      int sec_ok = !ndot || ((size_t)(dot - keys[k].name) == (size_t)(ndot - name) &&
                             !strncasecmp(keys[k].name, name, (size_t)(ndot - name)));
      int hit = pass == 0   ? sec_ok && !strcasecmp(dot + 1, tail)
                : pass == 1 ? !strcmp(dot + 1, tail) /* case-sensitive: surface.p is a prefix */
                            : *tail && sec_ok && !strncasecmp(dot + 1, tail, strlen(tail));
      if (!ndot && pass == 2 && !hit) /* "materialE": a prefix of the whole name */
        hit = !strncasecmp(keys[k].name, name, nl) && nl > 2;
      if (hit && nc < 3) cand[nc++] = k;
    }
  if (nc == 0) {
    size_t bd = 99;
    int best = -1;
    for (int k = 0; k < IC_NKEYS; k++) {
      size_t d = edit_distance(name, keys[k].name);
      /* also compare the part after the dot: "[model] alfa0" -> model.alpha0,
       * and a name without a section against every key's tail */
      const char *dot = strchr(keys[k].name, '.');
      size_t d2 = ndot ? edit_distance(ndot + 1, dot + 1) + 2 : edit_distance(name, dot + 1);
      if (d2 < d) d = d2;
      if (d < bd) bd = d, best = k;
    }
    size_t ref = ndot ? nl : nl + 2;
    if (best >= 0 && bd <= ref / 3 + 1) cand[nc++] = best;
  }
  size_t n = 0;
  for (int i = 0; i < nc && n < len; i++)
    n += (size_t)snprintf(buf + n, len - n, "%s%s", i == 0 ? "" : i + 1 < nc ? ", " : " or ",
                          keys[cand[i]].name);
  return nc ? buf : NULL;
}

/* " (did you mean X?)" or "" */
static const char *did_you_mean(const char *name, char *buf, size_t len) {
  char keysbuf[200];
  if (!suggest_keys(name, keysbuf, sizeof keysbuf)) return "";
  snprintf(buf, len, " (did you mean %s?)", keysbuf);
  return buf;
}

static int find_key(const char *name) {
  for (int k = 0; k < IC_NKEYS; k++)
    if (strcmp(keys[k].name, name) == 0) return k;
  return -1;
}

/* ------------------------------------------------------- value conversion */

static void describe_range(const key_info *ki, char *buf, size_t len) {
  char lo[64] = "", hi[64] = "";
  if (ki->range & R_LO) snprintf(lo, sizeof lo, "%s %g", ki->range & R_LO_OPEN ? ">" : ">=", ki->lo);
  if (ki->range & R_HI) snprintf(hi, sizeof hi, "%s %g", ki->range & R_HI_OPEN ? "<" : "<=", ki->hi);
  snprintf(buf, len, "%s%s%s%s%s", ki->type == T_INT ? "an integer" : "a finite number",
           *lo || *hi ? " " : "", lo, *lo && *hi ? " and " : "", hi);
  if (*ki->unit) {
    size_t n = strlen(buf);
    snprintf(buf + n, len - n, " (%s)", ki->unit);
  }
}

/* Parse text into v according to the key's type; returns a reason or NULL. */
static const char *convert(const key_info *ki, const char *text, ic_value *v, char *why,
                           size_t whylen) {
  char range[160];
  switch (ki->type) {
  case T_REAL:
  case T_INT: {
    char *end;
    errno = 0;
    double x = strtod(text, &end);
    describe_range(ki, range, sizeof range);
    if (end == text || *end != '\0') {
      snprintf(why, whylen, "not a number (expected %s)", range);
      return why;
    }
    if (strpbrk(text, "xXpP")) { /* strtod also reads C99 hexadecimal floats */
      snprintf(why, whylen, "not a decimal number (expected %s)", range);
      return why;
    }
    /* ERANGE also flags underflow (tiny or subnormal results, which are finite and
     * checked against the range below); only overflow is "not finite". */
    if (!isfinite(x) || (errno == ERANGE && fabs(x) == HUGE_VAL)) {
      snprintf(why, whylen, "not a finite number (expected %s)", range);
      return why;
    }
    if (ki->type == T_INT && (x != floor(x))) {
      snprintf(why, whylen, "not an integer (expected %s)", range);
      return why;
    }
    int bad = 0;
    if (ki->range & R_LO) bad |= (ki->range & R_LO_OPEN) ? !(x > ki->lo) : !(x >= ki->lo);
    if (ki->range & R_HI) bad |= (ki->range & R_HI_OPEN) ? !(x < ki->hi) : !(x <= ki->hi);
    if (bad) {
      snprintf(why, whylen, "out of range (expected %s)", range);
      return why;
    }
    v->num = x;
    return NULL;
  }
  case T_CHOICE: {
    for (int i = 0; ki->choices[i]; i++)
      if (strcmp(ki->choices[i], text) == 0) {
        v->choice = i;
        return NULL;
      }
    size_t n = (size_t)snprintf(why, whylen, "unknown value (expected one of:");
    for (int i = 0; ki->choices[i] && n < whylen; i++)
      n += (size_t)snprintf(why + n, whylen - n, " %s", ki->choices[i]);
    if (n < whylen) snprintf(why + n, whylen - n, ")");
    return why;
  }
  case T_BOOL:
    if (!strcmp(text, "yes") || !strcmp(text, "true") || !strcmp(text, "1")) {
      v->num = 1;
      return NULL;
    }
    if (!strcmp(text, "no") || !strcmp(text, "false") || !strcmp(text, "0")) {
      v->num = 0;
      return NULL;
    }
    snprintf(why, whylen, "not a yes/no value (expected yes or no)");
    return why;
  case T_PATH:
    if (!*text) {
      snprintf(why, whylen, "empty path (expected a file name)");
      return why;
    }
    return NULL;
  }
  return NULL;
}

static int assign(ic_scene *sc, int k, const char *text, ic_origin origin, const char *where) {
  ic_value nv = {0};
  char why[400];
  if (convert(&keys[k], text, &nv, why, sizeof why)) {
    snprintf(sc->msg, sizeof sc->msg, "%s: %s = %s: %s", where, keys[k].name, text, why);
    return IC_EINVAL;
  }
  nv.origin = origin;
  nv.text = ic_strdup(text);
  nv.where = ic_strdup(where);
  if (!nv.text || !nv.where) {
    free(nv.text);
    free(nv.where);
    return IC_ENOMEM;
  }
  value_clear(&sc->v[k]);
  sc->v[k] = nv;
  return IC_OK;
}

static char *trim(char *s);

int ic_scene_set_origin(ic_scene *sc, const char *section_key, const char *value,
                        const char *origin) {
  sc->msg[0] = '\0';
  if (!origin || !*origin) origin = "ic_scene_set";
  /* Blanks around the key and the value are ignored, as in a scene file
   * ("-s 'material.E = 210e9'"); messages read "ORIGIN: section.key = value: ...". */
  char *kbuf = ic_strdup(section_key), *vbuf = ic_strdup(value);
  if (!kbuf || !vbuf) {
    free(kbuf);
    free(vbuf);
    return IC_ENOMEM;
  }
  const char *key = trim(kbuf), *val = trim(vbuf);
  int st = IC_EINVAL, k = find_key(key);
  if (k < 0) {
    char dym[260];
    snprintf(sc->msg, sizeof sc->msg, "%s: %s = %s: unknown key%s", origin, key, val,
             did_you_mean(key, dym, sizeof dym));
  } else if (!*val)
    snprintf(sc->msg, sizeof sc->msg, "%s: %s = : missing value", origin, key);
  else
    st = assign(sc, k, val, IC_ORIGIN_OVERRIDE, origin);
  free(kbuf);
  free(vbuf);
  return st;
}

/* A library caller is not the CLI's -s: its messages name the call. */
int ic_scene_set(ic_scene *sc, const char *section_key, const char *value) {
  return ic_scene_set_origin(sc, section_key, value, "ic_scene_set");
}

/* ----------------------------------------------------------------- sweeps */

int ic_scene_key_numeric(ic_key k) { return keys[k].type == T_REAL || keys[k].type == T_INT; }

#define IC_SWEEP_MAX_POINTS 100000

/* Parse a sweep list into values; NULL and a reason on failure. */
static double *parse_list(const char *list, size_t *count, char *why, size_t whylen) {
  char buf[1024];
  if (strlen(list) >= sizeof buf) {
    snprintf(why, whylen, "list too long");
    return NULL;
  }
  strcpy(buf, list);
  double *v = NULL;
  *count = 0;
  if (strchr(buf, ':')) { /* start:stop:count[:log] */
    char *parts[5] = {0};
    size_t np = 0;
    for (char *t = strtok(buf, ":"); t && np < 5; t = strtok(NULL, ":")) parts[np++] = trim(t);
    for (size_t i = 0; i < np && i < 3; i++)
      if (strpbrk(parts[i], "xXpP")) np = 0; /* decimal numbers only, as for values */
    char *e1, *e2, *e3;
    double a = np >= 3 ? strtod(parts[0], &e1) : 0, b = np >= 3 ? strtod(parts[1], &e2) : 0;
    double c = np >= 3 ? strtod(parts[2], &e3) : 0;
    int logscale = np == 4 && !strcmp(parts[3], "log");
    if (np < 3 || np > 4 || (np == 4 && !logscale) || *e1 || *e2 || *e3 || !isfinite(a) ||
        !isfinite(b) || c != floor(c) || c < 1 || c > IC_SWEEP_MAX_POINTS) {
      snprintf(why, whylen, "expected start:stop:count or start:stop:count:log (count 1..%d)",
               IC_SWEEP_MAX_POINTS);
      return NULL;
    }
    if (logscale && !(a > 0 && b > 0)) {
      snprintf(why, whylen, "a log sweep needs start > 0 and stop > 0");
      return NULL;
    }
    size_t n = (size_t)c;
    if (!(v = malloc(n * sizeof *v))) return NULL;
    for (size_t i = 0; i < n; i++) {
      double t = n > 1 ? (double)i / (double)(n - 1) : 0.0;
      v[i] = logscale ? exp(log(a) + t * (log(b) - log(a))) : a + t * (b - a);
      /* to 15 digits: 1e2:1e8:7:log gives 10000, not 10000.00000000001, and 0:2:41 gives
       * 0.05 as the user would write it (a change of at most 5e-16 relative) */
      char d[32];
      snprintf(d, sizeof d, "%.15g", v[i]);
      v[i] = strtod(d, NULL);
    }
    v[0] = a; /* the ends exactly, not by rounding */
    if (n > 1) v[n - 1] = b;
    *count = n;
    return v;
  }
  size_t cap = 8;
  if (!(v = malloc(cap * sizeof *v))) return NULL;
  for (char *t = buf;;) { /* items between commas; an empty item is an error */
    char *comma = strchr(t, ',');
    if (comma) *comma = '\0';
    char *e;
    while (isspace((unsigned char)*t)) t++;
    double x = strtod(t, &e);
    while (isspace((unsigned char)*e)) e++;
    if (e == t || *e || !isfinite(x) || strpbrk(t, "xXpP")) {
      snprintf(why, whylen, "'%.200s' is not a decimal number (expected a,b,c or start:stop:count[:log])", t);
      free(v);
      return NULL;
    }
    if (*count == cap) {
      double *nv = realloc(v, 2 * cap * sizeof *v);
      if (!nv) {
        free(v);
        return NULL;
      }
      v = nv, cap *= 2;
    }
    v[(*count)++] = x;
    if (!comma) break;
    t = comma + 1;
  }
  if (*count == 0) {
    snprintf(why, whylen, "empty list");
    free(v);
    return NULL;
  }
  return v;
}

/* A choice key's sweep list: words between commas, each one of the key's choices;
 * the values are the choice indices. */
static double *parse_words(const key_info *ki, const char *list, size_t *count, char *why,
                           size_t whylen) {
  char buf[1024];
  if (strlen(list) >= sizeof buf) {
    snprintf(why, whylen, "list too long");
    return NULL;
  }
  if (strchr(list, ':')) {
    snprintf(why, whylen, "a choice key is swept over a list of its values (a,b,c), not a range");
    return NULL;
  }
  strcpy(buf, list);
  size_t cap = 1;
  for (const char *c = buf; *c; c++) cap += *c == ',';
  double *v = malloc(cap * sizeof *v);
  if (!v) return NULL;
  *count = 0;
  for (char *t = buf;;) {
    char *comma = strchr(t, ',');
    if (comma) *comma = '\0';
    char *w = trim(t);
    ic_value tmp = {0};
    char r2[400];
    if (!*w || convert(ki, w, &tmp, r2, sizeof r2)) {
      snprintf(why, whylen, "'%s': %s", w, *w ? r2 : "empty item (expected a,b,c)");
      free(v);
      return NULL;
    }
    v[(*count)++] = tmp.choice;
    if (!comma) break;
    t = comma + 1;
  }
  return v;
}

static int add_sweep(ic_scene *sc, const char *key, const char *list, const char *where) {
  int k = find_key(key);
  int choice = k >= 0 && keys[k].type == T_CHOICE;
  if (k < 0 || (!ic_scene_key_numeric((ic_key)k) && !choice)) {
    char dym[260];
    snprintf(sc->msg, sizeof sc->msg, "%s: sweep %s = %s: %s%s", where, key, list,
             k < 0 ? "unknown key" : "not a numeric or choice key",
             k < 0 ? did_you_mean(key, dym, sizeof dym) : "");
    return IC_EINVAL;
  }
  for (size_t i = 0; i < sc->nsweeps; i++)
    if (sc->sweeps[i].key == (ic_key)k) {
      snprintf(sc->msg, sizeof sc->msg, "%s: sweep %s = %s: swept twice (first at %s)", where, key,
               list, sc->sweeps[i].where);
      return IC_EINVAL;
    }
  if (sc->nsweeps == IC_MAX_SWEEPS) {
    snprintf(sc->msg, sizeof sc->msg, "%s: sweep %s: more than %d sweep axes", where, key,
             IC_MAX_SWEEPS);
    return IC_EINVAL;
  }
  char why[600] = "out of memory";
  size_t count;
  double *v = choice ? parse_words(&keys[k], list, &count, why, sizeof why)
                     : parse_list(list, &count, why, sizeof why);
  if (!v) {
    snprintf(sc->msg, sizeof sc->msg, "%s: sweep %s = %s: %s", where, key, list, why);
    return IC_EINVAL;
  }
  size_t total = count;
  for (size_t i = 0; i < sc->nsweeps; i++) total *= sc->sweeps[i].count;
  if (total > IC_SWEEP_MAX_POINTS) {
    snprintf(sc->msg, sizeof sc->msg, "%s: sweep %s = %s: the grid would have %zu points (at most %d)",
             where, key, list, total, IC_SWEEP_MAX_POINTS);
    free(v);
    return IC_EINVAL;
  }
  /* every value must pass the key's own validation */
  for (size_t i = 0; i < count && !choice; i++) {
    ic_value tmp = {0};
    char text[64], r2[400];
    ic_format_double(text, sizeof text, v[i]);
    if (convert(&keys[k], text, &tmp, r2, sizeof r2)) {
      snprintf(sc->msg, sizeof sc->msg, "%s: sweep %s = %s: value %s %s", where, key, list, text, r2);
      free(v);
      return IC_EINVAL;
    }
  }
  ic_sweep_axis *ax = &sc->sweeps[sc->nsweeps];
  ax->key = (ic_key)k;
  ax->choice = choice;
  ax->values = v;
  ax->count = count;
  if (!(ax->where = ic_strdup(where))) {
    free(v);
    return IC_ENOMEM;
  }
  sc->nsweeps++;
  return IC_OK;
}

int ic_scene_add_sweep_origin(ic_scene *sc, const char *section_key, const char *list,
                              const char *origin) {
  sc->msg[0] = '\0';
  char k[300], l[1024];
  snprintf(k, sizeof k, "%s", section_key);
  snprintf(l, sizeof l, "%s", list);
  /* blanks as in scene files */
  return add_sweep(sc, trim(k), trim(l), origin && *origin ? origin : "ic_scene_add_sweep");
}

int ic_scene_add_sweep(ic_scene *sc, const char *section_key, const char *list) {
  return ic_scene_add_sweep_origin(sc, section_key, list, "ic_scene_add_sweep");
}

size_t ic_scene_sweep_count(const ic_scene *sc) { return sc->nsweeps; }

int ic_scene_clone(const ic_scene *sc, ic_scene **out) {
  ic_scene *c = calloc(1, sizeof *c);
  if (!c) return IC_ENOMEM;
  int bad = 0;
  for (int k = 0; k < IC_NKEYS; k++) {
    const ic_value *v = &sc->v[k];
    c->v[k] = *v;
    c->v[k].text = v->text ? ic_strdup(v->text) : NULL;
    c->v[k].where = v->where ? ic_strdup(v->where) : NULL;
    bad |= (v->text && !c->v[k].text) || (v->where && !c->v[k].where);
  }
  c->dir = sc->dir ? ic_strdup(sc->dir) : NULL;
  c->name = sc->name ? ic_strdup(sc->name) : NULL;
  bad |= (sc->dir && !c->dir) || (sc->name && !c->name);
  for (size_t i = 0; i < sc->nsweeps && !bad; i++) {
    ic_sweep_axis *a = &c->sweeps[i];
    *a = sc->sweeps[i];
    a->values = malloc(a->count * sizeof(double));
    a->where = ic_strdup(sc->sweeps[i].where);
    if (a->values) memcpy(a->values, sc->sweeps[i].values, a->count * sizeof(double));
    c->nsweeps = i + 1;
    bad |= !a->values || !a->where;
  }
  if (bad) {
    ic_scene_free(c);
    return IC_ENOMEM;
  }
  *out = c;
  return IC_OK;
}

/* ----------------------------------------------------------------- parser */

static char *trim(char *s) {
  while (isspace((unsigned char)*s)) s++;
  char *e = s + strlen(s);
  while (e > s && isspace((unsigned char)e[-1])) *--e = '\0';
  return s;
}

#define IC_LINE_MAX 4096
#define IC_SECTION_MAX 128

/* "[name]" (s, trimmed, starts with '['): the name goes to section
 * (IC_SECTION_MAX bytes) if it is a known section. */
static int parse_section_header(ic_scene *sc, char *s, char *section, const char *name,
                                size_t lineno) {
  char *close = strchr(s, ']');
  if (!close || close[1] != '\0') {
    snprintf(sc->msg, sizeof sc->msg, "%s:%zu: malformed section header '%s' (expected [name])",
             name, lineno, s);
    return IC_EINVAL;
  }
  *close = '\0';
  char *nm = trim(s + 1);
  if (!*nm || strlen(nm) >= IC_SECTION_MAX) {
    snprintf(sc->msg, sizeof sc->msg, "%s:%zu: malformed section header (expected [name])",
             name, lineno);
    return IC_EINVAL;
  }
  strcpy(section, nm);
  int known = !strcmp(section, "sweep");
  for (int k = 0; k < IC_NKEYS; k++) {
    size_t sl = strlen(section);
    if (!strncmp(keys[k].name, section, sl) && keys[k].name[sl] == '.') known = 1;
  }
  if (!known) {
    snprintf(sc->msg, sizeof sc->msg,
             "%s:%zu: unknown section [%s] (expected model, layer, material, punch, load, "
             "surface, solver, output or sweep)",
             name, lineno, section);
    return IC_EINVAL;
  }
  return IC_OK;
}

/* "key = value" (s, trimmed) in section: a sweep in [sweep], else a key set
 * once per file (seen) unless -s already overrode it. */
static int parse_assignment(ic_scene *sc, char *s, const char *section, unsigned char *seen,
                            const char *name, size_t lineno, ic_origin origin) {
  char *eq = strchr(s, '=');
  if (!eq) {
    snprintf(sc->msg, sizeof sc->msg, "%s:%zu: '%s': expected key = value", name, lineno, s);
    return IC_EINVAL;
  }
  *eq = '\0';
  char *key = trim(s), *val = trim(eq + 1);
  if (!*key) {
    snprintf(sc->msg, sizeof sc->msg, "%s:%zu: '= %s': missing key name (expected key = value)",
             name, lineno, val);
    return IC_EINVAL;
  }
  if (!*section) {
    snprintf(sc->msg, sizeof sc->msg, "%s:%zu: key '%s' outside any [section]", name, lineno, key);
    return IC_EINVAL;
  }
  char full[300], where[600];
  snprintf(full, sizeof full, "%s.%s", section, key);
  snprintf(where, sizeof where, "%s:%zu", name, lineno);
  if (!strcmp(section, "sweep")) /* "[sweep] section.key = LIST" */
    return add_sweep(sc, key, val, where);
  int k = find_key(full);
  if (k < 0) {
    char dym[260];
    snprintf(sc->msg, sizeof sc->msg, "%s:%zu: %s = %s: unknown key%s", name, lineno, full, val,
             did_you_mean(full, dym, sizeof dym));
    return IC_EINVAL;
  }
  if (seen[k]) {
    snprintf(sc->msg, sizeof sc->msg, "%s:%zu: %s = %s: duplicate key (first set at %s)", name,
             lineno, full, val, sc->v[k].where ? sc->v[k].where : "?");
    return IC_EINVAL;
  }
  seen[k] = 1;
  if (!*val) {
    snprintf(sc->msg, sizeof sc->msg, "%s:%zu: %s = : missing value", name, lineno, full);
    return IC_EINVAL;
  }
  if (sc->v[k].origin == IC_ORIGIN_OVERRIDE) return IC_OK; /* -s given before the file wins */
  return assign(sc, k, val, origin, where);
}

static int parse_text(ic_scene *sc, const char *text, size_t len, const char *name,
                      ic_origin origin) {
  char section[IC_SECTION_MAX] = "";
  unsigned char seen[IC_NKEYS] = {0};
  size_t lineno = 0, pos = 0;
  sc->msg[0] = '\0';
  if (len >= 3 && !memcmp(text, "\xef\xbb\xbf", 3)) text += 3, len -= 3; /* UTF-8 byte-order mark */
  if (memchr(text, '\0', len)) {
    snprintf(sc->msg, sizeof sc->msg, "%s: binary data (NUL byte) in a scene file", name);
    return IC_EINVAL;
  }
  while (pos < len) {
    size_t end = pos;
    while (end < len && text[end] != '\n') end++;
    lineno++;
    size_t ll = end - pos;
    if (ll >= IC_LINE_MAX) {
      snprintf(sc->msg, sizeof sc->msg, "%s:%zu: line longer than %d characters", name, lineno,
               IC_LINE_MAX - 1);
      return IC_EINVAL;
    }
    char line[IC_LINE_MAX];
    memcpy(line, text + pos, ll);
    line[ll] = '\0';
    pos = end + 1;
    char *hash = strchr(line, '#');
    if (hash) *hash = '\0';
    char *s = trim(line);
    if (!*s) continue;
    for (char *c = s; *c; c++)
      if ((unsigned char)*c < 0x20 && *c != '\t') {
        snprintf(sc->msg, sizeof sc->msg, "%s:%zu: control character in a scene file", name,
                 lineno);
        return IC_EINVAL;
      }
    int st = *s == '[' ? parse_section_header(sc, s, section, name, lineno)
                       : parse_assignment(sc, s, section, seen, name, lineno, origin);
    if (st) return st;
  }
  return IC_OK;
}

int ic_scene_read_string(ic_scene *sc, const char *text, const char *name) {
  return parse_text(sc, text, strlen(text), name ? name : "<string>", IC_ORIGIN_FILE);
}

int ic_scene_read_file(ic_scene *sc, const char *path) {
  char *buf = NULL;
  size_t len = 0;
  int st = ic_read_whole_file(path, &buf, &len, 1 << 20, sc->msg, sizeof sc->msg);
  if (st) return st;
  const char *name = strcmp(path, "-") == 0 ? "<stdin>" : path;
  if (len == 0) {
    snprintf(sc->msg, sizeof sc->msg, "%s: empty scene file", name);
    free(buf);
    return IC_EINVAL;
  }
  st = parse_text(sc, buf, len, name, IC_ORIGIN_FILE);
  free(buf);
  if (st == IC_OK) {
    free(sc->name);
    if (!(sc->name = ic_strdup(name))) return IC_ENOMEM;
  }
  if (st == IC_OK && strcmp(path, "-") != 0) {
    free(sc->dir);
    sc->dir = ic_dirname(path);
    if (!sc->dir) return IC_ENOMEM;
  }
  return st;
}

/* The steel example (issue "full problem"): what `impcontact` solves with no scene. */
static const char default_scene[] =
    "[material]\n"
    "E = 210e9\n"
    "nu = 0.3\n"
    "[punch]\n"
    "R = 0.01\n"
    "[load]\n"
    "P = 1e5\n"
    "[surface]\n"
    "profile = sine\n"
    "amplitude = 1e-6\n"
    "period = 1e-5\n"
    "H = 1e-4\n"
    "shape = sine\n"
    "decay = linear\n";



int ic_scene_load_default(ic_scene *sc) {
  return parse_text(sc, default_scene, strlen(default_scene), "<builtin>", IC_ORIGIN_DEFAULT);
}
