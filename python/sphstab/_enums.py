"""enums.py: the C enums as Python IntEnums, made from the table of _lib.py; names are accepted in any case."""
import enum

from . import _args, _lib
from ._errors import InvalidError

_EINVAL = _lib.CONSTANTS["SPHSTAB_EINVAL"]


class _Enum(enum.IntEnum):
    @classmethod
    def parse(cls, value, what=None):
        """A member from a member, an int or a name ("summation", "FIXED_ENDS",
        "fixed-ends"); an int that is not a member is returned as a plain int,
        for the library to judge (it names the field), unless it is outside
        the range of a C int (InvalidError: it would wrap).  An unknown name
        raises InvalidError (a ValueError) with .field = what (the
        parameter's name; the enum's name when what is None)."""
        if isinstance(value, cls):
            return value
        if isinstance(value, str):
            key = value.strip().upper().replace("-", "_")
            if key in cls.__members__ and key != "COUNT":
                return cls.__members__[key]
            names = ", ".join(m.name.lower() for m in cls if m.name != "COUNT")
            # As an unknown kernel name: InvalidError (a ValueError) naming
            # the parameter, the way the library names a wrong field.
            field = what or cls.__name__
            raise InvalidError(_EINVAL, field=field,
                               reason="unknown %s '%s' (one of %s)" % (field, value, names))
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
        return self.name.lower()


def _make(name):
    prefix, members = _lib.ENUMS[name]
    return _Enum(name, members, module=__name__)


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
