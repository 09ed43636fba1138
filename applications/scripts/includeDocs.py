#!/usr/bin/python3
"""Copy generated pages of doc/ into the pages that include them.

    applications/scripts/includeDocs.py [--check] [PAGE.md ...]

A page (default: doc/validation.md) includes a generated page between

    <!-- include doc/speed/dilute.md -->
    ...
    <!-- end include -->

This script replaces what lies between the two lines with the generated
page as it is now: its title line dropped, its relative links and images
rewritten to point from the including page, its headings one level
down. With --check it changes
nothing and exits 1 when a block differs from its page (what the
documentation check of the test suite runs).
"""

import os
import re
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
BEGIN = re.compile(r"^<!-- include (\S+) -->\s*$")
END = "<!-- end include -->"
LINK = re.compile(r"(!?\[[^\]]*\]\()([^)\s]+)(\))")


def rebase(text, source_dir, target_dir):
    """Relative links of a page in source_dir, as seen from target_dir."""
    def fix(m):
        url = m.group(2)
        if re.match(r"^[a-z]+:|^#|^/", url):
            return m.group(0)
        path, _, anchor = url.partition("#")
        new = os.path.relpath(os.path.normpath(os.path.join(source_dir, path)), target_dir)
        return m.group(1) + new + ("#" + anchor if anchor else "") + m.group(3)
    return LINK.sub(fix, text)


def body(included, including):
    """The text a block holds: the generated page without its title."""
    with open(os.path.join(ROOT, included)) as f:
        lines = f.read().rstrip("\n").split("\n")
    while lines and (lines[0].startswith("# ") or not lines[0].strip()):
        lines.pop(0)
    # its sections become subsections of the including page's section
    lines = ["#" + l if re.match(r"^#{1,5} ", l) else l for l in lines]
    text = "\n".join(lines)
    return rebase(text, os.path.dirname(os.path.join(ROOT, included)),
                  os.path.dirname(os.path.join(ROOT, including)))


def refresh(page):
    """The page with every block refreshed, and the list of stale blocks."""
    with open(os.path.join(ROOT, page)) as f:
        lines = f.read().split("\n")
    out, stale, i = [], [], 0
    while i < len(lines):
        m = BEGIN.match(lines[i])
        out.append(lines[i])
        i += 1
        if not m:
            continue
        j = i
        while j < len(lines) and lines[j].strip() != END:
            j += 1
        if j == len(lines):
            sys.exit("%s: '%s' has no '%s'" % (page, lines[i - 1], END))
        if not os.path.isfile(os.path.join(ROOT, m.group(1))):
            sys.exit("%s: included page %s does not exist" % (page, m.group(1)))
        new = body(m.group(1), page).split("\n")
        if lines[i:j] != new:
            stale.append(m.group(1))
        out += new
        out.append(END)
        i = j + 1
    return "\n".join(out), stale


def main():
    args = sys.argv[1:]
    check = "--check" in args
    pages = [a for a in args if a != "--check"] or ["doc/validation.md"]
    bad = False
    for page in pages:
        text, stale = refresh(page)
        if check:
            for s in stale:
                print("%s: the block of %s differs from the page (run "
                      "applications/scripts/includeDocs.py)" % (page, s))
                bad = True
        else:
            with open(os.path.join(ROOT, page), "w") as f:
                f.write(text)
            print("%s: %d block(s) refreshed" % (page, len(stale)))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
