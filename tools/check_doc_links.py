#!/usr/bin/env python3
"""Checks the relative links of the Markdown documentation: every [text](target) of README.md,
docs/*.md and proofs/*.md whose target is not a URL must name a file of the repository, and its
#anchor, if any, a heading of that file (anchors as GitHub makes them from a heading's text).

    python3 tools/check_doc_links.py        # prints each broken link; exit code 1 if there is one
"""
import os
import re
import sys
import unicodedata

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LINK = re.compile(r"\[(?:[^\]\[]|\[[^\]]*\])*\]\(([^()\s]+)\)")
FENCE = re.compile(r"^\s*(```|~~~)")


def prose(path, keep_code=False):
    """The file's lines outside fenced code blocks, inline code removed unless keep_code: (number, text)."""
    inside = False
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            if FENCE.match(line):
                inside = not inside
                continue
            if not inside:
                yield n, line if keep_code else re.sub(r"`[^`]*`", "", line)


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces as hyphens."""
    text = re.sub(r"`([^`]*)`", r"\1", heading.strip()).lower()
    kept = "".join(c for c in text if c in " -" or unicodedata.category(c)[0] in "LMN" or unicodedata.category(c) == "Pc")
    return kept.replace(" ", "-")


def anchors(path):
    seen, out = {}, set()
    for _, line in prose(path, keep_code=True):
        m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
        if not m:
            continue
        s = slug(m.group(1))
        k = seen.get(s, 0)
        seen[s] = k + 1
        out.add(s if k == 0 else f"{s}-{k}")
    return out


def files():
    yield os.path.join(ROOT, "README.md")
    for d in ("docs", "proofs"):
        for name in sorted(os.listdir(os.path.join(ROOT, d))):
            if name.endswith(".md"):
                yield os.path.join(ROOT, d, name)


def main():
    broken, count = [], 0
    for path in files():
        for n, line in prose(path):
            for target in LINK.findall(line):
                if re.match(r"^[a-z][a-z0-9+.-]*:", target):  # http:, https:, mailto:
                    continue
                count += 1
                file, _, anchor = target.partition("#")
                dest = os.path.normpath(os.path.join(os.path.dirname(path), file)) if file else path
                where = f"{os.path.relpath(path, ROOT)}:{n}: {target}"
                if not os.path.exists(dest):
                    broken.append(f"{where}: no such file")
                elif anchor and (not dest.endswith(".md") or anchor not in anchors(dest)):
                    broken.append(f"{where}: no heading #{anchor}")
    for b in broken:
        print(b)
    print(f"{count} relative links, {len(broken)} broken")
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())
