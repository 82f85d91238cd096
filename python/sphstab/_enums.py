"""enums.py: the C enums as Python IntEnums, made from the table of _lib.py; their names are the library's (sphstab_enum_name, sphstab_enum_find: any case, '_' for '-')."""
import enum
import re
from ctypes import byref, c_int

from . import _args, _lib
from ._errors import InvalidError

_EINVAL = _lib.CONSTANTS["SPHSTAB_EINVAL"]
_c = _lib.c


def names(kind):
    """The library's names of the values 0, 1, ... of an enum kind (SPHSTAB_ENUM_*)."""
    return [_c.sphstab_enum_name(kind, v).decode() for v in range(_c.sphstab_enum_values(kind))]


def find(kind, name):
    """The value the library reads name as (sphstab_enum_find), or None."""
    if "\0" in name:  # a C string ends there: never a name
        return None
    v = c_int()
    return v.value if _c.sphstab_enum_find(kind, name.encode(), byref(v)) == 0 else None


def unknown(kind, name, field):
    """The InvalidError (a ValueError) of an unknown name, naming the field,
    the names and the library's near misses (sphstab_enum_suggest)."""
    near, i = [], 0
    if "\0" not in name:
        while True:
            s = _c.sphstab_enum_suggest(kind, name.encode(), i)
            if s is None:
                break
            near.append("'%s'" % s.decode())
            i += 1
    hint = "; did you mean %s?" % " or ".join(near) if near else ""
    return InvalidError(_EINVAL, field=field,
                        reason="unknown %s '%s' (one of %s)%s" % (field, name, ", ".join(names(kind)), hint))


class _Enum(enum.IntEnum):
    @classmethod
    def parse(cls, value, what=None):
        """A member from a member, an int or a name ("summation", "FIXED_ENDS",
        "fixed-ends"), read by the library; an int that is not a member is
        returned as a plain int, for the library to judge (it names the
        field), unless it is outside the range of a C int (InvalidError: it
        would wrap).  An unknown name raises InvalidError (a ValueError)
        with .field = what (the parameter's name; the enum's name when what
        is None) and the library's near misses in .reason."""
        if isinstance(value, cls):
            return value
        if isinstance(value, str):
            v = find(cls._kind, value.strip())
            if v is not None:
                return cls(v)
            raise unknown(cls._kind, value, what or cls.__name__)
        if isinstance(value, bool) or not hasattr(value, "__index__"):
            raise TypeError("sphstab: %s must be a %s, a name or an int, not %r"
                            % (what or cls.__name__, cls.__name__, value))
        i = value.__index__()
        if not _args.INT_MIN <= i <= _args.INT_MAX:  # a C enum is an int: never wrapped
            field = what or cls.__name__
            raise InvalidError(_EINVAL, field=field, reason="%d is not a value of %s (not even a C int)" % (i, cls.__name__))
        try:
            return cls(i)
        except ValueError:
            return i

    def __str__(self):
        """The library's name (sphstab_enum_name): "summation", "unstable-dt";
        COUNT, which has none, as its member name."""
        s = _c.sphstab_enum_name(self._kind, int(self))
        return s.decode() if s is not None else self.name.lower()


def _make(name):
    prefix, members = _lib.ENUMS[name]
    e = _Enum(name, members, module=__name__)  # [(name, C value)]
    # Its kind: SPHSTAB_ENUM_ and the C type's name (CellVerdict: sphstab_cell_verdict).
    e._kind = _lib.CONSTANTS["SPHSTAB_ENUM_" + re.sub(r"(?<!^)([A-Z])", r"_\1", name).upper()]
    return e


KERNEL = _lib.CONSTANTS["SPHSTAB_ENUM_KERNEL"]


Form = _make("Form")
Density = _make("Density")
Lattice = _make("Lattice")
Eos = _make("Eos")
Integrator = _make("Integrator")
Axis = _make("Axis")
Verdict = _make("Verdict")
CellVerdict = _make("CellVerdict")
Boundary = _make("Boundary")
Viscosity = _make("Viscosity")
Field = _make("Field")
Record = _make("Record")
