/* python/impcontact/_impcontact.c — the CPython extension under the impcontact package: the
 * public C API of libimpcontact (impcontact.h) and nothing else, so that Python and the
 * command-line tool run the same solver.  The Python layer (__init__.py) turns keywords into
 * "section.key" items, wraps results and raises the exceptions; this file builds scenes,
 * solves, and runs batches and sweeps with the GIL released.
 *
 * No NumPy C API: arrays leave here as bytes of doubles (or int32) that __init__.py views
 * with numpy.frombuffer, so one build serves NumPy 1.x (Debian 12) and 2.x (Debian 13). */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <impcontact.h>

/* ------------------------------------------------------------------ scenes */

/* The scene a call describes: kind 0 the built-in default, 1 a file (src its path), 2 scene
 * text (src the text, named "<string>"); then the (key, value) string pairs of items set on
 * it with origin.  On failure *sc is the scene (for its message) or NULL (out of memory). */
static int build_scene(int kind, const char *src, PyObject *items, const char *origin, ic_scene **sc) {
  *sc = NULL;
  if (ic_scene_new(sc)) return IC_ENOMEM;
  int st = kind == 1 ? ic_scene_read_file(*sc, src)
           : kind == 2 ? ic_scene_read_string(*sc, src, "<string>")
                       : ic_scene_load_default(*sc);
  Py_ssize_t n = items ? PyList_GET_SIZE(items) : 0;
  for (Py_ssize_t i = 0; i < n && st == IC_OK; i++) {
    PyObject *kv = PyList_GET_ITEM(items, i);
    const char *k = PyUnicode_AsUTF8(PyTuple_GET_ITEM(kv, 0));
    const char *v = PyUnicode_AsUTF8(PyTuple_GET_ITEM(kv, 1));
    if (!k || !v) return -1; /* a Python exception is set */
    st = ic_scene_set_origin(*sc, k, v, origin);
  }
  return st;
}

/* A failure as the tuple (status, message) the Python layer raises from. */
static PyObject *failure(int st, const char *msg) { return Py_BuildValue("(is)", st, msg ? msg : ic_strerror(st)); }

/* Parse (kind, src, items) arguments and build the scene; NULL with *ret set when it failed
 * (a Python exception or a failure tuple). */
static ic_scene *scene_from_args(int kind, PyObject *srcobj, PyObject *items, const char *origin, PyObject **ret) {
  const char *src = NULL;
  *ret = NULL;
  if (srcobj != Py_None && !(src = PyUnicode_AsUTF8(srcobj))) return NULL;
  if (!PyList_Check(items)) {
    PyErr_SetString(PyExc_TypeError, "items must be a list of (key, value) str pairs");
    return NULL;
  }
  for (Py_ssize_t i = 0; i < PyList_GET_SIZE(items); i++) {
    PyObject *kv = PyList_GET_ITEM(items, i);
    if (!PyTuple_Check(kv) || PyTuple_GET_SIZE(kv) != 2 || !PyUnicode_Check(PyTuple_GET_ITEM(kv, 0)) ||
        !PyUnicode_Check(PyTuple_GET_ITEM(kv, 1))) {
      PyErr_SetString(PyExc_TypeError, "items must be a list of (key, value) str pairs");
      return NULL;
    }
  }
  ic_scene *sc;
  int st = build_scene(kind, src, items, origin, &sc);
  if (st == -1) {
    ic_scene_free(sc);
    return NULL;
  }
  if (st) {
    *ret = failure(st, sc ? ic_scene_message(sc) : NULL);
    ic_scene_free(sc);
    return NULL;
  }
  return sc;
}

/* ------------------------------------------------------------------ results */

typedef struct {
  PyObject_HEAD
  ic_result *r;
  int status;
} ResultObject;

static void Result_dealloc(PyObject *obj) {
  ResultObject *self = (ResultObject *)obj;
  ic_result_free(self->r);
  Py_TYPE(obj)->tp_free(obj);
}

/* {name: value} of the values the solve produced, in report order. */
static PyObject *Result_values(PyObject *obj, PyObject *unused) {
  ResultObject *self = (ResultObject *)obj;
  (void)unused;
  PyObject *d = PyDict_New();
  if (!d) return NULL;
  size_t n = ic_result_value_count(self->r);
  for (size_t i = 0; i < n; i++) {
    const char *name;
    double v;
    if (ic_result_value(self->r, i, &name, &v) != IC_OK) continue;
    PyObject *f = PyFloat_FromDouble(v);
    if (!f || PyDict_SetItemString(d, name, f)) {
      Py_XDECREF(f);
      Py_DECREF(d);
      return NULL;
    }
    Py_DECREF(f);
  }
  return d;
}

/* get(name): one value, or None where the solve did not produce it (a successful solve; a
 * failed one answers through values()). */
static PyObject *Result_get(PyObject *obj, PyObject *arg) {
  ResultObject *self = (ResultObject *)obj;
  const char *name = PyUnicode_AsUTF8(arg);
  double v;
  if (!name) return NULL;
  if (self->status || ic_result_get(self->r, name, &v) != IC_OK) Py_RETURN_NONE;
  return PyFloat_FromDouble(v);
}

static PyObject *Result_warnings(PyObject *obj, PyObject *unused) {
  ResultObject *self = (ResultObject *)obj;
  (void)unused;
  size_t n = ic_result_warning_count(self->r);
  PyObject *t = PyTuple_New((Py_ssize_t)n);
  for (size_t i = 0; t && i < n; i++) {
    PyObject *s = PyUnicode_FromString(ic_result_warning(self->r, i));
    if (!s) {
      Py_DECREF(t);
      return NULL;
    }
    PyTuple_SET_ITEM(t, (Py_ssize_t)i, s);
  }
  return t;
}

/* pressure(s): s a buffer of doubles (|s| <= 1); returns (x, p) as bytes of doubles: x in m
 * and p in Pa for a physical scene (the report's table: x = centre + s a0, p = p* P / a0),
 * s and p* otherwise. */
static PyObject *Result_pressure(PyObject *obj, PyObject *args) {
  ResultObject *self = (ResultObject *)obj;
  Py_buffer b;
  if (!PyArg_ParseTuple(args, "y*", &b)) return NULL;
  if (self->status) {
    PyBuffer_Release(&b);
    PyErr_SetString(PyExc_ValueError, "no pressure: the solve failed");
    return NULL;
  }
  size_t n = (size_t)b.len / sizeof(double);
  const double *s = b.buf;
  double a0, P, centre = 0.0;
  int phys = ic_result_get(self->r, "a0", &a0) == IC_OK && ic_result_get(self->r, "P", &P) == IC_OK;
  if (phys && ic_result_get(self->r, "centre", &centre) != IC_OK) centre = 0.0;
  PyObject *xo = PyBytes_FromStringAndSize(NULL, (Py_ssize_t)(n * sizeof(double)));
  PyObject *po = PyBytes_FromStringAndSize(NULL, (Py_ssize_t)(n * sizeof(double)));
  if (!xo || !po) {
    Py_XDECREF(xo);
    Py_XDECREF(po);
    PyBuffer_Release(&b);
    return NULL;
  }
  double *x = (double *)PyBytes_AS_STRING(xo), *p = (double *)PyBytes_AS_STRING(po);
  for (size_t i = 0; i < n; i++) {
    double ps = NAN;
    ic_result_pressure(self->r, s[i], &ps);
    x[i] = phys ? centre + s[i] * a0 : s[i];
    p[i] = phys ? ps * P / a0 : ps;
  }
  PyBuffer_Release(&b);
  return Py_BuildValue("(NN)", xo, po);
}

static PyObject *Result_get_method(PyObject *obj, void *unused) {
  ResultObject *self = (ResultObject *)obj;
  (void)unused;
  return PyUnicode_FromString(ic_result_method(self->r));
}
static PyObject *Result_get_status(PyObject *obj, void *unused) {
  ResultObject *self = (ResultObject *)obj;
  (void)unused;
  return PyLong_FromLong(self->status);
}
static PyObject *Result_get_message(PyObject *obj, void *unused) {
  ResultObject *self = (ResultObject *)obj;
  (void)unused;
  return PyUnicode_FromString(ic_result_message(self->r));
}

static PyMethodDef Result_methods[] = {
    {"values", Result_values, METH_NOARGS, "{name: value} of the values the solve produced."},
    {"get", Result_get, METH_O, "get(name) -> float or None."},
    {"warnings", Result_warnings, METH_NOARGS, "The warnings, a tuple of str."},
    {"pressure", Result_pressure, METH_VARARGS, "pressure(s: buffer of doubles) -> (x, p) bytes."},
    {NULL, NULL, 0, NULL}};

static PyGetSetDef Result_getset[] = {
    {"method", Result_get_method, NULL, "the scheme that produced the answer", NULL},
    {"status", Result_get_status, NULL, "IC_OK (0) or the IC_E* code", NULL},
    {"message", Result_get_message, NULL, "the failure message (\"\" on success)", NULL},
    {NULL, NULL, NULL, NULL, NULL}};

static PyTypeObject ResultType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "impcontact._impcontact.CResult",
    .tp_basicsize = sizeof(ResultObject),
    .tp_dealloc = Result_dealloc,
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "One solve's ic_result (wrapped by impcontact.Result).",
    .tp_methods = Result_methods,
    .tp_getset = Result_getset,
};

/* solve(kind, src, items, origin) -> CResult (status 0 or a failure that left a result), or
 * (status, message) when the scene was refused or nothing could be allocated. */
static PyObject *mod_solve(PyObject *m, PyObject *args) {
  (void)m;
  int kind;
  PyObject *src, *items, *ret;
  const char *origin;
  if (!PyArg_ParseTuple(args, "iOOs", &kind, &src, &items, &origin)) return NULL;
  ic_scene *sc = scene_from_args(kind, src, items, origin, &ret);
  if (!sc) return ret;
  if (ic_scene_sweep_count(sc)) { /* ic_solve would solve the base alone, silently */
    ic_scene_free(sc);
    return failure(IC_EINVAL, "the scene has sweep axes ([sweep]): impcontact.sweep() solves a sweep, "
                              "solve() one scene");
  }
  ic_result *r = NULL;
  int st;
  /* a solve of the default scene takes some 50 us to a few ms: other Python threads run
   * meanwhile (the scene and the result are this call's alone) */
  Py_BEGIN_ALLOW_THREADS
  st = ic_solve(sc, &r);
  Py_END_ALLOW_THREADS
  ic_scene_free(sc);
  if (!r) return failure(st, NULL);
  ResultObject *o = PyObject_New(ResultObject, &ResultType);
  if (!o) {
    ic_result_free(r);
    return NULL;
  }
  o->r = r;
  o->status = st;
  return (PyObject *)o;
}

/* ------------------------------------------------------------------ batches */

/* One case in C memory, so that the batch runs without the GIL: keys and values point into
 * one arena of the batch. */
typedef struct {
  size_t n;
  const char **keys, **values;
  char where[32];
} batch_case;

typedef struct {
  batch_case *cases;
  size_t ncases, next;
  size_t nv;           /* ic_result_value_count */
  double *values;      /* ncases x nv, NAN where absent */
  int *status;         /* 0, 1 (no trustworthy answer) or 2 (input error), as the CLI's lines */
  char **messages;     /* "" or the error (NULL: out of memory) */
  char **methods;      /* ic_result_method */
  char **warnings;     /* "; "-joined */
} batch_run;

static int batch_next(void *data, ic_batch_item *item) {
  batch_run *b = data;
  if (b->next >= b->ncases) return 0;
  batch_case *c = &b->cases[b->next++];
  memset(item, 0, sizeof *item);
  item->where = c->where;
  item->n = c->n;
  item->keys = c->keys;
  item->values = c->values;
  return 1;
}

static char *joined_warnings(const ic_result *r) {
  size_t n = ic_result_warning_count(r), len = 1;
  for (size_t i = 0; i < n; i++) len += strlen(ic_result_warning(r, i)) + 2;
  char *s = malloc(len);
  if (!s) return NULL;
  s[0] = '\0';
  for (size_t i = 0; i < n; i++) {
    if (i) strcat(s, "; ");
    strcat(s, ic_result_warning(r, i));
  }
  return s;
}

/* Fill row i of the output arrays from r (NULL: no answer). */
static int fill_row(batch_run *b, size_t i, const ic_result *r) {
  double *row = b->values + i * b->nv;
  for (size_t j = 0; j < b->nv; j++) {
    const char *name;
    row[j] = NAN;
    if (r && ic_result_value(r, j, &name, &row[j]) != IC_OK) row[j] = NAN;
  }
  b->methods[i] = strdup(r ? ic_result_method(r) : "");
  b->warnings[i] = r ? joined_warnings(r) : strdup("");
  return b->methods[i] && b->warnings[i] ? IC_OK : IC_ENOMEM;
}

static int batch_result(void *data, const ic_batch_outcome *o) {
  batch_run *b = data;
  size_t i = o->index;
  b->status[i] = o->status == IC_OK ? 0 : ic_status_is_input_error(o->status) ? 2 : 1;
  if (!(b->messages[i] = strdup(o->message ? o->message : ""))) return IC_ENOMEM;
  return fill_row(b, i, o->status == IC_OK ? o->result : NULL);
}

static void free_strings(char **s, size_t n) {
  if (!s) return;
  for (size_t i = 0; i < n; i++) free(s[i]);
  free(s);
}

/* A list of Python str from n C strings. */
static PyObject *str_list(char **s, size_t n) {
  PyObject *l = PyList_New((Py_ssize_t)n);
  for (size_t i = 0; l && i < n; i++) {
    PyObject *o = PyUnicode_FromString(s[i] ? s[i] : "");
    if (!o) {
      Py_DECREF(l);
      return NULL;
    }
    PyList_SET_ITEM(l, (Py_ssize_t)i, o);
  }
  return l;
}

/* batch(kind, src, items, cases, jobs): cases a list of lists of (key, value) str pairs.
 * Returns (values bytes [ncases x nvalues doubles], status bytes [int32], errors, methods,
 * warnings), or (status, message) when the base scene or the batch failed as a whole. */
static PyObject *mod_batch(PyObject *m, PyObject *args) {
  (void)m;
  int kind, jobs;
  PyObject *src, *items, *cases, *ret;
  if (!PyArg_ParseTuple(args, "iOOO!i", &kind, &src, &items, &PyList_Type, &cases, &jobs)) return NULL;
  Py_ssize_t nc = PyList_GET_SIZE(cases);
  /* every case's strings copied into one arena first: the list may change once the GIL is
   * released, the arena does not */
  size_t bytes = 0, npairs = 0;
  for (Py_ssize_t i = 0; i < nc; i++) {
    PyObject *c = PyList_GET_ITEM(cases, i);
    if (!PyList_Check(c)) {
      PyErr_SetString(PyExc_TypeError, "each case must be a list of (key, value) str pairs");
      return NULL;
    }
    for (Py_ssize_t j = 0; j < PyList_GET_SIZE(c); j++) {
      PyObject *kv = PyList_GET_ITEM(c, j);
      Py_ssize_t lk, lv;
      if (!PyTuple_Check(kv) || PyTuple_GET_SIZE(kv) != 2 || !PyUnicode_Check(PyTuple_GET_ITEM(kv, 0)) ||
          !PyUnicode_Check(PyTuple_GET_ITEM(kv, 1))) {
        PyErr_SetString(PyExc_TypeError, "each case must be a list of (key, value) str pairs");
        return NULL;
      }
      if (!PyUnicode_AsUTF8AndSize(PyTuple_GET_ITEM(kv, 0), &lk) ||
          !PyUnicode_AsUTF8AndSize(PyTuple_GET_ITEM(kv, 1), &lv))
        return NULL;
      bytes += (size_t)lk + (size_t)lv + 2;
      npairs++;
    }
  }
  ic_scene *base = scene_from_args(kind, src, items, "batch()", &ret);
  if (!base) return ret;
  batch_run b = {.ncases = (size_t)nc, .nv = ic_result_value_count(NULL)};
  size_t nn = b.ncases ? b.ncases : 1;
  char *arena = malloc(bytes + 1);
  const char **ptrs = malloc((2 * npairs + 1) * sizeof *ptrs);
  b.cases = calloc(nn, sizeof *b.cases);
  b.values = malloc(nn * b.nv * sizeof *b.values);
  b.status = calloc(nn, sizeof *b.status);
  b.messages = calloc(nn, sizeof *b.messages);
  b.methods = calloc(nn, sizeof *b.methods);
  b.warnings = calloc(nn, sizeof *b.warnings);
  PyObject *out = NULL;
  int st = IC_OK;
  char msg[1024] = "";
  if (!arena || !ptrs || !b.cases || !b.values || !b.status || !b.messages || !b.methods || !b.warnings) {
    PyErr_NoMemory();
    goto done;
  }
  char *a = arena;
  const char **pp = ptrs;
  for (Py_ssize_t i = 0; i < nc; i++) {
    PyObject *c = PyList_GET_ITEM(cases, i);
    batch_case *bc = &b.cases[i];
    bc->n = (size_t)PyList_GET_SIZE(c);
    bc->keys = pp;
    bc->values = pp + bc->n;
    pp += 2 * bc->n;
    snprintf(bc->where, sizeof bc->where, "cases[%zd]", i);
    for (size_t j = 0; j < bc->n; j++) {
      PyObject *kv = PyList_GET_ITEM(c, (Py_ssize_t)j);
      for (int w = 0; w < 2; w++) {
        Py_ssize_t l;
        const char *s = PyUnicode_AsUTF8AndSize(PyTuple_GET_ITEM(kv, w), &l);
        memcpy(a, s, (size_t)l + 1);
        (w ? bc->values : bc->keys)[j] = a;
        a += l + 1;
      }
    }
  }
  ic_batch_options opt = {.jobs = jobs};
  Py_BEGIN_ALLOW_THREADS
  st = ic_batch_run(base, batch_next, &b, batch_result, &b, &opt, msg, sizeof msg);
  Py_END_ALLOW_THREADS
  if (st) {
    out = failure(st, msg[0] ? msg : NULL);
    goto done;
  }
  PyObject *status = PyBytes_FromStringAndSize(NULL, (Py_ssize_t)(b.ncases * sizeof(int)));
  if (status) memcpy(PyBytes_AS_STRING(status), b.status, b.ncases * sizeof(int));
  out = Py_BuildValue("(NNNNN)", PyBytes_FromStringAndSize((const char *)b.values, (Py_ssize_t)(b.ncases * b.nv * sizeof(double))),
                      status, str_list(b.messages, b.ncases), str_list(b.methods, b.ncases),
                      str_list(b.warnings, b.ncases));
done:
  ic_scene_free(base);
  free(arena);
  free(ptrs);
  free(b.cases);
  free(b.values);
  free(b.status);
  free_strings(b.messages, b.ncases);
  free_strings(b.methods, b.ncases);
  free_strings(b.warnings, b.ncases);
  return out;
}

/* ------------------------------------------------------------------ sweeps */

typedef struct {
  size_t nv, total;
  double *values;
  char **methods, **warnings;
} sweep_run;

static int sweep_point(void *data, size_t index, size_t total, const ic_result *r) {
  sweep_run *s = data;
  if (!s->values) { /* the grid's size is known at the first point */
    s->total = total;
    s->values = malloc((total ? total : 1) * s->nv * sizeof *s->values);
    s->methods = calloc(total ? total : 1, sizeof *s->methods);
    s->warnings = calloc(total ? total : 1, sizeof *s->warnings);
    if (!s->values || !s->methods || !s->warnings) return IC_ENOMEM;
  }
  double *row = s->values + index * s->nv;
  for (size_t j = 0; j < s->nv; j++) {
    const char *name;
    if (ic_result_value(r, j, &name, &row[j]) != IC_OK) row[j] = NAN;
  }
  s->methods[index] = strdup(ic_result_method(r));
  s->warnings[index] = joined_warnings(r);
  return s->methods[index] && s->warnings[index] ? IC_OK : IC_ENOMEM;
}

/* sweep(kind, src, items, key, list) -> (values bytes [points x nvalues], methods,
 * warnings), or (status, message). */
static PyObject *mod_sweep(PyObject *m, PyObject *args) {
  (void)m;
  int kind;
  PyObject *src, *items, *ret;
  const char *key, *list;
  if (!PyArg_ParseTuple(args, "iOOss", &kind, &src, &items, &key, &list)) return NULL;
  ic_scene *sc = scene_from_args(kind, src, items, "sweep()", &ret);
  if (!sc) return ret;
  if (ic_scene_add_sweep_origin(sc, key, list, "sweep()")) {
    ret = failure(IC_EINVAL, ic_scene_message(sc));
    ic_scene_free(sc);
    return ret;
  }
  sweep_run s = {.nv = ic_result_value_count(NULL)};
  char msg[1024] = "";
  int st;
  Py_BEGIN_ALLOW_THREADS
  st = ic_sweep_run(sc, sweep_point, &s, msg, sizeof msg);
  Py_END_ALLOW_THREADS
  ic_scene_free(sc);
  if (st)
    ret = failure(st, msg);
  else
    ret = Py_BuildValue("(NNN)", PyBytes_FromStringAndSize((const char *)s.values, (Py_ssize_t)(s.total * s.nv * sizeof(double))),
                        str_list(s.methods, s.total), str_list(s.warnings, s.total));
  free(s.values);
  free_strings(s.methods, s.total);
  free_strings(s.warnings, s.total);
  return ret;
}

/* ------------------------------------------------------------------ registry */

/* [(name, help, unit, (choices...)), ...] of every scene key (--list-keys). */
static PyObject *mod_keys(PyObject *m, PyObject *unused) {
  (void)m, (void)unused;
  PyObject *l = PyList_New(0);
  for (size_t i = 0; l && ic_scene_key_name(i); i++) {
    PyObject *ch = PyList_New(0);
    for (size_t j = 0; ch && ic_scene_key_choices(i, j); j++) {
      PyObject *c = PyUnicode_FromString(ic_scene_key_choices(i, j));
      if (!c || PyList_Append(ch, c)) Py_CLEAR(ch);
      Py_XDECREF(c);
    }
    PyObject *t = ch ? Py_BuildValue("(sssN)", ic_scene_key_name(i), ic_scene_key_help(i), ic_scene_key_unit(i),
                                     PyList_AsTuple(ch))
                     : NULL;
    Py_XDECREF(ch);
    if (!t || PyList_Append(l, t)) Py_CLEAR(l);
    Py_XDECREF(t);
  }
  return l;
}

/* [(name, unit), ...] of every named result value, in report order. */
static PyObject *mod_value_names(PyObject *m, PyObject *unused) {
  (void)m, (void)unused;
  size_t n = ic_result_value_count(NULL);
  PyObject *l = PyList_New(0);
  for (size_t i = 0; l && i < n; i++) {
    const char *name;
    double v;
    ic_result_value(NULL, i, &name, &v);
    PyObject *t = Py_BuildValue("(ss)", name, ic_result_unit(name));
    if (!t || PyList_Append(l, t)) Py_CLEAR(l);
    Py_XDECREF(t);
  }
  return l;
}

static PyObject *mod_version(PyObject *m, PyObject *unused) {
  (void)m, (void)unused;
  return PyUnicode_FromString(ic_version());
}

static PyObject *mod_is_input_error(PyObject *m, PyObject *arg) {
  (void)m;
  long st = PyLong_AsLong(arg);
  if (st == -1 && PyErr_Occurred()) return NULL;
  return PyBool_FromLong(ic_status_is_input_error((int)st));
}

static PyObject *mod_strerror(PyObject *m, PyObject *arg) {
  (void)m;
  long st = PyLong_AsLong(arg);
  if (st == -1 && PyErr_Occurred()) return NULL;
  return PyUnicode_FromString(ic_strerror((int)st));
}

static PyMethodDef methods[] = {
    {"solve", mod_solve, METH_VARARGS, "solve(kind, src, items, origin)"},
    {"batch", mod_batch, METH_VARARGS, "batch(kind, src, items, cases, jobs)"},
    {"sweep", mod_sweep, METH_VARARGS, "sweep(kind, src, items, key, list)"},
    {"keys", mod_keys, METH_NOARGS, "the scene keys: [(name, help, unit, choices)]"},
    {"value_names", mod_value_names, METH_NOARGS, "the result values: [(name, unit)]"},
    {"version", mod_version, METH_NOARGS, "ic_version()"},
    {"is_input_error", mod_is_input_error, METH_O, "ic_status_is_input_error(status)"},
    {"strerror", mod_strerror, METH_O, "ic_strerror(status)"},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_impcontact",
                                    "The C API of libimpcontact, under the impcontact package.", -1, methods,
                                    NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__impcontact(void);
PyMODINIT_FUNC PyInit__impcontact(void) {
  if (PyType_Ready(&ResultType) < 0) return NULL;
  PyObject *m = PyModule_Create(&module);
  if (!m) return NULL;
  Py_INCREF(&ResultType);
  if (PyModule_AddObject(m, "CResult", (PyObject *)&ResultType) < 0) {
    Py_DECREF(&ResultType);
    Py_DECREF(m);
    return NULL;
  }
  return m;
}
