#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Every function of include/rsr.h has a binding in C#, Python and Lua.

    check-coverage.py [--header rsr.h] [--bindings DIR]   check, exit 1 on a gap
    check-coverage.py --self-test                         show that a gap is found

The functions are read from the header itself (and the headers beside it
that it includes): every `rsr_*` name declared at file scope (comments,
preprocessor lines and the extern "C" guards dropped; names inside a
struct, an inline body or a typedef are not functions of the library). So the check does not depend on the header's
order or grouping, and a function added to the header fails it until each
binding has it. A binding has a function when:

  csharp   bindings/csharp/Librsr.cs declares it with [DllImport] in
           Native, and some wrapper calls Native.<name>;
  python   bindings/python/librsr/_lib.py lists it in SIGNATURES (its
           ctypes prototype), and the package's code calls lib.<name>(...);
  luajit   bindings/lua/rsr.lua uses C.<name> (the FFI declarations are
           generated from the header, so only the use is checked);
  lua5.4   bindings/lua/rsr54.c calls <name>(...).

A binding that declares a function the header does not have (renamed or
removed), or declares one with another number of parameters (C# and
Python, whose declarations are written by hand), is a failure too.
Comments and strings never count as a use.
"""
import argparse
import ast
import io
import os
import re
import shutil
import sys
import tempfile
import tokenize

HERE = os.path.dirname(os.path.abspath(__file__))
NAME = r"rsr_[A-Za-z0-9_]+"


def strip_c(text):
    """C text without comments and string or character literals."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(" " + "\n" * text.count("\n", i, j))
            i = j
        elif text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def parameter_count(params):
    """Parameters in a C or C# parameter list (the text between its parentheses)."""
    params = re.sub(r"\[[^\]]*\]", " ", params).strip()  # C# attributes: [Out], [MarshalAs(...)]
    if params in ("", "void"):
        return 0
    depth, count = 0, 1
    for c in params:
        depth += c in "(<[" and 1 or (c in ")>]" and -1 or 0)
        count += c == "," and depth == 0
    return count


def parameters_after(text, at):
    """The text inside the parentheses that open at or after @at."""
    start = text.index("(", at)
    depth = 0
    for i in range(start, len(text)):
        depth += text[i] == "(" and 1 or (text[i] == ")" and -1 or 0)
        if depth == 0:
            return text[start + 1:i]
    raise SystemExit("check-coverage: unbalanced parentheses after %r" % text[at:at + 40])


def header_functions(text):
    """The rsr_* functions declared at file scope of a C header, sorted."""
    return sorted(header_signatures(text))


def header_signatures(text):
    """{name: number of parameters} of the rsr_* functions declared at file
    scope of a C header."""
    text = re.sub(r'extern\s+"C"\s*\{', " ", text)  # before strip_c empties the "C"
    text = strip_c(text).replace("\\\n", " ")
    text = "\n".join(line for line in text.splitlines() if not line.lstrip().startswith("#"))
    found, depth, statement = {}, 0, ""
    for token in re.finditer(r"(?P<fn>%s)(?=\s*\()|[{};]|[A-Za-z_]\w*|." % NAME, text, re.S):
        t = token.group(0)
        if t == "{":
            depth += 1
        elif t == "}":
            depth = max(depth - 1, 0)  # the guards' closing brace has no opening one
            if depth == 0 and not re.match(r"\s*(typedef|struct|enum|union)\b", statement):
                statement = ""  # the end of a function body
        elif t == ";" and depth == 0:
            statement = ""
        else:
            if depth == 0 and token.group("fn") and not re.match(r"\s*(typedef|static)\b", statement) \
                    and "(" not in statement:
                found[t] = parameter_count(parameters_after(text, token.end()))
            if depth == 0:
                statement += t if t.strip() else " "
    return found


def python_code(path):
    """Python source without comments and strings (docstrings included)."""
    with open(path, encoding="utf-8") as f:
        tokens = list(tokenize.generate_tokens(io.StringIO(f.read()).readline))
    return " ".join(t.string for t in tokens if t.type not in (tokenize.COMMENT, tokenize.STRING))


def python_signatures(path):
    """{name: number of argtypes} of the SIGNATURES table."""
    with open(path, encoding="utf-8") as f:
        tree = ast.parse(f.read(), path)
    for node in ast.walk(tree):
        if isinstance(node, ast.Assign) and any(getattr(t, "id", None) == "SIGNATURES" for t in node.targets):
            out = {}
            for k, v in zip(node.value.keys, node.value.values):
                argtypes = v.elts[1] if isinstance(v, ast.Tuple) and len(v.elts) == 2 else None
                out[k.value] = len(argtypes.elts) if isinstance(argtypes, ast.List) else None
            return out
    raise SystemExit("check-coverage: no SIGNATURES table in %s" % path)


def strip_lua(text):
    """Lua text without comments and string literals."""
    text = re.sub(r"--\[(=*)\[.*?\]\1\]", " ", text, flags=re.S)
    text = re.sub(r"\[(=*)\[.*?\]\1\]", '""', text, flags=re.S)
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("--", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def read_header(path, seen=None):
    """The header's text followed by that of every header it includes with
    quotes that lies beside it (so that a header split in parts is read
    whole; a generated one such as rsr-version.h is not there and holds
    no function)."""
    seen = set() if seen is None else seen
    seen.add(os.path.realpath(path))
    text = read(path)
    parts = [text]
    for name in re.findall(r'^\s*#\s*include\s*"([^"]+)"', text, re.M):
        inc = os.path.join(os.path.dirname(path), name)
        if os.path.isfile(inc) and os.path.realpath(inc) not in seen:
            parts.append(read_header(inc, seen))
    return "\n".join(parts)


def bindings(root):
    """[(name, file, scan)] for each binding; scan() returns (declared: {name:
    parameters} or None when not written by hand, used names, how a
    declaration and a use are named in a report)."""
    cs = os.path.join(root, "csharp", "Librsr.cs")
    py_lib = os.path.join(root, "python", "librsr", "_lib.py")
    py_pkg = os.path.join(root, "python", "librsr")
    lua = os.path.join(root, "lua", "rsr.lua")
    lua54 = os.path.join(root, "lua", "rsr54.c")

    def csharp():
        code = strip_c(read(cs))
        pattern = (r"\[DllImport\([^\]]*\)\]\s*(?:internal|public|private)?\s*static\s+extern\s+"
                   r"[\w.\[\]<>]+\s+(%s)\s*\(" % NAME)
        declarations = [(m.group(1), parameter_count(parameters_after(code, m.end() - 1)))
                        for m in re.finditer(pattern, code)]
        # Used: named once more than declared (Native.rsr_x(...), or rsr_x(...) inside Native).
        mentions = re.findall(r"\b(%s)\b" % NAME, code)
        names = [fn for fn, _ in declarations]
        used = {fn for fn in set(mentions) if mentions.count(fn) > names.count(fn)}
        return dict(declarations), used, "[DllImport] in Native", "call of Native.%s"

    def python():
        code = " ".join(python_code(os.path.join(py_pkg, f))
                        for f in sorted(os.listdir(py_pkg)) if f.endswith(".py") and f != "_lib.py")
        used = set(re.findall(r"\.\s*(%s)\s*\(" % NAME, code))
        return python_signatures(py_lib), used, "entry in SIGNATURES (_lib.py)", "call lib.%s(...)"

    def luajit():
        used = set(re.findall(r"(?:\bC|\blib\s*\(\s*\))\s*\.\s*(%s)\b" % NAME, strip_lua(read(lua))))
        return None, used, None, "use of C.%s"

    def lua_c():
        used = set(re.findall(r"\b(%s)\s*\(" % NAME, strip_c(read(lua54))))
        return None, used, None, "call %s(...)"

    return [("csharp", cs, csharp), ("python", py_lib, python), ("luajit", lua, luajit),
            ("lua5.4", lua54, lua_c)]


def check(header, root, out=sys.stdout):
    signatures = header_signatures(read_header(header))
    functions = sorted(signatures)
    if not functions:
        print("check-coverage: no rsr_* function found in %s" % header, file=out)
        return 1
    wanted, gaps = set(functions), []
    for name, path, scan in bindings(root):
        declared, used, declared_how, used_how = scan()
        problems = []
        for fn in functions:
            if declared is not None and fn not in declared:
                problems.append("%s: no %s" % (fn, declared_how))
            elif declared is not None and declared[fn] != signatures[fn]:
                problems.append("%s: %s parameters in its %s, %d in rsr.h"
                                % (fn, declared[fn], declared_how, signatures[fn]))
            elif fn not in used:
                problems.append("%s: no %s" % (fn, used_how % fn))
        for fn in sorted(set(declared or ()) - wanted):
            problems.append("%s: declared, but rsr.h has no such function" % fn)
        if problems:
            gaps.append((name, path, problems))
    print("rsr.h (%s) declares %d functions" % (header, len(functions)), file=out)
    for name, path, problems in gaps:
        print("FAIL %s (%s): %d missing or wrong:" % (name, os.path.relpath(path), len(problems)), file=out)
        for p in problems:
            print("    " + p, file=out)
    if not gaps:
        print("ok: every binding (csharp, python, luajit, lua5.4) has all %d" % len(functions), file=out)
    return 1 if gaps else 0


FAKE = ("\n/** Not a librsr function: the self-test's stand-in for a new one. */\n"
        "rsr_status\nrsr_selftest_added_function(const rsr_map *map,\n"
        "                             int32_t x);\n")


# Names that are not functions of the library: a function pointer type, a
# struct's members, an inline body's call, a macro.
DECOYS = """
typedef rsr_status (*rsr_selftest_callback)(void *user, int32_t x);
typedef struct rsr_selftest_query {
    size_t size;
    rsr_status (*progress)(void *user);
    int32_t rsr_selftest_member;
} rsr_selftest_query;
static inline int32_t rsr_selftest_inline(const rsr_map *m) { return rsr_selftest_call(m); }
#define RSR_SELFTEST_MACRO(x) rsr_selftest_macro(x)
/* rsr_selftest_comment(void); */
"""


def self_test(header, root):
    """The check passes on the header regrouped (its sections in reverse
    order, with types and an inline function that are no library
    functions), and fails naming the function for every binding once a
    declaration is added; the header's own text is never touched."""
    text = read(header)
    tmp = tempfile.mkdtemp(prefix="rsr-coverage-")
    try:
        here = os.path.dirname(os.path.abspath(header))
        for name in os.listdir(here):  # the headers it includes
            if name.endswith(".h") and name != os.path.basename(header):
                shutil.copy(os.path.join(here, name), tmp)
        parts = re.split(r"(?=/\*\*\s*\n\s*\*\s*@defgroup)", text)
        if len(parts) < 3 or "#ifdef __cplusplus" not in parts[-1]:
            print("self-test: rsr.h has no @defgroup sections to reorder")
            return 1
        head, sections = parts[0], parts[1:]
        tail_at = sections[-1].rfind("#ifdef __cplusplus")
        sections[-1], tail = sections[-1][:tail_at], sections[-1][tail_at:]
        regrouped = head + "".join(reversed(sections)) + DECOYS + tail
        if header_functions(regrouped) != header_functions(text):
            print("self-test: regrouping the header changed the functions found")
            return 1
        middle = regrouped.find("@defgroup", len(regrouped) // 2)
        middle = regrouped.rfind("/**", 0, middle)
        added = regrouped[:middle] + FAKE + regrouped[middle:]
        cases = [("regrouped", regrouped, 0), ("regrouped plus a function", added, 1)]
        for what, body, want in cases:
            path = os.path.join(tmp, "rsr.h")
            with open(path, "w", encoding="utf-8") as f:
                f.write(body)
            buf = io.StringIO()
            got = check(path, root, buf)
            report = buf.getvalue()
            print("--- %s: exit %d" % (what, got))
            print(report, end="")
            if got != want:
                print("self-test: expected exit %d" % want)
                return 1
            named = re.findall(r"^FAIL (\S+).*\n    rsr_selftest_added_function: ", report, re.M)
            if want and sorted(named) != ["csharp", "lua5.4", "luajit", "python"]:
                print("self-test: each of the 4 bindings should be named with the added function")
                return 1
        print("self-test ok: a regrouped header passes, an added function fails in every binding")
        return 0
    finally:
        shutil.rmtree(tmp)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--header", default=os.path.join(HERE, "..", "include", "rsr.h"))
    ap.add_argument("--bindings", default=HERE)
    ap.add_argument("--self-test", action="store_true")
    args = ap.parse_args()
    if args.self_test:
        return self_test(args.header, args.bindings)
    return check(args.header, args.bindings)


if __name__ == "__main__":
    sys.exit(main())
