#!/usr/bin/python3
"""bindgen.py: the bindings' mirror of the C API, written from the headers (make bindings).

Usage: tools/bindgen.py [--out DIR | --check FILE...] include/sphstab.h

From the umbrella header and the headers it includes (read as data by
tools/bind_api.py) it writes, under DIR (default: the current directory):

  python/sphstab/_api.json   the structs (members, types, array lengths),
                             constants and enumerators (values), enums and
                             functions (return and parameter types, each
                             pointer said to point to one value or several)
                             that python/sphstab/_lib.py turns into ctypes
                             structures and prototypes when it is imported

It is committed (so that neither make install nor a Python user needs this
program); tests/test_python.sh runs the generator with --check, which
fails, naming each struct, function or constant that differs and how,
while the committed file is not what it makes of the headers.

What a declaration does not say, and the binding needs, is whether a
pointer to numbers points to one value (a ctypes POINTER) or to several (a
numpy array).  The rule, the only hand-written knowledge of the C API here:
a const pointer to numbers is several (one input value is passed by value);
a non-const pointer to doubles or structs is one value unless its function
is a batch (it has a size_t parameter named count or cap, or ending in
_stride) or the table ARRAY_OUTPUTS names it; other pointers are one value.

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
    ("value", NUMBER), ("handle", TYPE), ("string",), ("strings",),
    ("address",), ("funptr", TYPE), ("one", BASE), ("array", BASE), ("void",);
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
    if base == "char" and stars == 2:
        return ("strings",)
    num = number(api, t)
    target = num or ("S:" + base if base in api["structs"] else None)
    if target and stars == 0 and num:
        return ("value", num)
    if target and stars == 1 and pname is not None:
        several = (t["const"] and num or (num == "double" or not num) and not t["const"] and is_batch(f)
                   or pname in ARRAY_OUTPUTS.get(fname, ()))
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
    p = passing(api, fname, pname, t)
    spell = {"value": lambda: p[1], "handle": lambda: "H:" + p[1], "string": lambda: "char*",
             "strings": lambda: "char**", "address": lambda: "void*", "void": lambda: "void",
             "funptr": lambda: py_type(api, p[1]), "one": lambda: p[1] + "*", "array": lambda: p[1] + "[]"}
    return spell[p[0]]()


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
    parts = [("about", about), ("version", api["consts"]["SPHSTAB_VERSION"]["value"]),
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


FILES = {"python/sphstab/_api.json": python_api}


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
