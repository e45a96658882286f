#!/usr/bin/env python3
"""The installed library carries one prefix (issue 11): nothing it puts into a user's program
can collide with the user's own names.

Usage: check_prefix.py PREFIX            (an install: PREFIX/include/impact_docking, PREFIX/lib*)
       check_prefix.py --install BUILD   (installs BUILD's dev component into a temporary prefix)

Checks, naming every offender:
  1. every installed header is include/impact_docking/dock_*.h;
  2. every global symbol the installed static libraries define (nm -g --defined-only) starts
     with dock_, or Docking_ (the IDL's generated types keep their module's name);
  3. every name a header declares at file scope (macros, typedefs, struct and enum tags, enum
     constants, functions, variables) starts with dock_ or DOCK_: nm does not see the ones that
     collide at compile time (an enum constant, a macro);
  4. every header compiles on its own (cc -fsyntax-only), as the user includes it.
Exits 0 when all hold, 1 otherwise.
"""
import glob
import os
import re
import subprocess
import sys
import tempfile

SYMBOL_OK = re.compile(r"(dock_|Docking_)")
NAME_OK = re.compile(r"(dock_|DOCK_|__)")  # __: compiler attributes in the declarations


def fail_list(what, items):
    for i in items:
        print(f"FAIL: {what}: {i}")
    return bool(items)


def strip_c(text):
    """The code of a header: comments blanked, strings emptied, the C++ guard removed."""
    text = re.sub(r"/\*.*?\*/|//[^\n]*", lambda m: re.sub(r"[^\n]", " ", m.group(0)), text, flags=re.S)
    text = re.sub(r'"(\\.|[^"\\\n])*"', '""', text)
    return re.sub(r"^\s*#\s*ifdef\s+__cplusplus\b.*?^\s*#\s*endif[^\n]*", "", text, flags=re.M | re.S)


def declared(text):
    """Names a header declares at file scope (a C header of this project's plain style)."""
    code = strip_c(text)
    names = set(re.findall(r"^\s*#\s*define\s+(\w+)", code, flags=re.M))
    code = re.sub(r"^\s*#(?:[^\n]*\\\n)*[^\n]*", "", code, flags=re.M)
    toks = re.findall(r"[A-Za-z_]\w*|\S", code)
    depth, stmt = 0, []  # stmt: (token, depth) of one file-scope declaration
    for i, t in enumerate(toks):
        if t in ("struct", "enum", "union") and i + 2 < len(toks) and toks[i + 2] == "{":
            names.add(toks[i + 1])  # a tag defined here
        if t == "enum" and "{" in toks[i + 1:i + 3]:
            names |= enum_constants(toks, toks.index("{", i))
        if t in "})]":
            depth -= 1
        if depth == 0 and t == ";":
            names |= statement_name(stmt)
            stmt = []
            continue
        stmt.append((t, depth))
        if t in "{([":
            depth += 1
    return names


def statement_name(s):
    """The name a file-scope declaration introduces: the typedef name, the function, the variable."""
    top = [t for t, d in s if d == 0]
    idents = [t for t in top if re.fullmatch(r"[A-Za-z_]\w*", t)]
    if not idents or (len(top) == 2 and top[0] in ("struct", "enum", "union")):
        return set()  # struct cJSON; names someone else's type
    for k in range(len(s) - 2):  # (*name): a function pointer type or variable
        if s[k] == ("(", 0) and s[k + 1][0] == "*" and re.fullmatch(r"\w+", s[k + 2][0]):
            return {s[k + 2][0]}
    if "(" in top and idents[0] != "typedef":
        k = top.index("(")
        return {top[k - 1]} if k and re.fullmatch(r"\w+", top[k - 1]) else set()
    return set() if idents[-1] in ("struct", "enum", "union") else {idents[-1]}  # enum { ... };


def enum_constants(toks, i):
    names, depth, expect = set(), 0, True
    for t in toks[i:]:
        depth += t in "{(["
        depth -= t in "})]"
        if depth == 0:
            break
        if depth == 1 and t == ",":
            expect = True
        elif depth == 1 and t not in "{":
            if expect and re.fullmatch(r"[A-Za-z_]\w*", t):
                names.add(t)
            expect = False
    return names


def check(prefix):
    inc = os.path.join(prefix, "include", "impact_docking")
    headers = sorted(glob.glob(os.path.join(inc, "*")))
    libs = sorted(glob.glob(os.path.join(prefix, "lib*", "**", "*.a"), recursive=True))
    if not headers or not libs:
        print(f"FAIL: {prefix}: no headers in include/impact_docking/ or no static libraries in lib*/")
        return 1
    bad = fail_list("installed header not named dock_*.h",
                    [h for h in headers if not re.fullmatch(r"dock_\w+\.h", os.path.basename(h))])
    for lib in libs:
        nm = subprocess.run(["nm", "-g", "--defined-only", lib], capture_output=True, text=True)
        if nm.returncode != 0:
            bad |= fail_list("nm", [f"{lib}: {nm.stderr.strip()}"])
            continue
        syms = [ln.split()[2] for ln in nm.stdout.splitlines() if len(ln.split()) == 3]
        bad |= fail_list(f"global symbol without dock_/Docking_ in {os.path.basename(lib)}",
                         sorted(s for s in syms if not SYMBOL_OK.match(s)))
    for h in headers:
        with open(h, encoding="utf-8") as fh:
            names = declared(fh.read())
        bad |= fail_list(f"{os.path.basename(h)} declares a name without dock_/DOCK_",
                         sorted(n for n in names if not NAME_OK.match(n)))
        src = f"#include <impact_docking/{os.path.basename(h)}>\n"
        cc = subprocess.run(["cc", "-std=c11", "-Wall", "-Wextra", "-Werror", "-fsyntax-only", "-x", "c",
                             "-I", os.path.join(prefix, "include"), "-"], input=src, capture_output=True, text=True)
        bad |= fail_list("does not compile on its own", [f"{os.path.basename(h)}: {cc.stderr.strip()}"]
                         if cc.returncode else [])
    if bad:
        return 1
    print(f"ok: {len(headers)} headers dock_*.h, {len(libs)} libraries, every global symbol and declared name prefixed")
    return 0


def main(argv):
    if len(argv) == 1 and argv[0] != "--install":
        return check(argv[0])
    if len(argv) != 2 or argv[0] != "--install":
        print("usage: check_prefix.py PREFIX | --install BUILD_DIR", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory(prefix="dock-prefix.") as tmp:
        r = subprocess.run(["cmake", "--install", argv[1], "--component", "dev", "--prefix", tmp],
                           capture_output=True, text=True)
        if r.returncode != 0:
            print(f"FAIL: cmake --install {argv[1]} --component dev: {r.stderr.strip() or r.stdout.strip()}")
            return 1
        return check(tmp)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
