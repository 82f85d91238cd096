"""_lib.py: the shared library, loaded once, and the ctypes prototypes of every public C function.

Where the library is looked for, in order:
  1. the file named by the environment variable SPHSTAB_LIBRARY;
  2. the library that `make install` recorded in _config.py (LIBRARY);
  3. the build tree this package sits in: ../../build/libsphstab.so.2 from
     this file (PYTHONPATH=python in a built clone);
  4. libsphstab.so.2 through the dynamic loader's own search path.
The first that exists is loaded; a failure names every place tried.

The structs, constants, enums and prototypes are made here from _api.json,
which tools/bindgen.py generates from include/sphstab/*.h (make bindings);
tests/test_python.sh fails while _api.json is not what the generator makes
of the headers, and compares the ctypes structs' sizes and offsets, the
constants and every prototype's argument kinds with what the C headers say
(tools/bind_api.py), so that a header change the binding misses fails a
test instead of corrupting memory.
"""
import ctypes
import json
import os
from ctypes import POINTER, c_char_p, c_double, c_int, c_long, c_size_t, c_uint, c_void_p

from numpy import dtype as _np_dtype
from numpy import ndarray as _ndarray

from . import _config

SONAME = "libsphstab.so.2"


def _candidates():
    env = os.environ.get("SPHSTAB_LIBRARY")
    if env:
        return [env]  # an explicit choice is never second-guessed
    here = os.path.dirname(os.path.abspath(__file__))
    out = []
    if _config.LIBRARY:
        out.append(_config.LIBRARY)
    out.append(os.path.join(here, os.pardir, os.pardir, "build", SONAME))
    out.append(SONAME)
    return out


def _load():
    tried = []
    for path in _candidates():
        if os.sep in path and not os.path.exists(path):
            tried.append("%s (no such file)" % path)
            continue
        try:
            return ctypes.CDLL(path), path
        except OSError as e:
            tried.append("%s (%s)" % (path, e))
    raise ImportError("sphstab: cannot load the C library; tried: %s.  Set SPHSTAB_LIBRARY to the "
                      "path of libsphstab.so.2 (or PYTHONPATH=python in a built clone)" % "; ".join(tried))


lib, path = _load()


# ---------------------------------------------------------------------------
# Where the line falls.  _api.json, beside this file, is generated from the
# headers by tools/bindgen.py (make bindings): the structs, the constants and
# enumerators, the enums and every function with the type of its result and
# of each parameter.  What follows here is written by hand: how each of those
# types is passed in Python (the table _SCALARS, the argument classes below,
# which carry the signature kind that tools/bind_api.py gives the C type so
# that tests/test_python.sh can check every prototype), and the names the
# package uses for what the file describes (CParams for sphstab_params,
# Scene_p for a sphstab_scene handle, Form for sphstab_form, ...).  A header
# change reaches this module through _api.json alone.

with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "_api.json")) as _f:
    API = json.load(_f)

_SCALARS = {"int": c_int, "unsigned": c_uint, "double": c_double, "size_t": c_size_t, "long": c_long}
_KINDS = {c_int: "I", c_uint: "I", c_double: "D", c_size_t: "Z", c_long: "L"}  # tools/bind_api.py's


def _camel(c_name):
    """sphstab_cell_verdict -> CellVerdict."""
    return "".join(w.capitalize() for w in c_name[len("sphstab_"):].split("_"))


class _Array:
    """A pointer to several values (doubles, longs, ...) from a C-contiguous
    numpy array of the right dtype, None (NULL), or a ctypes byref/pointer."""
    dtype = None
    kind = None

    @classmethod
    def from_param(cls, obj):
        if obj is None:
            return None
        if isinstance(obj, _ndarray):
            flags = obj.flags
            if obj.dtype is not cls.dtype_object or not flags.c_contiguous:
                raise TypeError("sphstab: internal: array of %s, want C-contiguous %s"
                                % (obj.dtype, cls.dtype))
            if flags.writeable and obj.size:
                # The cheapest address of a writable buffer (a few times
                # faster than obj.ctypes.data, which a batch call pays per
                # array).
                return ctypes.byref(ctypes.c_char.from_buffer(obj))
            return c_void_p(obj.ctypes.data)
        return obj  # byref(c_double()) and friends


_ARRAYS = {}


def _array(name):
    """The argument class of a pointer to several values of the scalar type
    name: DoubleArray (kind D*) for double, LongArray (L*) for long, ..."""
    if name not in _ARRAYS:
        t = _SCALARS[name]
        _ARRAYS[name] = type(_camel("sphstab_" + name) + "Array", (_Array,),
                             {"dtype": _np_dtype(t).name, "dtype_object": _np_dtype(t), "kind": _KINDS[t] + "*"})
    return _ARRAYS[name]


DoubleArray, LongArray = _array("double"), _array("long")

# A handle (an opaque struct pointer) of each kind: Scene_p for
# sphstab_scene, with kind H:sphstab_scene.
HANDLES = {h: type(_camel(h) + "_p", (c_void_p,), {"kind": "H:" + h}) for h in API["handles"]}

STRUCT = {}  # C name -> ctypes.Structure (CParams for sphstab_params)
_CALLBACKS = {}


def _split(spelling):
    """The comma-separated types of a callback's parameters."""
    out, depth, cur = [], 0, ""
    for ch in spelling:
        if ch == "," and depth == 0:
            out.append(cur)
            cur = ""
            continue
        depth += (ch == "(") - (ch == ")")
        cur += ch
    return out + [cur] if cur else out


def _ctype(t, member=False):
    """The ctypes type of an _api.json type (a struct member's if member:
    a handle there is a plain c_void_p)."""
    if t == "void":
        return None
    if t in _SCALARS:
        return _SCALARS[t]
    if t == "char*":
        return c_char_p
    if t == "char**":
        return POINTER(c_char_p)
    if t == "void*":
        return c_void_p
    if t.startswith("H:"):
        return c_void_p if member else HANDLES[t[2:]]
    if t.startswith("F:"):
        if t not in _CALLBACKS:
            ret, _, params = t[2:-1].partition("(")
            _CALLBACKS[t] = ctypes.CFUNCTYPE(_ctype(ret), *[_ctype(p) for p in _split(params)])
        return _CALLBACKS[t]
    if t.startswith("S:"):
        inner = STRUCT[t[2:].rstrip("*[]")]
        return inner if t[-1] not in "*]" else POINTER(inner)
    if t.endswith("[]"):
        return _array(t[:-2])
    if t.endswith("*"):
        return POINTER(_SCALARS[t[:-1]])
    raise ImportError("sphstab: _api.json has a type this package does not know: %r" % t)


for _name, _members in API["structs"]:
    STRUCT[_name] = type("C" + _camel(_name), (ctypes.Structure,), {
        "_fields_": [(m, _ctype(t, member=True) * n if n > 1 else _ctype(t, member=True))
                     for m, t, n in _members],
        "c_name": _name})
STRUCTS = list(STRUCT.values())
globals().update({s.__name__: s for s in STRUCTS})
globals().update({h.__name__: h for h in HANDLES.values()})
# The type of a kernel's callbacks, as sphstab_kernel_def declares f.
KERNEL_FN = dict(STRUCT["sphstab_kernel_def"]._fields_)["f"]

# Every constant of the headers (#defines and enumerators), by C name.
CONSTANTS = dict(API["constants"])


def _enum(c_name, members):
    """(C prefix, names in order from 0) of a C enum, for _enums.py: the
    prefix is what its members share up to an underscore (a _COUNT member
    aside, which is named COUNT)."""
    names = [n for n, _ in members]
    core = [n for n in names if not n.endswith("_COUNT")] or names
    prefix = os.path.commonprefix(core)
    prefix = prefix[:prefix.rfind("_") + 1]
    if [v for _, v in members] != list(range(len(members))):
        raise ImportError("sphstab: the values of %s are not 0, 1, 2, ...: the Python enums need that" % c_name)
    return prefix, ["COUNT" if n.endswith("_COUNT") and n not in core else n[len(prefix):] for n in names]


# The enumerators of each named C enum, by the Python enum's name (Form for
# sphstab_form); the enums of _enums.py are made from this table.
ENUMS = {_camel(name): _enum(name, members) for name, members in API["enums"]}

# The prototypes: name -> (restype, argtypes).
PROTOTYPES = {name: (_ctype(ret), [_ctype(t) for _, t in params]) for name, ret, params in API["functions"]}


class _Functions:
    """The C functions as attributes, prototyped (c.sphstab_scene_alloc)."""


c = _Functions()
_missing = []
for _name, (_res, _args) in PROTOTYPES.items():
    try:
        _f = getattr(lib, _name)
    except AttributeError:
        _missing.append(_name)
        continue
    _f.restype = _res
    _f.argtypes = _args
    setattr(c, _name, _f)
if _missing:
    raise ImportError("sphstab: the library %s lacks %s: it is older than this package (%s)"
                      % (path, ", ".join(_missing), CONSTANTS["SPHSTAB_VERSION"]))


def raw(name):
    """A second binding of the C function name, for loops that call it once
    per map row: the prototype of PROTOTYPES (the one the headers are
    checked against) with every pointer argument (handles, arrays, structs)
    taken as a plain address, an int the caller computed once.  It skips
    the per-call conversions of the checked argument types (about 1 us a
    call of sphstab_growth_rate_n); the caller must pass valid addresses of
    the right types, which is why only the package's own loops use it."""
    res, args = PROTOTYPES[name]
    f = lib[name]  # a new function object: c's prototypes stay as they are
    f.restype = res
    f.argtypes = [t if t in _SCALARS.values() else c_void_p for t in args]
    return f


def kind(t):
    """The signature kind of a ctypes type (tools/bind_api.py's kinds)."""
    if t is None:
        return "V"
    if hasattr(t, "kind"):
        return t.kind
    scalar = _KINDS
    if t in scalar:
        return scalar[t]
    if t is c_char_p:
        return "C*"
    if t is c_void_p:
        return "*"
    if issubclass(t, ctypes._CFuncPtr):
        return "F"
    if hasattr(t, "_type_"):
        inner = t._type_
        if inner is c_char_p:
            return "P"
        if inner in scalar:
            return scalar[inner] + "*"
        if hasattr(inner, "c_name"):
            return "S:%s*" % inner.c_name
    raise TypeError("no kind for %r" % (t,))
