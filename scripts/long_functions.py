#!/usr/bin/env python3
"""List the functions longer than a limit (default 80 lines, signature to closing brace).

    python3 scripts/long_functions.py [--limit N] [PATH ...]   (default PATH: app)

A heuristic for clang-formatted code, no parser: a function body opens on a line at indent
0 or 2 (namespace scope or a class member) that ends with '{' and is not a namespace, class,
struct, enum or an initialiser ('= {'), and closes at the next '}' at the same indent. Data
tables (initialisers) are therefore not counted. Prints "file:line: N lines: signature",
longest first; exits 1 when one is found, so CI could use it.
"""
import argparse
import pathlib
import re
import sys

NOT_FUNCTIONS = re.compile(r"^(namespace|class|struct|enum|union|extern|if|for|while|switch|else|do|try|catch|return|template\s*<.*>\s*(class|struct))\b")


def signature_start(lines, open_line, indent):
    """First line of the signature that ends on lines[open_line]."""
    start = open_line
    while start > 0:
        prev = lines[start - 1]
        text = prev.strip()
        if (not text or text.startswith(("//", "#")) or text.endswith((";", "}", "{"))
                or len(prev) - len(prev.lstrip()) < indent):
            break
        start -= 1
    return start


def long_functions(path, limit):
    lines = path.read_text(errors="replace").split("\n")
    found = []
    for i, line in enumerate(lines):
        code = re.sub(r"//.*$", "", line).rstrip()
        indent = len(line) - len(line.lstrip())
        if indent not in (0, 2) or not code.endswith("{") or line.lstrip().startswith("}"):
            continue
        text = code.strip()
        if NOT_FUNCTIONS.match(text) or "=" in text.split("(")[0] or text.endswith("= {"):
            continue
        start = signature_start(lines, i, indent)
        if "(" not in " ".join(lines[start:i + 1]):
            continue
        end = i
        while end + 1 < len(lines) and not (
                lines[end + 1].startswith(" " * indent + "}")
                and len(lines[end + 1]) - len(lines[end + 1].lstrip()) == indent):
            end += 1
        length = end + 2 - start
        if length > limit:
            found.append((length, f"{path}:{start + 1}", lines[start].strip()))
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--limit", type=int, default=80)
    parser.add_argument("paths", nargs="*", default=["app"])
    args = parser.parse_args()
    found = []
    for root in map(pathlib.Path, args.paths):
        files = [root] if root.is_file() else sorted(
            p for p in root.rglob("*") if p.suffix in (".cpp", ".h"))
        for f in files:
            found += long_functions(f, args.limit)
    for length, where, signature in sorted(set(found), reverse=True):
        print(f"{where}: {length} lines: {signature}")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
