"""params.py: sphstab_params as a Python object with keyword arguments and the library's defaults."""
from ctypes import byref, c_char_p, sizeof

from . import _args, _lib, _enums as enums
from . import _kernel
from ._errors import InvalidError, error

_c = _lib.c

# Field name -> converter of a Python value; the order is the struct's.
_ENUM_FIELDS = {
    "form": enums.Form, "density": enums.Density, "lattice": enums.Lattice,
    "eos": enums.Eos, "integrator": enums.Integrator,
}
_INT_FIELDS = {"dim", "as_frozen"}
# size is the library's (sphstab_params_init sets it), not a parameter.
FIELDS = tuple(name for name, _ in _lib.CParams._fields_ if name != "size")
_TENSOR_FIELDS = {"deviatoric_prestress"}
_FIELD_SET = frozenset(FIELDS)


def convert(name, value):
    """The Python value of field name (a TypeError for a field that does not
    exist or a value of the wrong type)."""
    if name not in _FIELD_SET:
        raise TypeError("sphstab: sphstab_params has no field '%s' (fields: %s)" % (name, ", ".join(FIELDS)))
    if name == "kernel":
        return None if value is None else _kernel.kernel(value)
    if name in _ENUM_FIELDS:
        return _ENUM_FIELDS[name].parse(value, name)
    if name in _TENSOR_FIELDS:
        return _tensor(value, name)
    if name in _INT_FIELDS:
        # A C int: not wrapped (dim = 2^32 + 2 is not 2) nor truncated
        # (1.5 is a TypeError); InvalidError beyond a C int, as the
        # library's for a value it refuses; as_frozen, a flag, also takes
        # a bool.
        if name == "as_frozen" and isinstance(value, bool):
            return int(value)
        return _args.integer(value, name, _args.INT_MIN, _args.INT_MAX, invalid=True)
    try:
        return float(value)
    except (TypeError, ValueError):
        raise TypeError("sphstab: %s must be a number, not %r" % (name, value)) from None


def _tensor(value, name):
    """A 3 x 3 tensor as the 9 floats of its rows: 9 numbers, or 3 rows of 3
    (a nested sequence or an array of shape (3, 3))."""
    try:
        rows = [list(r) for r in value] if len(value) == 3 else None
        flat = [x for r in rows for x in r] if rows is not None else list(value)
        if len(flat) != 9 or (rows is not None and any(len(r) != 3 for r in rows)):
            raise ValueError
        return tuple(float(x) for x in flat)
    except (TypeError, ValueError):
        raise TypeError("sphstab: %s must be 9 numbers or 3 rows of 3 (a 3 x 3 tensor), not %r"
                        % (name, value)) from None


# Fields that only some settings read: a value other than the default,
# given while the setting ignores it, is a mistake the library cannot see
# (it ignores the field), so it is refused here as sphstab-map refuses
# the option: InvalidError naming the field.  A default value passes (so
# that Params(**p.as_dict()) works whatever p holds).
_DEFAULTS = {}


def _default(name):
    if not _DEFAULTS:
        cp = _lib.CParams()
        _c.sphstab_params_init_size(byref(cp), sizeof(cp))
        _DEFAULTS.update({n: getattr(cp, n) for n in ("gamma", "as_n", "as_dp", "as_frozen")})
    return _DEFAULTS[name]


def _refuse_ignored(p, given):
    as_on = p.as_epsilon > 0.0 or p.as_epsilon_c > 0.0
    for name in given:
        if name == "gamma" and p.eos == enums.Eos.LINEAR and p.gamma != _default("gamma"):
            why = "applies only to the Tait and polytropic equations of state (eos='tait' or 'polytrope')"
        elif name in ("as_n", "as_dp", "as_frozen") and not as_on and getattr(p, name) != _default(name):
            why = "applies only with artificial stress (as_epsilon or as_epsilon_c > 0)"
        else:
            continue
        raise InvalidError(_lib.CONSTANTS["SPHSTAB_EINVAL"], field=name, reason=why)


def refuse_ignored_changes(cp, changes):
    """The same rule for changes (name, converted value) to the C struct cp
    (Scene.set_params' in-place path), before any is applied."""
    view = {n: getattr(cp, n) for n in ("eos", "gamma", "as_epsilon", "as_epsilon_c", "as_n", "as_dp",
                                        "as_frozen")}
    view.update((n, v) for n, v in changes if n in view)
    _refuse_ignored(type("view", (), view), [n for n, _ in changes])


class Params:
    """The parameters of a scene or simulation (sphstab_params).

    Params() has the library's defaults (sphstab_params_init: the paper's
    scene in tension); keyword arguments set fields by their C names:
    Params(kernel="quartic", h=1.3, form="symmetric", density="summation").
    kernel is a name or a Kernel (None: cubic); the enum fields take a
    member of the enums (Form.SYMMETRIC), its name in any case, or an int.
    Fields are plain attributes; p.replace(**kw) returns a changed copy;
    p.check() raises the library's exception naming the wrong field.
    """

    __slots__ = tuple(FIELDS)

    def __init__(self, **kw):
        cp = _lib.CParams()
        _c.sphstab_params_init_size(byref(cp), sizeof(cp))
        self._set_from_c(cp, None)
        self.update(**kw)

    def update(self, **kw):
        for name, value in kw.items():
            setattr(self, name, value)
        _refuse_ignored(self, kw)
        return self

    def __setattr__(self, name, value):
        object.__setattr__(self, name, convert(name, value))

    def replace(self, **kw):
        p = self.copy()
        return p.update(**kw)

    def copy(self):
        p = object.__new__(Params)
        for name in FIELDS:
            object.__setattr__(p, name, getattr(self, name))
        return p

    def as_dict(self):
        return {name: getattr(self, name) for name in FIELDS}

    def __repr__(self):
        return "Params(%s)" % ", ".join("%s=%r" % (n, getattr(self, n)) for n in FIELDS)

    def __eq__(self, other):
        return isinstance(other, Params) and self.as_dict() == other.as_dict()

    # -- the C struct ------------------------------------------------------

    def _to_c(self):
        cp = _lib.CParams()
        _c.sphstab_params_init_size(byref(cp), sizeof(cp))  # (its size)
        for name in FIELDS:
            v = getattr(self, name)
            if name == "kernel":
                cp.kernel = v._ptr if v is not None else None
            elif name in _TENSOR_FIELDS:
                getattr(cp, name)[:] = v
            else:
                setattr(cp, name, int(v) if name in _ENUM_FIELDS or name in _INT_FIELDS else v)
        return cp

    def _set_from_c(self, cp, owner):
        for name in FIELDS:
            v = getattr(cp, name)
            if name == "kernel":
                v = _kernel.from_pointer(v, owner)
            object.__setattr__(self, name, convert(name, v) if name != "kernel" else v)

    @classmethod
    def _from_c(cls, cp, owner=None):
        p = object.__new__(cls)
        p._set_from_c(cp, owner)
        return p

    def check(self):
        """Raise the library's exception (with .field and .reason) unless
        sphstab_params_check accepts these parameters."""
        with _kernel.watch(self.kernel):  # the check evaluates the kernel
            raise_for(self._to_c(), None)


def raise_for(cp, status, context=None):
    """Raise the exception of a failure on parameters cp: the field and reason
    of sphstab_params_check_field when it fails with the same status (or when
    status is None), else the status alone."""
    field, reason = c_char_p(), c_char_p()
    st = _c.sphstab_params_check_field(byref(cp), byref(field), byref(reason))
    if status is None:
        if st == 0:
            return
        status = st
    if st == status and field.value is not None:
        raise error(status, field.value.decode(), reason.value.decode() if reason.value else None, context)
    raise error(status, context=context)


def make(params, kw):
    """Params from an optional Params (copied) and keyword arguments."""
    if params is None:
        return Params(**kw)
    if not isinstance(params, Params):
        raise TypeError("sphstab: params must be a Params, not %r" % (params,))
    return params.replace(**kw)
