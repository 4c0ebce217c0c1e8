#!/usr/bin/env python3
"""Lists the longest functions of C++ and GLSL files: tools/function_lengths.py [--max N] PATH...

A function is a brace block opened at namespace or class level by a line that looks like a definition
(a name followed by a parameter list); its length counts the lines from its header to its closing brace.
With --max N the script exits 1 when any function is longer than N lines (the project keeps app/ and
core/ under 80)."""
import re
import sys
from pathlib import Path

HEADER = re.compile(r"[A-Za-z_][\w:<>,~\s\*&]*\([^;]*\)\s*(const)?\s*(noexcept)?\s*(->\s*[\w:<>]+)?\s*\{\s*$")
SKIP = re.compile(r"^\s*(if|for|while|switch|else|do|return|namespace|struct|class|enum|union)\b")


def functions(path):
    lines = path.read_text(errors="replace").splitlines()
    depth, scopes, out = 0, [], []  # scopes: (depth at open, is_function, start line, header)
    pending = ""
    for i, line in enumerate(lines):
        code = re.sub(r"//.*", "", line)
        in_function = any(f for _, f, _, _ in scopes)
        joined = (pending + " " + code.strip()).strip() if pending else code.strip()
        for ch in code:
            if ch == "{":
                is_fn = not in_function and bool(HEADER.search(joined)) and not SKIP.match(joined)
                scopes.append((depth, is_fn, i, joined))
                in_function = in_function or is_fn
                depth += 1
            elif ch == "}":
                depth -= 1
                if scopes:
                    _, is_fn, start, header = scopes.pop()
                    if is_fn:
                        out.append((i - start + 1, start + 1, header[:90]))
        pending = joined if code.strip() and not code.strip().endswith((";", "{", "}")) else ""
    return out


def main():
    args = sys.argv[1:]
    limit = None
    if args[:1] == ["--max"]:
        limit, args = int(args[1]), args[2:]
    found = []
    for a in args:
        p = Path(a)
        files = [p] if p.is_file() else [f for f in p.rglob("*") if f.suffix in (".cpp", ".h", ".glsl", ".frag", ".vert")]
        for f in files:
            for n, line, header in functions(f):
                found.append((n, f"{f}:{line}", header))
    found.sort(reverse=True)
    for n, where, header in found[: 3 if limit is not None else 15]:
        print(f"{n:5d}  {where}  {header}")
    if limit is not None and found and found[0][0] > limit:
        print(f"error: functions: the longest is {found[0][0]} lines (limit {limit})")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
