#!/usr/bin/env python3
"""Size limits of the code (docs/architecture.md, "Limits"): no function over 100 lines, no source
file over 700 lines.

    check-sizes.py [--root DIR] [--baseline FILE] [--write-baseline] [PATH ...]

Scans the product folders (solver, driver, io, meshing, cli, gui) of the repository, or the given
paths. A function is a brace block opened at namespace or class scope whose header has a
parameter list; its length runs from the header's first line to the closing brace. Offenders
listed in the baseline (scripts/size-baseline.txt: "function PATH NAME LINES" or
"file PATH LINES") may stay until they are split, but must not grow; anything else over a limit
fails. Exit 0: within the limits; 1: a violation (each printed as PATH:LINE: ...); 2: bad use.
"""
import argparse
import os
import re
import sys

FUNCTION_LIMIT = 100
FILE_LIMIT = 700
FOLDERS = ("solver", "driver", "io", "meshing", "keyword", "cli", "gui")
SUFFIXES = (".cpp", ".hpp", ".h", ".cc")


def strip_code(text):
    """The text with comments, string and character literals blanked (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == 'R' and text.startswith('R"', i):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = ")" + m.group(1) + '"'
            j = text.find(end, i + m.end())
            j = n if j < 0 else j + len(end)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + " " * (j - i - 2) + c if j - i >= 2 else c)
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


SCOPE_RE = re.compile(r"\b(namespace|class|struct|union|enum)\b|extern\s+\"")


def functions(text):
    """(name, first line, length in lines) of every function defined in `text`."""
    code = strip_code(text)
    code = re.sub(r"^[ \t]*#.*$", lambda m: " " * len(m.group(0)), code, flags=re.M)
    found = []
    stack = []  # per open brace: "scope" (namespace/class) or "body"
    header_start = 0  # index where the current header at scope level began
    line_of = [0] * (len(code) + 1)
    ln = 1
    for i, ch in enumerate(code):
        line_of[i] = ln
        if ch == "\n":
            ln += 1
    line_of[len(code)] = ln
    body_open = None
    for i, ch in enumerate(code):
        in_scope = all(k == "scope" for k in stack)
        if ch == "{":
            if in_scope:
                header = code[header_start:i]
                flat = " ".join(header.split())
                paren = flat.find("(")
                if SCOPE_RE.search(flat[: paren if paren >= 0 else len(flat)]) and not re.search(
                        r"\)\s*(const|noexcept|override|final|mutable|\s)*$", flat):
                    stack.append("scope")
                    header_start = i + 1
                elif paren >= 0 and not flat.rstrip().endswith("="):
                    m = re.search(r"(~?[A-Za-z_][A-Za-z_0-9]*(::~?[A-Za-z_][A-Za-z_0-9]*)*)\s*\(",
                                  flat)
                    name = m.group(1) if m else "?"
                    first = header_start + (len(header) - len(header.lstrip()))
                    body_open = (name, line_of[first], len(stack))
                    stack.append("body")
                else:
                    stack.append("body-init")
            else:
                stack.append("block")
        elif ch == "}":
            if stack:
                kind = stack.pop()
                if kind == "body" and body_open and body_open[2] == len(stack):
                    name, first, _ = body_open
                    found.append((name, first, line_of[i] - first + 1))
                    body_open = None
            if all(k == "scope" for k in stack):
                header_start = i + 1
        elif ch == ";" and in_scope:
            header_start = i + 1
    return found


def scan(paths):
    files = []
    for p in paths:
        if os.path.isfile(p):
            files.append(p)
            continue
        for d, _, names in os.walk(p):
            files.extend(os.path.join(d, f) for f in names if f.endswith(SUFFIXES))
    return sorted(files)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("paths", nargs="*")
    ap.add_argument("--root", default=os.path.join(os.path.dirname(__file__), ".."))
    ap.add_argument("--baseline")
    ap.add_argument("--write-baseline", action="store_true")
    a = ap.parse_args()
    root = os.path.abspath(a.root)
    paths = a.paths or [os.path.join(root, f) for f in FOLDERS if os.path.isdir(os.path.join(root, f))]
    baseline_file = a.baseline or os.path.join(root, "scripts", "size-baseline.txt")
    allowed = {}
    if os.path.isfile(baseline_file) and not a.write_baseline:
        for raw in open(baseline_file, encoding="utf-8"):
            parts = raw.split("#")[0].split()
            if not parts:
                continue
            if parts[0] == "function" and len(parts) == 4:
                allowed[("function", parts[1], parts[2])] = int(parts[3])
            elif parts[0] == "file" and len(parts) == 3:
                allowed[("file", parts[1], "")] = int(parts[2])
            else:
                print(f"{baseline_file}: bad line: {raw.strip()}", file=sys.stderr)
                return 2
    over, bad = [], []
    for f in scan(paths):
        rel = os.path.relpath(f, root)
        text = open(f, encoding="utf-8", errors="replace").read()
        n = text.count("\n") + (0 if text.endswith("\n") or not text else 1)
        if n > FILE_LIMIT:
            over.append(("file", rel, "", n, 1))
        for name, first, length in functions(text):
            if length > FUNCTION_LIMIT:
                over.append(("function", rel, name, length, first))
    if a.write_baseline:
        with open(baseline_file, "w", encoding="utf-8") as out:
            out.write("# Known offenders of scripts/check-sizes.py (split them; never add or grow).\n")
            for kind, rel, name, n, _ in over:
                out.write(f"function {rel} {name} {n}\n" if kind == "function" else f"file {rel} {n}\n")
        print(f"wrote {len(over)} entries to {baseline_file}")
        return 0
    for kind, rel, name, n, first in over:
        limit = FUNCTION_LIMIT if kind == "function" else FILE_LIMIT
        key = (kind, rel, name)
        what = f"function {name}" if kind == "function" else "file"
        if key not in allowed:
            bad.append(f"{rel}:{first}: {what} has {n} lines (limit {limit})")
        elif n > allowed[key]:
            bad.append(f"{rel}:{first}: {what} grew to {n} lines (baseline {allowed[key]}, "
                       f"limit {limit})")
    for line in bad:
        print(line)
    known = sum(1 for o in over if (o[0], o[1], o[2]) in allowed)
    print(f"check-sizes: {len(bad)} violation(s); {known} known offender(s) in the baseline")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
