"""layout.py: the binding's view of the C API in tools/bind_api.py's listing format (layout or sigs), to compare with the headers'."""
import ctypes
import sys

from sphstab import _lib


def member_kind(t):
    count = 1
    if issubclass(t, ctypes.Array):
        t, count = t._type_, t._length_
    if t in (ctypes.c_double,):
        return "real", count
    if t in (ctypes.c_int, ctypes.c_uint):
        return "int", count
    if t is ctypes.c_size_t:
        return "size", count
    if t is ctypes.c_long:
        return "long", count
    if t in (ctypes.c_void_p, ctypes.c_char_p) or issubclass(t, ctypes._Pointer):
        return "ptr", count
    if issubclass(t, ctypes._CFuncPtr):
        return "funptr", count
    if issubclass(t, ctypes.Structure):
        return "struct", count
    raise TypeError("no kind for %r" % (t,))


def layout():
    for s in _lib.STRUCTS:
        print("struct %s %d" % (s.c_name, ctypes.sizeof(s)))
        for name, t in s._fields_:
            kind, count = member_kind(t)
            d = getattr(s, name)
            print("field %s %s %d %d %s %d" % (s.c_name, name, d.offset, d.size, kind, count))
    for name, value in _lib.CONSTANTS.items():
        print("const %s %s" % (name, value))


def sigs():
    for name, (res, args) in sorted(_lib.PROTOTYPES.items()):
        print(("func %s %s %s" % (name, _lib.kind(res), " ".join(_lib.kind(a) for a in args))).rstrip())


if __name__ == "__main__":
    {"layout": layout, "sigs": sigs}[sys.argv[1]]()
