#!/usr/bin/env python3
"""Checks that docs/ARCHITECTURE.md's dependency table matches the CMake files.

For every project library (add_library(mmmsim_...)) the set of project libraries it links
(target_link_libraries, any scope) must equal the set the table's row names, and every library
must have a row. Prints the differences and exits 1 when there are any. Usage:
    scripts/check_architecture.py [SOURCE_DIR]
"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
skip = {"tests", "bench", "fuzz", "build"}


def cmake_files():
    for path in root.rglob("CMakeLists.txt"):
        rel = path.relative_to(root)
        if rel.parts[0] in skip or rel.parts[0].startswith("build"):
            continue
        yield path


def strip_comments(text):
    return "\n".join(line.split("#", 1)[0] for line in text.splitlines())


linked = {}
for path in cmake_files():
    text = strip_comments(path.read_text())
    for name in re.findall(r"add_library\(\s*(mmmsim_\w+)", text):
        linked.setdefault(name, set())
    for target, args in re.findall(r"target_link_libraries\(\s*(mmmsim_\w+)([^)]*)\)", text, re.S):
        linked.setdefault(target, set()).update(n for n in re.findall(r"\b(mmmsim_\w+)", args) if n != target)

doc = (root / "docs" / "ARCHITECTURE.md").read_text()
section = doc.split("## Dependencies", 1)
if len(section) < 2:
    sys.exit("docs/ARCHITECTURE.md has no '## Dependencies' section")
documented = {}
for line in section[1].splitlines():
    m = re.match(r"\|\s*`(mmmsim_\w+)`\s*\|([^|]*)\|", line)
    if m:
        documented[m.group(1)] = set(re.findall(r"mmmsim_\w+", m.group(2)))

problems = []
for target in sorted(set(linked) | set(documented)):
    if target not in documented:
        problems.append(f"{target}: in the CMake files, not in docs/ARCHITECTURE.md")
    elif target not in linked:
        problems.append(f"{target}: in docs/ARCHITECTURE.md, not built by any CMake file")
    elif linked[target] != documented[target]:
        extra = ", ".join(sorted(linked[target] - documented[target])) or "–"
        missing = ", ".join(sorted(documented[target] - linked[target])) or "–"
        problems.append(f"{target}: CMake links but the table omits: {extra}; the table names but CMake does not link: {missing}")
for p in problems:
    print("check_architecture:", p)
print(f"check_architecture: {len(linked)} libraries, {len(problems)} differences")
sys.exit(1 if problems else 0)
