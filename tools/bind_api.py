#!/usr/bin/python3
"""bind_api.py: the public C API as data, read from the headers; the listings that check the Python and Fortran bindings against it.

tools/bindgen.py writes the bindings from what parse_headers() reads here
(python/sphstab/_api.json, fortran/sphstab_api.inc); tests/test_python.sh
and tests/test_fortran.sh use the commands below to hold each binding
against the headers, so that a change of the header that a binding misses
fails a test instead of corrupting memory:

  c-layout HEADER...    a C program printing, for every public struct
                        (typedef struct { ... } NAME), its size and each
                        member's offset, size, kind (int, real, size, long,
                        ptr, funptr, struct) and element count, and the
                        value of every public constant (enumerators,
                        #defines)
  f-layout FILE.f90     the same program in Fortran for the bind(C) types,
                        enumerators and parameters of the module (its
                        include lines followed)
  c-sigs HEADER...      every public function: return and argument kinds
  f-sigs FILE.f90       the same for the module's bind(C) interfaces
  compare A B           layout or signature listings A (the C truth) and B
                        (a binding): exit 1, naming each difference, unless
                        they agree
  names LISTING...      the names a layout or signature listing holds, one
                        a line, sorted ("function NAME", "member STRUCT.NAME",
                        "constant NAME", "struct NAME"), to compare the
                        header's names with a binding's

Layout lines:   struct NAME SIZE
                field STRUCT MEMBER OFFSET SIZE KIND COUNT
                const NAME VALUE          (numbers compare numerically)
Signature line: func NAME RET ARG...

Kinds of a signature: I (int, unsigned or an enum, by value), D (double),
Z (size_t), L (long), V (void return), F (a function pointer), and a
pointer as the pointee's kind with '*' (D*, I*, Z*, L*, C* for char, V* for
void, S:name* for a struct, P for a char **), or H:name for an opaque
handle.  A binding that passes a bare address (ctypes c_void_p, Fortran
type(c_ptr), value) reports '*', which matches any pointer.

The parser knows the headers' style (one declaration per statement,
comments in /* */, C++ guards, #define constants that are literals or
integer expressions of other constants), not all of C, and stops naming
what it cannot read; test_fortran.sh checks that it sees a member added to
a struct, also one that fits in padding.
"""
import ast
import os
import re
import sys

# ---------------------------------------------------------------------------
# The headers.


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def split_args(s):
    """s split at the commas outside parentheses and brackets."""
    out, depth, cur = [], 0, ""
    for ch in s:
        if ch == "," and depth == 0:
            out.append(cur.strip())
            cur = ""
            continue
        depth += ch in "(["
        depth -= ch in ")]"
        cur += ch
    out.append(cur.strip())
    return out


def ctype(base, const=False, stars=0, fn=None):
    """A C type: base ("double", "unsigned", "sphstab_params", "funptr", ...),
    const (of the pointee, or of the value), pointer depth and, for a
    function pointer, fn = (return type, [parameter types])."""
    return {"base": base, "const": const, "stars": stars, "fn": fn}


C_WORDS = {"const", "int", "double", "unsigned", "long", "size_t", "char", "void", "short", "signed",
           "float", "struct", "enum"}


def parse_decl(decl, consts, named=True):
    """(name, type, count) of one declaration ('const double *theta',
    'double norm[3]', 'double (*f)(double q, void *data)', 'size_t'); name is
    None for an unnamed parameter, count 1 unless an array."""
    decl = " ".join(decl.split())
    m = re.match(r"(.*?)\(\s*\*\s*(\w*)\s*\)\s*\((.*)\)$", decl)
    if m:
        _, ret, _ = parse_decl(m.group(1), consts, named=False)
        params = [] if m.group(3).strip() in ("", "void") else split_args(m.group(3))
        return m.group(2) or None, ctype("funptr", fn=(ret, [parse_decl(p, consts)[1] for p in params])), 1
    count = 1
    m = re.match(r"(.*?)\[([^\]]+)\]$", decl)
    if m:
        decl, count = m.group(1).strip(), c_eval(m.group(2).strip(), consts)[0]
        if not isinstance(count, int) or count < 1:
            raise SystemExit("bind_api: array size '%s' is not a positive integer" % m.group(2))
    tokens = re.findall(r"\w+|\*|\S", decl)
    if any(t not in ("*",) and not re.match(r"\w+$", t) for t in tokens):
        raise SystemExit("bind_api: cannot parse declaration '%s'" % decl)
    const = "const" in tokens
    stars = tokens.count("*")
    words = [t for t in tokens if t not in ("const", "*")]
    if words[:2] == ["unsigned", "int"]:
        words = ["unsigned"] + words[2:]
    base, rest = words[0], words[1:]
    if base in ("unsigned", "signed", "long", "short") and rest and rest[0] in C_WORDS:
        raise SystemExit("bind_api: type '%s' in '%s' is not one the bindings know" % (" ".join(words), decl))
    if len(rest) > 1 or (rest and rest[0] in C_WORDS):
        raise SystemExit("bind_api: cannot parse declaration '%s'" % decl)
    return (rest[0] if rest else None), ctype(base, const, stars), count


def c_eval(expr, consts):
    """(value, type) of a constant of the headers: a string literal, or an
    integer or floating expression of literals (with U and L suffixes) and
    earlier constants; type is "string", "int", "unsigned", "long" or
    "double" (C's usual arithmetic conversions, as far as these go)."""
    expr = expr.strip()
    if re.fullmatch(r'"(?:[^"\\]|\\.)*"', expr):
        return ast.literal_eval(expr), "string"
    tok = re.compile(r"\s*(0[xX][0-9a-fA-F]+[uUlL]*|(?:\d+\.\d*|\.\d+)(?:[eE][-+]?\d+)?|\d+[eE][-+]?\d+"
                     r"|\d+[uUlL]*|[A-Za-z_]\w*|<<|>>|[-+*/%()|&^~])")
    pos, py, types = 0, [], []
    while pos < len(expr):
        m = tok.match(expr, pos)
        if not m:
            raise SystemExit("bind_api: cannot read the constant expression '%s'" % expr)
        t, pos = m.group(1), m.end()
        if re.match(r"[A-Za-z_]", t):
            if t not in consts or consts[t]["type"] == "string":
                raise SystemExit("bind_api: '%s' in '%s' is not a numeric constant of the headers" % (t, expr))
            py.append(repr(consts[t]["value"]))
            types.append(consts[t]["type"])
        elif re.match(r"[0-9.]", t):
            if re.match(r"0[xX]|\d+[uUlL]*$", t):
                digits = t.rstrip("uUlL")
                suffix = t[len(digits):].lower()
                value = int(digits, 0) if not re.match(r"0\d", digits) else int(digits, 8)
                types.append("unsigned" if "u" in suffix else "long" if "l" in suffix else "int")
                py.append(str(value))
            else:
                types.append("double")
                py.append(repr(float(t)))
        else:
            py.append("//" if t == "/" else t)
    kind = "double" if "double" in types else "long" if "long" in types else \
        "unsigned" if "unsigned" in types else "int"
    tree = ast.parse(" ".join(py), mode="eval")
    allowed = (ast.Expression, ast.BinOp, ast.UnaryOp, ast.Constant, ast.Add, ast.Sub, ast.Mult,
               ast.FloorDiv, ast.Mod, ast.LShift, ast.RShift, ast.BitOr, ast.BitAnd, ast.BitXor,
               ast.Invert, ast.USub, ast.UAdd)
    if not all(isinstance(n, allowed) for n in ast.walk(tree)):
        raise SystemExit("bind_api: cannot evaluate the constant expression '%s'" % expr)
    if kind == "double":
        py = ["/" if t == "//" else t for t in py]
        tree = ast.parse(" ".join(py), mode="eval")
    elif any(isinstance(n, (ast.FloorDiv, ast.Mod)) for n in ast.walk(tree)) and "-" in py:
        raise SystemExit("bind_api: C's division of negative integers in '%s' is not evaluated here" % expr)
    value = eval(compile(tree, "<header constant>", "eval"), {"__builtins__": {}})  # checked nodes only
    ranges = {"int": 31, "unsigned": 32, "long": 63}
    if kind != "double" and not (kind == "unsigned" and value >= 0 or kind != "unsigned") or \
            kind != "double" and not -(1 << ranges[kind]) <= value < (1 << ranges[kind]):
        raise SystemExit("bind_api: the constant '%s' = %d leaves its type %s" % (expr, value, kind))
    return (float(value) if kind == "double" else value), kind


def statements(text):
    """The top-level statements of a header, in order: ('define', NAME, VALUE)
    for each #define with a value, ('stmt', TEXT) for each declaration up to
    its ';' (braces kept)."""
    out, cur, depth = [], "", 0
    for line in text.split("\n"):
        s = line.strip()
        if depth == 0 and not cur.strip() and s.startswith("#"):
            m = re.match(r"#\s*define\s+(SPHSTAB_[A-Z0-9_]+)\s+(.+)$", s)
            if m:
                out.append(("define", m.group(1), m.group(2).strip()))
            continue
        for ch in line + "\n":
            if ch == ";" and depth == 0:
                out.append(("stmt", " ".join(cur.split())))
                cur = ""
                continue
            depth += ch == "{"
            depth -= ch == "}"
            cur += ch
    return out


def parse_headers(paths):
    """The public API of the headers, in their order: constants (#defines and
    enumerators, with value and type), enums, structs, opaque handles and
    functions, each with the header it comes from."""
    api = {"headers": [], "consts": {}, "enums": [], "enum_types": set(), "structs": {}, "opaque": [],
           "funcs": {}, "items": []}
    seen = set()
    for path in paths:
        if os.path.realpath(path) in seen:
            continue
        seen.add(os.path.realpath(path))
        header = os.path.basename(path)
        api["headers"].append(header)
        with open(path) as f:
            text = strip_comments(f.read()).replace("\\\n", " ")
        text = re.sub(r"#ifdef __cplusplus.*?#endif", " ", text, flags=re.S)  # the C++ guards
        for st in statements(text):
            if st[0] == "define":
                value, kind = c_eval(st[2], api["consts"])
                api["consts"][st[1]] = {"value": value, "type": kind, "expr": st[2], "header": header,
                                        "enum": None}
                api["items"].append(("const", st[1], header))
                continue
            parse_statement(api, st[1], header)
    return api


def parse_statement(api, s, header):
    m = re.match(r"typedef struct (\w+) (\w+)$", s)
    if m:
        api["opaque"].append(m.group(2))
        api["items"].append(("opaque", m.group(2), header))
        return
    m = re.match(r"typedef struct \{(.*)\} (\w+)$", s)
    if m:
        api["structs"][m.group(2)] = {"members": parse_members(m.group(1), api), "header": header}
        api["items"].append(("struct", m.group(2), header))
        return
    m = re.match(r"(?:typedef )?enum \{(.*)\} ?(\w*)$", s)
    if m:
        name, value, members = m.group(2) or None, -1, []
        for item in split_args(m.group(1)):
            if not item:
                continue
            n, _, expr = item.partition("=")
            n = n.strip()
            value = c_eval(expr, api["consts"])[0] if expr.strip() else value + 1
            members.append((n, value))
            api["consts"][n] = {"value": value, "type": "int", "expr": None, "header": header, "enum": name}
        api["enums"].append({"name": name, "members": members, "header": header})
        if name:
            api["enum_types"].add(name)
        api["items"].append(("enum", name, header))
        return
    m = re.match(r"(.*?)\b(sphstab_\w+) ?\((.*)\)$", s)
    if m and not s.startswith("typedef"):
        _, ret, _ = parse_decl(m.group(1), api["consts"], named=False)
        params = [] if m.group(3).strip() in ("", "void") else split_args(m.group(3))
        api["funcs"][m.group(2)] = {"ret": ret, "params": [parse_decl(p, api["consts"])[:2] for p in params],
                                    "header": header}
        api["items"].append(("func", m.group(2), header))


def parse_members(body, api):
    """[(name, type, count)] of a struct body."""
    members = []
    for decl in body.split(";"):
        decl = " ".join(decl.split())
        if not decl:
            continue
        if re.search(r"\(\s*\*", decl):
            members.append(parse_decl(decl, api["consts"]))
            continue
        m = re.match(r"((?:const )?(?:unsigned )?\w+(?: const)?) (.*)$", decl)
        if not m:
            raise SystemExit("bind_api: cannot parse member declaration '%s'" % decl)
        for d in split_args(m.group(2)):
            name, t, count = parse_decl(m.group(1) + " " + d, api["consts"])
            if name is None:
                raise SystemExit("bind_api: cannot parse declarator '%s' in '%s'" % (d, decl))
            members.append((name, t, count))
    return members


def member_kind(api, t):
    if t["base"] == "funptr":
        return "funptr"
    if t["stars"]:
        return "ptr"
    if t["base"] == "double":
        return "real"
    if t["base"] == "size_t":
        return "size"
    if t["base"] == "long":
        return "long"
    if t["base"] in ("int", "unsigned") or t["base"] in api["enum_types"]:
        return "int"
    if t["base"] in api["structs"]:
        return "struct"
    raise SystemExit("bind_api: member type '%s' has no kind" % t["base"])


def c_layout(api):
    """The C program that prints the layout listing."""
    out = ["/* generated by tools/bind_api.py c-layout */", "#include <stddef.h>",
           "#include <stdio.h>", "#include \"sphstab.h\"", "int main(void)", "{"]
    for name, s in sorted(api["structs"].items()):
        out.append('  printf("struct %s %%zu\\n", sizeof(%s));' % (name, name))
        for mname, t, count in s["members"]:
            out.append('  printf("field %s %s %%zu %%zu %s %d\\n", offsetof(%s, %s), sizeof(((%s *)0)->%s));'
                       % (name, mname, member_kind(api, t), count, name, mname, name, mname))
    for cname, c in api["consts"].items():
        if c["type"] == "string":
            out.append('  printf("const %s %%s\\n", %s);' % (cname, cname))
        elif c["type"] == "double":
            out.append('  printf("const %s %%.17g\\n", (double)(%s));' % (cname, cname))
        else:
            out.append('  printf("const %s %%ld\\n", (long)(%s));' % (cname, cname))
    out += ["  return 0;", "}"]
    return "\n".join(out) + "\n"


SIG_SCALARS = {"int": "I", "unsigned": "I", "double": "D", "size_t": "Z", "long": "L", "char": "C",
               "void": "V"}


def c_kind(api, t):
    """The signature kind of a C parameter or return type."""
    base, stars = t["base"], t["stars"]
    if base == "funptr":
        return "F"
    if base in api["enum_types"]:
        k = "I"
    elif base in SIG_SCALARS:
        k = SIG_SCALARS[base]
    elif base in api["opaque"]:
        if stars != 1:
            raise SystemExit("bind_api: handle type '%s' with %d stars" % (base, stars))
        return "H:" + base
    elif base in api["structs"]:
        k = "S:" + base
    else:
        raise SystemExit("bind_api: type '%s' has no kind" % base)
    if stars == 0:
        return k
    if stars == 1:
        return k + "*"
    if stars == 2 and k == "C":
        return "P"
    raise SystemExit("bind_api: type '%s' with %d stars has no kind" % (base, stars))


def c_sigs(api):
    lines = []
    for name, f in sorted(api["funcs"].items()):
        kinds = [c_kind(api, f["ret"])] + [c_kind(api, t) for _, t in f["params"]]
        lines.append("func %s %s" % (name, " ".join(kinds)))
    return "\n".join(l.rstrip() for l in lines) + "\n"


# ---------------------------------------------------------------------------
# The Fortran module, in its own style (fortran/sphstab.f90 and the
# sphstab_api.inc it includes): one component or dummy per line
# ('real(c_double) :: dx, h' is allowed), interfaces as
# 'function NAME(ARGS) bind(C, name="...")' with the result named after the
# function, or 'subroutine'.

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
    """The module's statements, comments dropped, continuations joined, the
    files of its include lines read in their place."""
    out, cur = [], ""
    with open(path) as f:
        for line in f:
            s = f_uncomment(line).strip()
            if not s:
                continue
            m = re.match(r"include\s+['\"]([^'\"]+)['\"]$", s, flags=re.I)
            if m and not cur:
                out += f_lines(os.path.join(os.path.dirname(path), m.group(1)))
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
    mod = {"types": {}, "consts": [], "strings": set(), "ifaces": []}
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
                if low.startswith("character"):
                    mod["strings"].add(mod["consts"][-1])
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
    out = ["! generated by tools/bind_api.py f-layout", "program layout",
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
            # (continued: a line of free form holds at most 132 characters)
            out.append("    transfer(c_loc(%s%%%s), base) - base, &" % (v, name))
            out.append("    c_sizeof(%s%%%s), '%s', %d" % (v, name, kind, count))
    for c in mod["consts"]:
        out.append("  call show_%s('%s', %s)" % ("s" if c in mod["strings"] else "n", c, c))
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


def read_listing(path):
    with open(path) as f:
        return [l.split() for l in f if l.strip()]


def compare(a_path, b_path):
    """Differences between listing A (the C truth) and B, as sentences."""
    a, b = read_listing(a_path), read_listing(b_path)
    errs = []
    if a and a[0][0] == "func":
        bf = {}
        for l in b:
            bf.setdefault(l[1], []).append(l[2:])
        for l in a:
            if l[1] not in bf:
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


def names(paths):
    """The names of layout and signature listings, sorted, as lines."""
    out = set()
    for path in paths:
        for l in read_listing(path):
            if l[0] == "func":
                out.add("function " + l[1])
            elif l[0] == "field":
                out.add("member %s.%s" % (l[1], l[2].lower()))
            elif l[0] == "const":
                out.add("constant " + l[1].upper())
            elif l[0] == "struct":
                out.add("struct " + l[1])
    return "".join(n + "\n" for n in sorted(out))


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
    elif cmd == "names":
        sys.stdout.write(names(args))
    else:
        raise SystemExit("bind_api: unknown command '%s'" % cmd)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
