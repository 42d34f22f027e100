#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Derives the Lua bindings' view of the C API from include/rsr.h, at build
time, so that nothing in bindings/lua copies the header by hand.

    gen-cdef.py rsr.h rsr_cdef.lua rsr-enums.h

rsr_cdef.lua (for rsr.lua, LuaJIT FFI) returns {cdef = <the declarations of
rsr.h, without comments and preprocessor lines>, enums = <every enum of
rsr.h, member by member>, macros = <every macro of rsr.h whose value is an
integer literal, such as RSR_MAX_AGENT_SIZE>}. rsr-enums.h (for rsr54.c, Lua 5.4) holds the same
enum members as name tables. Both bindings take their option, statistic,
algorithm and status names from these, so a value added to rsr.h reaches
them with no edit. Function-like macros (RSR_REQUEST_INIT) are left out:
they are for C callers, and the bindings fill such structs field by field.
A construct this script does not understand (an enum value that is not an
integer literal, a macro used in a declaration) stops the build instead
of producing a wrong binding.
"""
import re
import sys


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def declarations(text):
    """The header's C text: preprocessor lines dropped, and whatever sits
    inside an `#ifdef __cplusplus` block (the extern "C" guards) too."""
    text = text.replace("\\\n", " ")
    out, skipping = [], []  # skipping: one flag per open conditional
    macros = {}
    for line in text.splitlines():
        s = line.strip()
        if s.startswith("#"):
            directive = s[1:].split()
            word = directive[0] if directive else ""
            if word in ("if", "ifdef", "ifndef"):
                skipping.append("__cplusplus" in s and word != "ifndef")
            elif word == "endif":
                skipping.pop()
            elif word == "define" and not any(skipping) and len(directive) >= 2:
                # A function-like macro (RSR_REQUEST_INIT) is for C callers
                # only: the bindings fill such structs field by field. Its
                # name is kept so that a declaration using it still fails.
                name = directive[1].split("(")[0]
                macros[name] = None if "(" in directive[1] else " ".join(directive[2:])
            continue
        if not any(skipping):
            out.append(line)
    body = "\n".join(out)
    for name in macros:
        if re.search(r"\b%s\b" % re.escape(name), body):
            sys.exit("gen-cdef: macro %s is used in a declaration" % name)
    macros = {name: value for name, value in macros.items() if value is not None}
    body = re.sub(r"[ \t]+\n", "\n", body)
    body = re.sub(r"\n{3,}", "\n\n", body).strip() + "\n"
    return body, macros


def enums(body):
    """[(type name, [(member, value)])] in header order."""
    found = []
    for m in re.finditer(r"typedef\s+enum\s+(\w+)\s*\{(.*?)\}\s*(\w+)\s*;", body, re.S):
        members, value = [], -1
        for item in m.group(2).split(","):
            item = item.strip()
            if not item:
                continue
            name, _, expr = item.partition("=")
            name, expr = name.strip(), expr.strip()
            if expr:
                if not re.fullmatch(r"-?\d+", expr):
                    sys.exit("gen-cdef: %s = %s is not an integer literal" % (name, expr))
                value = int(expr)
            else:
                value += 1
            members.append((name, value))
        found.append((m.group(3), members))
    return found


def short_name(enum, member):
    """The name a binding uses: the member without its enum's prefix.
    Status names stay upper case (they name errors, e.name == "NO_PATH");
    the others are keys the user types (m:stat("free_cells"))."""
    prefix = enum.upper() + "_"
    if enum == "rsr_status":
        return re.sub(r"^RSR_(ERR_)?", "", member)
    if enum.endswith("_flag"):  # rsr_request_flag's bits are RSR_REQUEST_*
        prefix = enum[:-len("flag")].upper()
    if not member.startswith(prefix):
        sys.exit("gen-cdef: %s does not start with %s" % (member, prefix))
    return member[len(prefix):].lower()


def lua_file(body, found, macros):
    out = ["-- Generated from include/rsr.h by bindings/lua/gen-cdef.py: do not edit.",
           "return {", "  cdef = [==[", body.rstrip("\n"), "]==],",
           "  -- enums.<type> = {{c_name, binding_name, value}, ...}, in header order.",
           "  enums = {"]
    for enum, members in found:
        items = ", ".join('{"%s", "%s", %d}' % (n, short_name(enum, n), v) for n, v in members)
        out.append("    %s = {%s}," % (enum, items))
    out += ["  },", "  -- macros.<name> = value, for the integer-literal macros.", "  macros = {"]
    out += ["    %s = %s," % (n, v) for n, v in macros.items() if re.fullmatch(r"-?\d+", v)]
    out += ["  },", "}", ""]
    return "\n".join(out)


def c_file(found):
    out = ["/* Generated from include/rsr.h by bindings/lua/gen-cdef.py: do not edit. */",
           "#include <rsr.h>", "",
           "#if defined(__GNUC__)",
           "#define RSR_LUA_MAYBE_UNUSED __attribute__((unused))",
           "#else",
           "#define RSR_LUA_MAYBE_UNUSED",
           "#endif", "",
           "typedef struct rsr_lua_name { const char *name; int value; } rsr_lua_name;", ""]
    for enum, members in found:
        out.append("static const rsr_lua_name %s_names[] RSR_LUA_MAYBE_UNUSED = {" % enum)
        out += ['    {"%s", %s},' % (short_name(enum, n), n) for n, _ in members]
        out += ["    {NULL, 0},", "};", ""]
    return "\n".join(out)


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: gen-cdef.py rsr.h rsr_cdef.lua rsr-enums.h")
    with open(sys.argv[1]) as f:
        body, macros = declarations(strip_comments(f.read()))
    found = enums(body)
    if "]==]" in body:
        sys.exit("gen-cdef: the header contains ]==]")
    with open(sys.argv[2], "w") as f:
        f.write(lua_file(body, found, macros))
    with open(sys.argv[3], "w") as f:
        f.write(c_file(found))


if __name__ == "__main__":
    main()
