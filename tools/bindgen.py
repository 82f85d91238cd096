#!/usr/bin/python3
"""bindgen.py: the Python and Fortran bindings' mirror of the C API, written from the headers (make bindings).

Usage: tools/bindgen.py [--out DIR | --check FILE...] include/sphstab.h

From the umbrella header and the headers it includes (read as data by
tools/bind_api.py) it writes, under DIR (default: the current directory):

  python/sphstab/_api.json   the structs (members, types, array lengths),
                             constants and enumerators (values), enums and
                             functions (return and parameter types, each
                             pointer said to point to one value or several)
                             that python/sphstab/_lib.py turns into ctypes
                             structures and prototypes when it is imported
  fortran/sphstab_api.inc    the bind(C) derived types, enumerators,
                             parameters and interfaces that the module
                             fortran/sphstab.f90 includes

Both are committed (so that neither make install nor a user of either
binding needs this program); tests/test_python.sh and tests/test_fortran.sh
run it with --check, which fails, naming each struct, function or constant
that differs and how, while a committed file is not what it makes of the
headers.

What a declaration does not say, and the bindings need, is the only
hand-written knowledge of the C API here:

  - whether a pointer to numbers points to one value (a scalar
    intent(out) argument in Fortran, a ctypes POINTER in Python) or to
    several (an assumed-size array x(*), a numpy array): a const pointer
    to numbers is several (one input value is passed by value); a
    non-const pointer to doubles or structs is one value unless its
    function is a batch (it has a size_t parameter named count or cap, or
    ending in _stride) or the table ARRAY_OUTPUTS names it; other pointers
    are one value;
  - where NULL changes what a call means (the table NULL_FORMS): Fortran
    gets a generic interface of two specific ones, one taking an array and
    one taking c_null_ptr.

Everything else (the order of the declarations, the names, the kinds, the
values of the constants) comes from the headers.  The generator stops,
naming the declaration, where a header uses a type it does not know.
"""
import json
import os
import re
import sys

sys.dont_write_bytecode = True  # nothing written beside the sources
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bind_api  # noqa: E402  (the headers' parser, beside this file)

# Non-const pointers to numbers that receive several values (outside the
# batch functions), by function: what the header says only in its prose.
ARRAY_OUTPUTS = {
    "sphstab_amplification": ("a",),
    "sphstab_eigenvalues": ("re", "im"),
    "sphstab_rs_k": ("r", "s_out"),
    "sphstab_amplification_k": ("a",),
    "sphstab_eigenvalues_k": ("re", "im"),
    "sphstab_stiffness_eigenvalues_k": ("re", "im"),
    "sphstab_max_growth_k": ("theta",),
    "sphstab_sim_get_state": ("xi", "v"),
    "sphstab_sim_get_density": ("rho",),
    "sphstab_sim_synchronous_velocity": ("v",),
    "sphstab_sim_momentum_k": ("p",),
    "sphstab_sim_sites": ("x",),
    "sphstab_sim_box": ("length",),
    "sphstab_sim_get_field": ("out",),
    "sphstab_sim_record": ("out",),
}

# Pointer parameters for which NULL is a request of its own, not "skip this
# output": function -> (parameter, the Fortran suffix of its array form, of
# its c_null_ptr form, what NULL asks for).
NULL_FORMS = {
    "sphstab_cell_eval": ("theta", "mode", "all", "every mode"),
    "sphstab_cell_cost": ("theta", "mode", "all", "every mode"),
    "sphstab_growth_rate_materials": ("K", "k", "scene_k", "the scene's K"),
}

NUMBERS = ("int", "unsigned", "double", "size_t", "long")


def fail(msg):
    raise SystemExit("bindgen: " + msg)


def headers_of(umbrella):
    """The umbrella header's #include "sphstab/..." files, in its order."""
    out, top = [], os.path.dirname(umbrella)
    with open(umbrella) as f:
        for line in f:
            m = re.match(r'\s*#\s*include\s+"(sphstab/\w+\.h)"', line)
            if m:
                out.append(os.path.join(top, m.group(1)))
    if not out:
        fail("%s includes no sphstab/*.h header" % umbrella)
    return out


def number(api, t):
    """The scalar type name of t's base (an enum is an int), or None."""
    if t["base"] in api["enum_types"]:
        return "int"
    return t["base"] if t["base"] in NUMBERS else None


def is_batch(f):
    return any(t["base"] == "size_t" and not t["stars"] and n and (n in ("count", "cap") or n.endswith("_stride"))
               for n, t in f["params"])


def passing(api, fname, pname, t):
    """How a parameter (or, with pname None, a return value) crosses: one of
    ("value", NUMBER), ("handle", TYPE), ("string",), ("buffer",) (a
    char * the function writes text into), ("strings",), ("address",), ("funptr", TYPE), ("one", BASE), ("array", BASE), ("void",);
    BASE is a number or "S:" and a struct's name."""
    f = api["funcs"][fname]
    where = "%s of %s" % (pname or "the result", fname)
    base, stars = t["base"], t["stars"]
    if base == "funptr":
        return ("funptr", t)
    if base == "void":
        if stars == 0 and pname is None:
            return ("void",)
        if stars == 1:
            return ("address",)
    if base in api["opaque"] and stars == 1:
        return ("handle", base)
    if base == "char" and stars == 1 and (t["const"] or pname is None):
        return ("string",)
    if base == "char" and stars == 1:
        return ("buffer",)
    if base == "char" and stars == 2:
        return ("strings",)
    num = number(api, t)
    target = num or ("S:" + base if base in api["structs"] else None)
    if target and stars == 0 and num:
        return ("value", num)
    if target and stars == 1 and pname is not None:
        if t["const"]:
            several = num is not None  # an input number by reference: several (one goes by value)
        else:
            several = num in ("double", None) and is_batch(f) or pname in ARRAY_OUTPUTS.get(fname, ())
        return ("array" if several else "one", target)
    fail("%s: a %s with %d stars is not a type the bindings know" % (where, base, stars))


# ---------------------------------------------------------------------------
# Python: the API as data.

def py_type(api, t):
    """The _api.json spelling of a member's or a callback's type."""
    if t["base"] == "funptr":
        ret, params = t["fn"]
        return "F:%s(%s)" % (py_type(api, ret), ",".join(py_type(api, p) for p in params))
    base, stars = t["base"], t["stars"]
    if base == "void":
        return "void" if stars == 0 else "void*" if stars == 1 else fail("void with %d stars" % stars)
    if base in api["opaque"] and stars == 1:
        return "H:" + base
    if base == "char" and stars in (1, 2):
        return "char" + "*" * stars
    name = number(api, t) or ("S:" + base if base in api["structs"] else None)
    if name is None or stars > 1:
        fail("the type %s%s has no ctypes spelling" % (base, "*" * stars))
    return name + "*" * stars


def py_param(api, fname, pname, t):
    """The _api.json spelling of a parameter's (or the result's) type."""
    kind, *what = passing(api, fname, pname, t)
    if kind == "funptr":
        return py_type(api, what[0])
    if kind in ("value", "handle", "one", "array"):
        return {"value": "", "handle": "H:", "one": "", "array": ""}[kind] + what[0] + \
            {"value": "", "handle": "", "one": "*", "array": "[]"}[kind]
    return {"string": "char*", "buffer": "char*", "strings": "char**", "address": "void*",
            "void": "void"}[kind]


def python_api(api, source):
    """The text of python/sphstab/_api.json: one entry a line."""
    about = ("generated by tools/bindgen.py from %s (make bindings); do not edit.  Types: int, unsigned, "
             "double, size_t, long (an enum is an int); T* one value, T[] several (a numpy array), "
             "char* a C string, char** a pointer to one, void* an address, H:NAME a handle, S:NAME a "
             "struct, F:RET(ARGS) a function pointer." % source)
    enums = [[e["name"], [[n, v] for n, v in e["members"]]] for e in api["enums"] if e["name"]]
    structs = [[name, [[m, py_type(api, t), n] for m, t, n in s["members"]]] for name, s in api["structs"].items()]
    funcs = [[name, py_param(api, name, None, f["ret"]), [[p, py_param(api, name, p, t)] for p, t in f["params"]]]
             for name, f in api["funcs"].items()]
    consts = [[name, c["value"]] for name, c in api["consts"].items()]
    parts = [("about", about), ("version", api["consts"].get("SPHSTAB_VERSION", {}).get("value")),
             ("headers", api["headers"]), ("handles", api["opaque"])]
    out = ["{"]
    for key, value in parts:
        out.append("  %s: %s," % (json.dumps(key), json.dumps(value)))
    for key, rows in (("constants", consts), ("enums", enums), ("structs", structs), ("functions", funcs)):
        out.append("  %s: [" % json.dumps(key))
        out += ["    %s," % json.dumps(r) for r in rows]
        out[-1] = out[-1].rstrip(",")
        out.append("  ],")
    out[-1] = "  ]"
    out.append("}")
    return "\n".join(out) + "\n"


# ---------------------------------------------------------------------------
# Fortran: the module's include file.

F_NUMBER = {"int": "integer(c_int)", "unsigned": "integer(c_int)", "double": "real(c_double)",
            "size_t": "integer(c_size_t)", "long": "integer(c_long)"}
WIDTH = 100  # fold a statement longer than this (Fortran's own limit is 132)


def f_name(name, where):
    if not re.match(r"[A-Za-z]\w*$", name) or len(name) > 63:
        fail("%s: '%s' is not a Fortran name (a letter first, at most 63 characters)" % (where, name))
    return name


def f_note(api, t):
    """A trailing comment for an integer(c_int) (or a pointer to one) that C declares otherwise."""
    if t["base"] == "unsigned":
        return "  ! C unsigned"
    return "  ! " + t["base"] if t["base"] in api["enum_types"] else ""


def f_member(api, struct, m, t, count):
    where = "member %s of %s" % (m, struct)
    if t["base"] == "funptr":
        spec = "type(c_funptr)"
    elif t["stars"]:
        spec = "type(c_ptr)"
    elif number(api, t):
        spec = F_NUMBER[number(api, t)]
    elif t["base"] in api["structs"]:
        spec = "type(%s)" % t["base"]
    else:
        fail("%s: type %s has no Fortran form" % (where, t["base"]))
    line = "    %s :: %s%s" % (spec, f_name(m, where), "(%d)" % count if count > 1 else "")
    return line + (f_note(api, t) if spec == "integer(c_int)" else "")


def f_literal(c, name):
    v, kind = c["value"], c["type"]
    if kind == "string":
        if '"' in v or "\n" in v:
            fail("the string constant %s holds a quote or a newline" % name)
        return "character(len=*), parameter :: %s = \"%s\"" % (name, v)
    if kind == "double":
        text = repr(v)
        if not re.match(r"-?\d+(\.\d*)?(e[-+]?\d+)?$", text):
            fail("the constant %s = %s has no Fortran literal" % (name, text))
        return "real(c_double), parameter :: %s = %s_c_double" % (name, text)
    if kind == "long":
        return "integer(c_long), parameter :: %s = %d_c_long" % (name, v)
    if v > 2 ** 31 - 1:
        fail("the %s constant %s = %d does not fit a Fortran integer(c_int)" % (kind, name, v))
    return "integer(c_int), parameter :: %s = %d" % (name, v)


def f_constant(name, c):
    """A parameter statement, with the C expression in a comment where it is not a plain number."""
    line = "  " + f_literal(c, name)
    expr = " ".join(c["expr"].split())
    if c["type"] == "string" or re.fullmatch(r"\d+(\.\d+)?", expr):
        return [line]
    note = "  ! C: %s%s" % (expr, " (unsigned)" if c["type"] == "unsigned" else "")
    return [line + note] if len(line + note) <= WIDTH else ["  ! %s = %s" % (name, expr), line]


def f_dummy(api, fname, pname, t, null=False):
    """The declaration of a dummy argument."""
    p = passing(api, fname, pname, t)
    intent = "intent(in)" if t["const"] else "intent(out)"
    name = f_name(pname, "parameter %s of %s" % (pname, fname))
    if null:
        return "type(c_ptr), value :: %s" % name
    kind = p[0]
    if kind == "value":
        return "%s, value :: %s%s" % (F_NUMBER[p[1]], name, f_note(api, t))
    if kind in ("handle", "address"):
        return "type(c_ptr), value :: %s" % name
    if kind == "funptr":
        return "type(c_funptr), value :: %s" % name
    if kind in ("string", "buffer"):
        return "character(kind=c_char), %s :: %s(*)" % ("intent(in)" if kind == "string" else "intent(out)", name)
    if kind == "strings":
        return "type(c_ptr), intent(out) :: %s" % name
    spec = F_NUMBER[p[1]] if not p[1].startswith("S:") else "type(%s)" % p[1][2:]
    note = f_note(api, t) if spec == "integer(c_int)" else ""
    return "%s, %s :: %s%s%s" % (spec, intent, name, "(*)" if kind == "array" else "", note)


def f_result(api, fname, t):
    p = passing(api, fname, None, t)
    if p[0] == "void":
        return None
    if p[0] == "value":
        return F_NUMBER[p[1]]
    if p[0] in ("handle", "string", "address"):
        return "type(c_ptr)"
    fail("the result of %s has no Fortran form" % fname)


def f_fold(head, indent):
    """A procedure statement, folded at ' bind(' (and between arguments) when long."""
    if len(indent + head) <= WIDTH:
        return [indent + head]
    first, _, bind = head.partition(" bind(")
    lines, cur = [], indent
    for piece in re.split(r"(?<=,) ", first):
        if len(cur) + len(piece) + 2 > WIDTH and cur.strip():
            lines.append(cur.rstrip() + " &")
            cur = indent + "    "
        cur += piece + " "
    lines.append(cur.rstrip() + " &")
    lines.append(indent + "    bind(" + bind)
    return lines


def f_interface(api, fname, null_form=None):
    """The interface body of fname; null_form = (suffix, nulled parameter or None)."""
    f = api["funcs"][fname]
    spec_name = fname if null_form is None else "%s_%s" % (fname, null_form[0])
    f_name(spec_name, fname)
    params = [p for p, _ in f["params"]]
    if any(p is None for p in params):
        fail("%s: every parameter needs a name for its Fortran interface" % fname)
    low = [p.lower() for p in params] + [spec_name.lower()]
    if len(set(low)) != len(low):
        fail("%s: parameter names that Fortran cannot tell apart (it ignores case): %s" % (fname, params))
    result = f_result(api, fname, f["ret"])
    what = "function" if result else "subroutine"
    out = f_fold('%s %s(%s) bind(C, name="%s")' % (what, spec_name, ", ".join(params), fname), "    ")
    out.append("      import")
    for p, t in f["params"]:
        out.append("      " + f_dummy(api, fname, p, t, null=null_form is not None and p == null_form[1]))
    if result:
        out.append("      %s :: %s" % (result, spec_name))
    out.append("    end " + what)
    return out


def fortran_api(api, source):
    """The text of fortran/sphstab_api.inc."""
    out = ["! sphstab_api.inc: generated by tools/bindgen.py from %s" % source,
           "! (make bindings); do not edit.",
           "!",
           "! The derived types, enumerators, parameters and bind(C) interfaces of",
           "! the public C API, in the headers' order, for the module of",
           "! fortran/sphstab.f90, which includes this file.  A pointer to several",
           "! values is an assumed-size array x(*), to one value a scalar; a const",
           "! pointer is intent(in), another intent(out).  Where NULL changes what a",
           "! call means, a generic interface holds the array form and the",
           "! c_null_ptr form (tools/bindgen.py says how it knows which is which)."]
    for header in api["headers"]:
        items = [it for it in api["items"] if it[2] == header and it[0] in ("const", "enum", "struct")]
        if items:
            out += ["", "  ! %s" % header]
        for kind, name, _ in items:
            if kind == "const":
                out += f_constant(name, api["consts"][name])
            elif kind == "enum":
                e = next(e for e in api["enums"] if e["name"] == name and e["header"] == header)
                out.append("  enum, bind(c)" + ("  ! " + name if name else ""))
                out += ["    enumerator :: %s = %d" % (n, v) for n, v in e["members"]]
                out.append("  end enum")
            else:
                out.append("  type, bind(c) :: %s" % f_name(name, "struct %s" % name))
                out += [f_member(api, name, m, t, n) for m, t, n in api["structs"][name]["members"]]
                out.append("  end type")
    out += ["", "  interface"]
    for header in api["headers"]:
        funcs = [it[1] for it in api["items"] if it[2] == header and it[0] == "func"]
        if funcs:
            out.append("    ! %s" % header)
        for fname in funcs:
            if fname not in NULL_FORMS:
                out += f_interface(api, fname)
                continue
            pname, with_array, with_null, means = NULL_FORMS[fname]
            if pname not in [p for p, _ in api["funcs"][fname]["params"]]:
                fail("NULL_FORMS names %s of %s, which the header does not declare" % (pname, fname))
            out += ["  end interface", "  interface %s" % fname,
                    "    ! %s: an array (_%s), or c_null_ptr for %s (_%s)." % (pname, with_array, means, with_null)]
            out += f_interface(api, fname, (with_array, None))
            out += f_interface(api, fname, (with_null, pname))
            out += ["  end interface", "  interface"]
    out.append("  end interface")
    text = "\n".join(out) + "\n"
    return text.replace("  interface\n  end interface\n", "")


def check_tables(api):
    """The tables name only what the headers declare."""
    for fname, params in ARRAY_OUTPUTS.items():
        f = api["funcs"].get(fname)
        if f is None:
            fail("ARRAY_OUTPUTS names %s, which no header declares" % fname)
        for p in params:
            t = dict(f["params"]).get(p)
            if t is None or t["const"] or t["stars"] != 1 or not number(api, t):
                fail("ARRAY_OUTPUTS names %s of %s, not a non-const pointer to numbers there" % (p, fname))
    for fname in NULL_FORMS:
        if fname not in api["funcs"]:
            fail("NULL_FORMS names %s, which no header declares" % fname)


FILES = {"python/sphstab/_api.json": python_api, "fortran/sphstab_api.inc": fortran_api}


def parts(rel, text):
    """The named parts of a generated file, each as its pieces (a struct's
    members, a function's result and parameters, a block's lines), to name
    a difference."""
    out = {}
    if rel.endswith(".json"):
        noun = {"constants": "constant", "enums": "enum", "structs": "struct", "functions": "function"}
        for key, value in json.loads(text).items():
            if key not in noun:
                out["the file's " + key] = [json.dumps(x) for x in (value if isinstance(value, list) else [value])]
                continue
            for entry in value:
                rest = [x for x in entry[1:] if not isinstance(x, list)]
                lists = [y for x in entry[1:] if isinstance(x, list) for y in x]
                out["%s %s" % (noun[key], entry[0])] = [json.dumps(x) for x in rest + lists]
        return out
    name = "the other lines"
    for line in text.split("\n"):
        s = " ".join(line.split())
        m = re.match(r"type, bind\(c\) :: (\w+)$|(?:function|subroutine) (\w+)\(|enumerator :: (\w+)|"
                     r".*, parameter :: (\w+)|interface (\w+)$", s)
        if m:
            kind = ["type", "interface", "enumerator", "parameter", "generic interface"][m.lastindex - 1]
            name = "%s %s" % (kind, m.group(m.lastindex))
        if s:
            out.setdefault(name, []).append(s)
        if re.match(r"end (type|function|subroutine)$|enumerator|.*parameter", s):
            name = "the other lines"
    return out


def differences(rel, committed, made):
    """What differs between the committed text of a generated file and the generator's, named."""
    a, b = parts(rel, committed), parts(rel, made)
    out = []
    for k in a:
        if k in b and a[k] != b[k]:
            what = ["+" + x for x in b[k] if x not in a[k]] + ["-" + x for x in a[k] if x not in b[k]]
            out.append("%s: changed%s" % (k, " (%s%s)" % (", ".join(what[:4]), ", ..." * (len(what) > 4))
                                               if what else " (order)"))
    out += ["%s: new in the headers" % k for k in b if k not in a]
    out += ["%s: gone from the headers" % k for k in a if k not in b]
    return out


def main(argv):
    """[--out DIR | --check FILE...] UMBRELLA: write the files under DIR, or
    compare the committed FILEs (paths as in FILES) with what the headers
    make, naming each difference (exit 1)."""
    out_dir, check, args = ".", [], argv[1:]
    while args[:1] in (["--out"], ["--check"]) and len(args) >= 2:
        if args[0] == "--out":
            out_dir = args[1]
        else:
            check.append(args[1])
        args = args[2:]
    if len(args) != 1:
        raise SystemExit(__doc__)
    umbrella = args[0]
    api = bind_api.parse_headers(headers_of(umbrella))
    check_tables(api)
    source = os.path.join("include", os.path.basename(umbrella))
    files = {rel: make(api, source) for rel, make in FILES.items()}
    if check:
        status = 0
        for rel in check:
            with open(rel) as f:
                committed = f.read()
            if committed != files[rel]:
                status = 1
                print("%s is not what tools/bindgen.py makes of %s (make bindings writes it): %s"
                      % (rel, umbrella, "; ".join(differences(rel, committed, files[rel])) or "its layout differs"))
        return status
    for rel, text in files.items():
        path = os.path.join(out_dir, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path + ".tmp", "w") as f:
            f.write(text)
        os.replace(path + ".tmp", path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
