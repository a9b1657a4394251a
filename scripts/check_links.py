#!/usr/bin/env python3
"""Checks that every relative link and image in README.md and doc/**/*.md names a file inside
the repository, and that every #anchor names a heading of its page. Exits 1 on the first kind
of failure, after listing them all.

  usage: scripts/check_links.py [ROOT]
"""
import pathlib
import re
import sys

LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def slugs(page):
    """The anchors of a markdown page's headings, as GitHub forms them."""
    out = set()
    for line in page.read_text().splitlines():
        m = re.match(r"#+\s+(.*)", line)
        if m:
            out.add(re.sub(r"[^\w\- ]", "", m.group(1).strip().lower()).replace(" ", "-"))
    return out


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    pages = [root / "README.md"] + sorted((root / "doc").rglob("*.md"))
    bad = []
    for page in pages:
        text = re.sub(r"```.*?```", "", page.read_text(), flags=re.S)
        for m in LINK.finditer(text):
            target = m.group(1)
            if re.match(r"[a-z]+:", target):
                continue
            path, _, anchor = target.partition("#")
            full = (page.parent / path).resolve() if path else page
            where = f"{page.relative_to(root)}: {target}"
            if root not in full.parents and full != root:
                bad.append(f"{where} leaves the repository")
            elif not full.exists():
                bad.append(f"{where} names no file")
            elif anchor and full.suffix == ".md" and anchor not in slugs(full):
                bad.append(f"{where} names no heading")
    for line in bad:
        print(line)
    print(f"check_links: {len(pages)} pages, {len(bad)} broken links")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
