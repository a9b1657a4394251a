#!/usr/bin/env python3
"""Checks that the modules include each other one way only (doc/layout.md): a file of a module
may include its own module and those before it in ORDER; io only common; sim and evaluation any
core module, and evaluation also sim. Exits 1 on a violation, after listing them all.

  usage: scripts/check_module_imports.py [ROOT]
"""
import pathlib
import re
import sys

ORDER = ["common", "search", "features", "filters", "mapping", "exploration"]
CORE = ORDER + ["io"]
ALLOWED = {m: set(ORDER[: i + 1]) for i, m in enumerate(ORDER)}
ALLOWED["io"] = {"common", "io"}
ALLOWED["sim"] = set(CORE) | {"sim"}
ALLOWED["evaluation"] = set(CORE) | {"sim", "evaluation"}
INCLUDE = re.compile(r'#include\s+<pcl_frontier/(\w+)/')


def module_of(path, root):
    parts = path.relative_to(root).parts
    if parts[0] == "include" and len(parts) > 2:
        return parts[2]
    if parts[0] == "src" and len(parts) > 1:
        return parts[1]
    return None


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    bad = []
    for path in sorted(list((root / "include").rglob("*")) + list((root / "src").rglob("*"))):
        if path.suffix not in {".h", ".hpp", ".cpp"}:
            continue
        module = module_of(path, root)
        for number, line in enumerate(path.read_text().splitlines(), 1):
            m = INCLUDE.match(line.strip())
            if m and m.group(1) not in ALLOWED.get(module, set()):
                bad.append(f"{path.relative_to(root)}:{number}: {module} includes {m.group(1)}")
    for line in bad:
        print(line)
    print(f"check_module_imports: {len(bad)} includes against the module order")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
