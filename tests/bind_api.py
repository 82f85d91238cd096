#!/usr/bin/python3
"""bind_api.py: the public C API as data, read from the headers, to check the Python and Fortran bindings against it.

The bindings (python/sphstab, fortran/sphstab.f90) are written by hand; this
helper of tests/test_python.sh and tests/test_fortran.sh reads what they must
mirror from include/sphstab/*.h, so that a change of the header that the
bindings miss fails a test instead of corrupting memory:

  c-layout HEADER...    a C program printing, for every public struct
                        (typedef struct { ... } NAME), its size and each
                        member's offset, size, kind (int, real, size, long,
                        ptr, funptr) and element count, and the value of
                        every public constant (enumerators, #defines)
  f-layout FILE.f90     the same program in Fortran for the bind(C) types,
                        enumerators and parameters of the module
  c-sigs HEADER...      every public function: return and argument kinds
  f-sigs FILE.f90       the same for the module's bind(C) interfaces
  compare A B           layout or signature listings A (the C truth) and B
                        (a binding): exit 1, naming each difference, unless
                        they agree

Layout lines:   struct NAME SIZE
                field STRUCT MEMBER OFFSET SIZE KIND COUNT
                const NAME VALUE          (numbers compare numerically)
Signature line: func NAME RET ARG...

Kinds of a signature: I (int, unsigned or an enum, by value), D (double),
Z (size_t), L (long), V (void return), and a pointer as the pointee's kind
with '*' (D*, I*, Z*, L*, C* for char, S:name* for a struct, P for a char
**), or H:name for an opaque handle.  A binding that passes a bare address
(ctypes c_void_p, Fortran type(c_ptr), value) reports '*', which matches any
pointer.

The parser knows the headers' style (one declaration per statement,
comments in /* */, C++ guards), not all of C; test_fortran.sh checks that it
sees a member added to a struct, also one that fits in padding.
"""
import re
import sys

INT_TYPES = {"int", "unsigned", "unsigned int"}
OPAQUE = {"sphstab_kernel", "sphstab_scene", "sphstab_sim", "sphstab_map_plan"}
# Declarations the bindings do not mirror yet: the map plan of sphstab/map.h (its
# structs, constants and functions), which the Python binding and the Fortran module
# take up next (generated from the header).  c-layout and c-sigs parse them and give
# each member and argument its kind, as for every declaration, but leave them out
# of the listings, so that a binding is not asked for them and the counts the tests
# print are of what is bound.
PENDING = ("sphstab_map_", "SPHSTAB_MAP_")


def pending(name):
    return name.startswith(PENDING)


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def parse_headers(paths):
    """Structs, constants, enums and functions of the public headers."""
    api = {"structs": {}, "consts": [], "enums": set(), "funcs": {}, "typedef_structs": set()}
    for path in paths:
        with open(path) as f:
            text = f.read()
        text = strip_comments(text).replace("\\\n", " ")
        # Drop the C++ guards: '#ifdef __cplusplus ... #endif'.
        text = re.sub(r"#ifdef __cplusplus.*?#endif", " ", text, flags=re.S)
        body = []
        for line in text.split("\n"):
            s = line.strip()
            m = re.match(r"#\s*define\s+(SPHSTAB_[A-Z0-9_]+)\s+(.+)$", s)
            if m:
                api["consts"].append((m.group(1), m.group(2).strip()))
                continue
            if s.startswith("#"):
                continue
            body.append(line)
        text = "\n".join(body)
        for m in re.finditer(r"typedef\s+struct\s+(\w+)\s+(\w+)\s*;", text):
            api["typedef_structs"].add(m.group(2))
        for m in re.finditer(r"typedef\s+struct\s*\{(.*?)\}\s*(\w+)\s*;", text, flags=re.S):
            api["structs"][m.group(2)] = parse_members(m.group(1))
        for m in re.finditer(r"(typedef\s+)?enum\s*\{(.*?)\}\s*(\w*)\s*;", text, flags=re.S):
            if m.group(3):
                api["enums"].add(m.group(3))
            for item in m.group(2).split(","):
                name = item.split("=")[0].strip()
                if name:
                    api["consts"].append((name, None))
        # Functions: top-level statements with a parameter list.
        top = re.sub(r"typedef\s+(struct|enum)\s*\{.*?\}\s*\w+\s*;", " ", text, flags=re.S)
        top = re.sub(r"\benum\s*\{.*?\}\s*;", " ", top, flags=re.S)
        for stmt in top.split(";"):
            stmt = " ".join(stmt.split())
            m = re.match(r"(.*?)\b(sphstab_\w+)\s*\((.*)\)$", stmt)
            if not m or stmt.startswith("typedef"):
                continue
            args = [] if m.group(3).strip() in ("", "void") else split_args(m.group(3))
            api["funcs"][m.group(2)] = (m.group(1).strip(), [strip_name(a) for a in args])
    return api


def split_args(s):
    out, depth, cur = [], 0, ""
    for ch in s:
        if ch == "," and depth == 0:
            out.append(cur.strip())
            cur = ""
            continue
        depth += ch == "("
        depth -= ch == ")"
        cur += ch
    out.append(cur.strip())
    return out


def strip_name(arg):
    """The type of a parameter declaration ('const double *theta' -> 'const double *')."""
    arg = arg.strip()
    m = re.match(r"(.*?)\(\s*\*\s*\w*\s*\)\s*\((.*)\)$", arg)
    if m:
        return "funptr"
    m = re.match(r"(.*?[\s\*])(\w+)$", arg)
    if m and m.group(2) not in ("int", "double", "unsigned", "long", "size_t", "char"):
        return m.group(1).strip()
    return arg


def parse_members(body):
    """[(name, base type, pointer, count)] of a struct body."""
    members = []
    for decl in body.split(";"):
        decl = " ".join(decl.split())
        if not decl:
            continue
        m = re.match(r"(.*?)\(\s*\*\s*(\w+)\s*\)\s*\(.*\)$", decl)
        if m:
            members.append((m.group(2), "funptr", False, 1))
            continue
        m = re.match(r"((?:const\s+)?(?:unsigned\s+)?[\w]+)\s+(.*)$", decl)
        if not m:
            raise SystemExit("bind_api: cannot parse member declaration '%s'" % decl)
        base = m.group(1).replace("const ", "").strip()
        for d in m.group(2).split(","):
            d = d.strip()
            ptr = d.startswith("*")
            d = d.lstrip("* ")
            am = re.match(r"(\w+)\s*\[\s*(\d+)\s*\]$", d)
            if am:
                members.append((am.group(1), base, ptr, int(am.group(2))))
            elif re.match(r"\w+$", d):
                members.append((d, base, ptr, 1))
            else:
                raise SystemExit("bind_api: cannot parse declarator '%s' in '%s'" % (d, decl))
    return members


def member_kind(api, base, ptr):
    if base == "funptr":
        return "funptr"
    if ptr:
        return "ptr"
    if base in ("double",):
        return "real"
    if base == "size_t":
        return "size"
    if base == "long":
        return "long"
    if base in INT_TYPES or base in api["enums"]:
        return "int"
    raise SystemExit("bind_api: member type '%s' has no kind" % base)


def c_layout(api):
    """The C program that prints the layout listing."""
    out = ["/* generated by tests/bind_api.py c-layout */", "#include <stddef.h>",
           "#include <stdio.h>", "#include \"sphstab.h\"", "int main(void)", "{"]
    for name, members in sorted(api["structs"].items()):
        for mname, base, ptr, count in members:
            member_kind(api, base, ptr)  # every member has a kind, pending or not
        if pending(name):
            continue
        out.append('  printf("struct %s %%zu\\n", sizeof(%s));' % (name, name))
        for mname, base, ptr, count in members:
            kind = member_kind(api, base, ptr)
            out.append('  printf("field %s %s %%zu %%zu %s %d\\n", offsetof(%s, %s), sizeof(((%s *)0)->%s));'
                       % (name, mname, kind, count, name, mname, name, mname))
    for cname, value in api["consts"]:
        if pending(cname):
            continue
        if value is not None and value.startswith('"'):
            out.append('  printf("const %s %%s\\n", %s);' % (cname, cname))
        elif value is not None and "." in value:
            out.append('  printf("const %s %%.17g\\n", (double)(%s));' % (cname, cname))
        else:
            out.append('  printf("const %s %%ld\\n", (long)(%s));' % (cname, cname))
    out += ["  return 0;", "}"]
    return "\n".join(out) + "\n"


def c_kind(api, t):
    """The signature kind of a C parameter or return type."""
    t = " ".join(t.replace("const", " ").split())
    if t == "funptr":
        return "F"
    stars = t.count("*")
    base = t.replace("*", "").strip()
    scalar = {"int": "I", "unsigned": "I", "unsigned int": "I", "double": "D", "size_t": "Z",
              "long": "L", "char": "C", "void": "V"}
    if base in api["enums"]:
        k = "I"
    elif base in scalar:
        k = scalar[base]
    elif base in OPAQUE:
        if stars != 1:
            raise SystemExit("bind_api: handle type '%s'" % t)
        return "H:" + base
    elif base in api["structs"]:
        k = "S:" + base
    else:
        raise SystemExit("bind_api: type '%s' has no kind" % t)
    if stars == 0:
        return k
    if stars == 1:
        return k + "*"
    if stars == 2 and k == "C":
        return "P"
    raise SystemExit("bind_api: type '%s' has no kind" % t)


def c_sigs(api):
    lines = []
    for name, (ret, args) in sorted(api["funcs"].items()):
        line = "func %s %s %s" % (name, c_kind(api, ret), " ".join(c_kind(api, a) for a in args))
        if not pending(name):  # (its kinds computed all the same: the declaration must parse)
            lines.append(line)
    return "\n".join(l.rstrip() for l in lines) + "\n"


# ---------------------------------------------------------------------------
# The Fortran module, in its own style: fortran/sphstab.f90 declares one
# component or dummy per line ('real(c_double) :: dx, h' is allowed for
# components), interfaces as 'function NAME(ARGS) bind(C, name="...")' with
# the result named after the function, or 'subroutine'.

F_TYPES = [
    (r"real\(c_double\)", "real", "D"),
    (r"integer\(c_int\)", "int", "I"),
    (r"integer\(c_size_t\)", "size", "Z"),
    (r"integer\(c_long\)", "long", "L"),
    (r"type\(c_ptr\)", "ptr", "*"),
    (r"type\(c_funptr\)", "funptr", "F"),
    (r"character\(kind=c_char\)", "char", "C"),
]


def f_type(decl):
    for pat, kind, sig in F_TYPES:
        if re.match(pat, decl, flags=re.I):
            return kind, sig
    m = re.match(r"type\((\w+)\)", decl, flags=re.I)
    if m:
        return "struct", "S:" + m.group(1).lower()
    raise SystemExit("bind_api: Fortran declaration '%s' has no kind" % decl)


def f_uncomment(line):
    """line without its '!' comment (a '!' inside a string is kept)."""
    quote = None
    for i, ch in enumerate(line):
        if quote:
            quote = None if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch == "!":
            return line[:i]
    return line


def f_lines(path):
    """The module's statements, comments dropped, continuations joined."""
    out, cur = [], ""
    with open(path) as f:
        for line in f:
            s = f_uncomment(line).strip()
            if not s:
                continue
            if cur:
                s = s.lstrip("&").strip()
            if s.endswith("&"):
                cur += s[:-1] + " "
                continue
            out.append(cur + s)
            cur = ""
    return out


def parse_fortran(path):
    mod = {"types": {}, "consts": [], "ifaces": []}
    lines = f_lines(path)
    i = 0
    while i < len(lines):
        s = lines[i]
        low = s.lower()
        m = re.match(r"type\s*,\s*bind\(c\)\s*::\s*(\w+)$", low)
        if m:
            comps = []
            i += 1
            while not re.match(r"end\s*type", lines[i].lower()):
                decl, names = lines[i].split("::")
                kind, _ = f_type(decl.strip())
                for n in split_args(names):
                    am = re.match(r"(\w+)\s*\(\s*(\d+)\s*\)$", n.strip())
                    if am:
                        comps.append((am.group(1).lower(), kind, int(am.group(2))))
                    else:
                        comps.append((n.strip().lower(), kind, 1))
                i += 1
            mod["types"][m.group(1)] = comps
        elif low.startswith("enumerator"):
            for item in split_args(s.split("::", 1)[1]):
                mod["consts"].append(item.split("=")[0].strip())
        elif re.search(r"\bparameter\b", low) and "::" in s:
            for item in split_args(s.split("::", 1)[1]):
                mod["consts"].append(item.split("=")[0].strip())
        else:
            m = re.match(r"(function|subroutine)\s+(\w+)\s*\((.*?)\)\s*bind\(c,\s*name\s*=\s*\"(\w+)\"\)", low)
            if m:
                kind, fname, args, cname = m.groups()
                args = [a.strip() for a in args.split(",") if a.strip()]
                decls = {}
                i += 1
                while not re.match(r"end\s+(function|subroutine)", lines[i].lower()):
                    d = lines[i].lower()
                    if "::" in d:
                        spec, names = d.split("::")
                        for n in split_args(names):
                            n = n.strip()
                            decls[re.sub(r"\(.*\)", "", n).strip()] = (spec.strip(), "(" in n)
                    i += 1
                mod["ifaces"].append((fname, cname, kind, args, decls))
        i += 1
    return mod


def f_layout(mod):
    out = ["! generated by tests/bind_api.py f-layout", "program layout",
           "  use, intrinsic :: iso_c_binding", "  use sphstab", "  implicit none"]
    for t in sorted(mod["types"]):
        out.append("  type(%s), target :: v_%s" % (t, t))
    out.append("  integer(c_intptr_t) :: base")
    for t in sorted(mod["types"]):
        v = "v_" + t
        out.append("  base = transfer(c_loc(%s), base)" % v)
        out.append("  print '(a,1x,a,1x,i0)', 'struct', '%s', c_sizeof(%s)" % (t, v))
        for name, kind, count in mod["types"][t]:
            out.append("  print '(a,1x,a,1x,a,1x,i0,1x,i0,1x,a,1x,i0)', 'field', '%s', '%s', &" % (t, name))
            out.append("    transfer(c_loc(%s%%%s), base) - base, c_sizeof(%s%%%s), '%s', %d"
                       % (v, name, v, name, kind, count))
    for c in mod["consts"]:
        out.append("  call show_%s('%s', %s)" % ("s" if c == "SPHSTAB_VERSION" else "n", c, c))
    out += ["contains",
            "  subroutine show_n(name, x)",
            "    character(len=*), intent(in) :: name",
            "    class(*), intent(in) :: x",
            "    select type (x)",
            "    type is (integer(c_int))",
            "      print '(a,1x,a,1x,i0)', 'const', name, x",
            "    type is (integer(c_long))",
            "      print '(a,1x,a,1x,i0)', 'const', name, x",
            "    type is (real(c_double))",
            "      print '(a,1x,a,1x,es25.17)', 'const', name, x",
            "    end select",
            "  end subroutine",
            "  subroutine show_s(name, x)",
            "    character(len=*), intent(in) :: name, x",
            "    print '(a,1x,a,1x,a)', 'const', name, x",
            "  end subroutine",
            "end program layout"]
    return "\n".join(out) + "\n"


def f_sigs(mod):
    lines = []
    for fname, cname, kind, args, decls in sorted(mod["ifaces"], key=lambda x: (x[1], x[0])):
        if not cname.startswith("sphstab_"):
            continue  # a C library helper (strlen), not part of the API
        def sig(name, result=False):
            spec, array = decls[name]
            _, k = f_type(spec)
            by_value = re.search(r"\bvalue\b", spec) is not None
            if result:
                return "*" if k == "*" else k
            if k == "*":
                return "*" if by_value else "P"
            if by_value:
                return k
            return k + "*"
        ret = sig(fname, True) if kind == "function" else "V"
        lines.append("func %s %s %s" % (cname, ret, " ".join(sig(a) for a in args)))
    return "\n".join(l.rstrip() for l in lines) + "\n"


# ---------------------------------------------------------------------------

def kinds_match(c, b):
    if b == "*":
        return c.endswith("*") or c.startswith("H:") or c == "P"
    return c == b


def compare(a_path, b_path):
    """Differences between listing A (the C truth) and B, as sentences."""
    def read(path):
        with open(path) as f:
            return [l.split() for l in f if l.strip()]
    a, b = read(a_path), read(b_path)
    errs = []
    if a and a[0][0] == "func":
        bf = {}
        for l in b:
            bf.setdefault(l[1], []).append(l[2:])
        for l in a:
            if l[1] not in bf:
                if not pending(l[1]):
                    errs.append("function %s has no binding" % l[1])
                continue
            for sig in bf.pop(l[1]):
                want = l[2:]
                if len(sig) != len(want) or not all(kinds_match(x, y) for x, y in zip(want, sig)):
                    errs.append("function %s: C (ret, args) %s, binding %s" % (l[1], " ".join(want), " ".join(sig)))
        for name in bf:
            errs.append("binding %s names no public C function" % name)
        return errs
    def keyed(lines):
        d = {}
        for l in lines:
            key = (l[0], l[1]) if l[0] != "field" else (l[0], l[1], l[2].lower())
            if l[0] == "const":
                key = ("const", l[1].upper())
            d[key] = l
        return d
    da, db = keyed(a), keyed(b)
    for key, la in da.items():
        lb = db.get(key)
        if lb is None:
            if not pending(key[1]):
                errs.append("%s is missing from the binding" % " ".join(key))
        elif key[0] == "const":
            try:
                same = float(la[2]) == float(lb[2])
            except ValueError:
                same = la[2] == lb[2]
            if not same:
                errs.append("%s: C %s, binding %s" % (key[1], la[2], lb[2]))
        elif la[2:] != lb[2:] and key[0] == "struct":
            errs.append("sizeof(%s): C %s, binding %s" % (key[1], la[2], lb[2]))
        elif key[0] == "field" and la[3:] != lb[3:]:
            errs.append("%s.%s (offset size kind count): C %s, binding %s"
                        % (key[1], key[2], " ".join(la[3:]), " ".join(lb[3:])))
    for key in db:
        if key not in da:
            errs.append("%s is in the binding but not in the C headers" % " ".join(key))
    # The order of members must agree too (offsets already imply it).
    return errs


def main(argv):
    if len(argv) < 2:
        raise SystemExit(__doc__)
    cmd, args = argv[1], argv[2:]
    if cmd == "c-layout":
        sys.stdout.write(c_layout(parse_headers(args)))
    elif cmd == "c-sigs":
        sys.stdout.write(c_sigs(parse_headers(args)))
    elif cmd == "f-layout":
        sys.stdout.write(f_layout(parse_fortran(args[0])))
    elif cmd == "f-sigs":
        sys.stdout.write(f_sigs(parse_fortran(args[0])))
    elif cmd == "compare":
        errs = compare(args[0], args[1])
        for e in errs:
            print(e)
        return 1 if errs else 0
    else:
        raise SystemExit("bind_api: unknown command '%s'" % cmd)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
