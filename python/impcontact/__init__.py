"""impcontact: plane contact of a punch on an elastic half-space with micro-undulations.

The Python interface to libimpcontact, the library behind the impcontact(1) program: the
same solver (a C extension over its public API), the same scenes, keys and messages.

    >>> import impcontact
    >>> r = impcontact.solve(load_P=2e5)          # or solve(**{"load.P": 2e5})
    >>> r.a0, r.error_estimate_lam, r.method      # every reported quantity, in SI units
    >>> x, p = r.pressure(101)                    # NumPy arrays: x in m, p in Pa
    >>> t = impcontact.batch([{"load.P": 1e5}, {"load.P": 2e5}], jobs=2)
    >>> t["a0"], t["status"], t["error"]          # one array per quantity, in input order
    >>> s = impcontact.sweep("load.P", [1e5, 2e5, 4e5])   # warm-started, as --sweep

Keys are "section.key" as in a scene file or --set, or section_key as Python keywords
(the section, an underscore, the key: load_P, surface_amplitude, output_flat_layer).
Values may be numbers, str (choice keys, tables) or bool (yes/no keys).  A scene is the
built-in default, a scene file's path, or scene text (anything with a newline or "=").

Errors: InputError for an invalid scene, key or value (the program's exit status 2),
SolveError for an answer that cannot be trusted (exit status 1), with the program's
messages.  Both derive from impcontact.Error.

The scene keys, their units and ranges (impcontact --list-keys) follow.
"""

import os as _os

import numpy as _np

from . import _impcontact

__all__ = ["solve", "batch", "sweep", "keys", "quantities", "Result", "Table", "Error", "InputError",
           "SolveError", "__version__"]

__version__ = _impcontact.version()


class Error(Exception):
    """A failure of impcontact; .status is the library's IC_E* code, .message the text."""

    def __init__(self, message, status):
        super().__init__(message)
        self.message = message
        self.status = status


class InputError(Error, ValueError):
    """An invalid scene, key or value (impcontact(1) exits with status 2)."""


class SolveError(Error, ArithmeticError):
    """No trustworthy answer (impcontact(1) exits with status 1).

    .result is the partial Result when the solve got that far (the last level solved when
    the tolerance was not met, IC_ETOL: its values and estimates), else None; .estimate is
    its largest error estimate, or None."""

    def __init__(self, message, status, result=None):
        super().__init__(message, status)
        self.result = result
        est = [v for k, v in (result._values.items() if result is not None else ())
               if k.startswith("error_estimate.") and v == v]
        self.estimate = max(est) if est else None


def _raise(status, message, result=None):
    if _impcontact.is_input_error(status):
        raise InputError(message, status)
    raise SolveError(message, status, result)


# ---------------------------------------------------------------- keys and values

_KEYS = tuple(_impcontact.keys())            # (name, help, unit, choices)
_KEY_NAMES = frozenset(k[0] for k in _KEYS)
_VALUES = tuple(_impcontact.value_names())    # (name, unit), report order
_NVALUES = len(_VALUES)


def keys():
    """The scene keys: a list of (name, unit, help, choices), as impcontact --list-keys."""
    return [(n, u, h, c) for n, h, u, c in _KEYS]


def quantities():
    """The reported quantities: a list of (name, unit) in report order ("" dimensionless)."""
    return list(_VALUES)


def _key(name):
    """section_key (a Python keyword) or section.key to "section.key"."""
    if "." in name:
        return name
    sec, sep, rest = name.partition("_")
    return sec + "." + rest if sep else name


def _text(v):
    if isinstance(v, str):
        return v
    if isinstance(v, (bool, _np.bool_)):
        return "yes" if v else "no"
    if isinstance(v, (int, _np.integer)):
        return str(int(v))
    if isinstance(v, (float, _np.floating)):
        return repr(float(v))            # shortest round trip: the value itself
    return str(v)


def _items(keys):
    return [(_key(k), _text(v)) for k, v in keys.items()]


def _source(scene):
    """(kind, src) of ic_scene: 0 the default scene, 1 a file, 2 scene text."""
    if scene is None:
        return 0, None
    if isinstance(scene, _os.PathLike):
        return 1, _os.fspath(scene)
    if isinstance(scene, str):
        return (2, scene) if ("\n" in scene or "=" in scene) else (1, scene)
    raise TypeError("scene must be None, a path or scene text, not %s" % type(scene).__name__)


# ---------------------------------------------------------------- results

class Result:
    """One solve: every reported quantity as an attribute (SI units; see each one's doc),
    .estimates (the error estimates), .warnings, .method, .n, .pressure(points)."""

    __slots__ = ("_core", "_dict")

    def __init__(self, core):
        self._core = core
        self._dict = None

    @property
    def _values(self):
        # built on first use: a single attribute reads its value from the C result directly
        if self._dict is None:
            self._dict = self._core.values()
        return self._dict

    @property
    def method(self):
        """The scheme that produced the answer (enriched, spectral, mapped, paper,
        winkler, closed-form, complete)."""
        return self._core.method

    @property
    def warnings(self):
        """The warnings (contact-assumption checks, model premises), a tuple of str."""
        return self._core.warnings()

    @property
    def estimates(self):
        """The error estimates, {"lam": ..., "a0": ..., "p_max": ...} (those produced)."""
        return {k[15:]: v for k, v in self._values.items() if k.startswith("error_estimate.")}

    def values(self):
        """{name: value} of every quantity this scene produced, in report order (the JSON
        report's numbers; error estimates as "error_estimate.lam", ...)."""
        return dict(self._values)

    def pressure(self, points=101):
        """The contact pressure as NumPy arrays (x, p): x in m and p in Pa for a physical
        scene, s = x/a0 and p* = p a0/P otherwise.  points is a count (points evenly from
        s = -1 to 1, the report's table) or an array of s."""
        if isinstance(points, (int, _np.integer)):
            n = int(points)
            if n < 2:
                raise ValueError("points must be at least 2")
            s = -1.0 + 2.0 * _np.arange(n, dtype=float) / (n - 1)
        else:
            s = _np.ascontiguousarray(points, dtype=float).ravel()
        x, p = self._core.pressure(s)
        return _np.frombuffer(x, dtype=float), _np.frombuffer(p, dtype=float)

    def __repr__(self):
        shown = ", ".join("%s=%r" % (k, v) for k, v in list(self._values.items())[:6])
        return "<impcontact.Result method=%s %s>" % (self.method, shown)

    def __dir__(self):
        return sorted(set(object.__dir__(self)) |
                      {k.replace(".", "_") for k in self._values})


def _attr(name, unit):
    def get(self):
        v = self._core.get(name) if self._dict is None and not self._core.status else \
            self._values.get(name)
        if v is None:
            raise AttributeError("%s: not produced by this scene" % name)
        return v
    get.__name__ = name.replace(".", "_")
    get.__doc__ = "%s%s (absent where the scene does not produce it)" % (
        name, " [%s]" % unit if unit else " (dimensionless)")
    return property(get, doc=get.__doc__)


for _n, _u in _VALUES:
    setattr(Result, _n.replace(".", "_"), _attr(_n, _u))
del _n, _u


def solve(scene=None, **keys):
    """Solve one scene and return its Result.

    scene: None (the built-in default scene), a scene file's path, or scene text.
    keys:  overrides, as section_key=value (load_P=2e5) or **{"section.key": value}.

    Raises InputError (invalid scene, key or value) or SolveError (no trustworthy answer;
    .result and .estimate carry what the solve reached), with the messages of impcontact(1).
    """
    kind, src = _source(scene)
    out = _impcontact.solve(kind, src, _items(keys) if keys else [], "solve()")
    if type(out) is tuple:
        _raise(*out)
    if out.status:
        _raise(out.status, out.message, Result(out))
    return Result(out)


# ---------------------------------------------------------------- tables

class Table(dict):
    """{column: NumPy array}, rows in input order; columns also as attributes
    (error_estimate.lam as t.error_estimate_lam)."""

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            pass
        for k in self:
            if k.replace(".", "_") == name:
                return self[k]
        raise AttributeError(name)

    def __dir__(self):
        return sorted(set(dir(dict)) | {k.replace(".", "_") for k in self})


def _columns(values, rows, extra):
    """The value columns present in any row (NaN elsewhere), as the sweep table's."""
    a = _np.frombuffer(values, dtype=float).reshape(rows, _NVALUES) if rows else \
        _np.empty((0, _NVALUES))
    t = Table(extra)
    present = ~_np.isnan(a)
    for j, (name, _unit) in enumerate(_VALUES):
        if present[:, j].any():
            t[name] = a[:, j].copy()
    return t


def _cases(cases):
    """Cases as (ids, [[(key, text), ...], ...]): a list of dicts, or a mapping of
    equal-length columns (dict of arrays, NumPy record array, pandas DataFrame)."""
    names = None
    if getattr(getattr(cases, "dtype", None), "names", None):        # NumPy record array
        names = list(cases.dtype.names)
        cols = {n: cases[n] for n in names}
    elif hasattr(cases, "columns") and hasattr(cases, "__getitem__"):  # DataFrame, duck-typed
        names = [str(c) for c in cases.columns]
        cols = {str(c): cases[c] for c in cases.columns}
    elif hasattr(cases, "keys") and hasattr(cases, "__getitem__"):     # a mapping of columns
        names = list(cases.keys())
        cols = {n: cases[n] for n in names}
    ids = None
    if names is not None:
        lists = {}
        for n in names:
            c = cols[n]
            c = c.to_numpy() if hasattr(c, "to_numpy") else c
            lists[n] = c.tolist() if hasattr(c, "tolist") else list(c)
        lengths = {len(v) for v in lists.values()}
        if len(lengths) > 1:
            raise ValueError("batch: the columns differ in length (%s)" %
                             ", ".join("%s: %d" % (n, len(v)) for n, v in lists.items()))
        nrows = lengths.pop() if lengths else 0
        if "id" in lists:
            ids = lists.pop("id")
        keyed = [(_key(n), v) for n, v in lists.items()]
        rows = [[(k, _text(v[i])) for k, v in keyed] for i in range(nrows)]
    else:
        rows = []
        have_id = False
        for c in cases:
            if "id" in c:
                have_id = True
        ids = [] if have_id else None
        for c in cases:
            if have_id:
                ids.append(c.get("id"))
            rows.append([(_key(k), _text(v)) for k, v in c.items() if k != "id"])
    return ids, rows


def batch(cases, jobs=0, scene=None, **keys):
    """Solve many cases of one base scene on jobs threads (0: one per core) with the GIL
    released, each from a fresh copy of the base and a cold solve, as impcontact --batch.

    cases: a list of dicts {"section.key" or section_key: value, "id": ...}, or a mapping
           of equal-length columns (a dict of arrays, a NumPy record array, a pandas
           DataFrame); scene and keys give the base scene as for solve().
    Returns a Table, in input order: one float array per reported quantity (NaN where a
    row has none), "method", "warnings", "status" (0, 1 no trustworthy answer, 2 input
    error: the CLI's batch line statuses) and "error" ("" or the batch line's message),
    and "id" when the cases have ids.  A failing row does not stop the batch; InputError
    for an invalid base scene.
    """
    kind, src = _source(scene)
    ids, rows = _cases(cases)
    out = _impcontact.batch(kind, src, _items(keys) if keys else [], rows, int(jobs))
    if len(out) == 2:
        _raise(*out)
    values, status, errors, methods, warnings = out
    extra = {}
    if ids is not None:
        extra["id"] = _np.array(ids, dtype=object)
    t = _columns(values, len(rows), extra)
    t["method"] = _np.array(methods, dtype=object)
    t["warnings"] = _np.array(warnings, dtype=object)
    t["status"] = _np.frombuffer(status, dtype=_np.intc).astype(int)
    t["error"] = _np.array(errors, dtype=object)
    return t


def sweep(key, values, scene=None, **keys):
    """Solve the scene at each value of key, each point warm-started from its predecessor
    (as impcontact --sweep KEY=LIST), and return a Table: the column key (the values),
    one float array per reported quantity, "method" and "warnings".

    key: "section.key" or section_key, a numeric or a choice key; values: a sequence.
    Raises as solve() does, at the first point that fails (its message names the point)."""
    kind, src = _source(scene)
    k = _key(key)
    vals = list(values)
    if not vals:
        raise InputError("sweep(): %s: no values" % k, 1)
    out = _impcontact.sweep(kind, src, _items(keys) if keys else [], k, ",".join(_text(v) for v in vals))
    if len(out) == 2:
        _raise(*out)
    data, methods, warnings = out
    try:
        col = _np.array(vals, dtype=float)
    except (TypeError, ValueError):
        col = _np.array(vals, dtype=object)
    t = _columns(data, len(methods), {k: col})
    t["method"] = _np.array(methods, dtype=object)
    t["warnings"] = _np.array(warnings, dtype=object)
    return t


# ---------------------------------------------------------------- documentation

def _key_doc():
    lines = []
    for name, help_, unit, choices in _KEYS:
        lines.append("    %-26s %-5s %s" % (name, unit or "-", help_))
        if choices:
            lines.append("    %-26s       choices: %s" % ("", ", ".join(choices)))
    return "\n".join(lines)


def _value_doc():
    return "\n".join("    %-36s %s" % (n, u or "-") for n, u in _VALUES)


_KEYS_TEXT = _key_doc()
__doc__ += "\n" + _KEYS_TEXT + "\n\nReported quantities (Result attributes; unit, - dimensionless):\n" + \
    _value_doc() + "\n"
solve.__doc__ += "\n    Keys (section.key, unit, help):\n" + _KEYS_TEXT + "\n"
