#!/usr/bin/python3
"""Every relative link and image of the user documentation must point to something that exists.

Checks README.md, docs/*.md and examples/*/README.md under the repository root given: Markdown
links [text](target) and images ![alt](target), reference definitions [name]: target, and HTML
href="..." / src="..." attributes, outside fenced code blocks and code spans. A target with a URL
scheme (https:, mailto:) is not followed. A relative target must resolve to a file or directory
inside the repository (a leading / is the repository root, as on GitHub); a #fragment pointing
into a Markdown page (or into the page itself) must name one of its headings by GitHub's anchor
rule (lower case, punctuation dropped, spaces to hyphens, -1, -2 ... for repeats).

usage: docs_links.py REPOSITORY_ROOT
Exit code 0 when every link resolves, 1 otherwise (each broken link listed as file:line).
"""
import glob
import os
import re
import sys

FENCE = re.compile(r"^\s{0,3}(`{3,}|~{3,})")
CODE_SPAN = re.compile(r"(`+)(.+?)\1")
INLINE = re.compile(r"!?\[(?:[^\[\]\\]|\\.|\[[^\]]*\])*\]\(\s*(<[^>]*>|[^\s()]*(?:\([^\s()]*\)[^\s()]*)*)"
                    r"(?:\s+(?:\"[^\"]*\"|'[^']*'|\([^)]*\)))?\s*\)")
REFERENCE = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*(<[^>]*>|\S+)")
HTML = re.compile(r"""\b(?:href|src)\s*=\s*["']([^"']*)["']""", re.IGNORECASE)
HTML_ANCHOR = re.compile(r"""<a\s[^>]*\b(?:name|id)\s*=\s*["']([^"']+)["']""", re.IGNORECASE)
HEADING = re.compile(r"^\s{0,3}(#{1,6})\s+(.*?)(?:\s+#+)?\s*$")
SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")


def prose_lines(path, blank_code_spans=True):
    """(line number, text) of the lines outside fenced code blocks, code spans blanked if asked."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    fence = None
    for number, line in enumerate(lines, start=1):
        m = FENCE.match(line)
        if fence:
            if m and m.group(1)[0] == fence[0] and len(m.group(1)) >= len(fence):
                fence = None
            continue
        if m:
            fence = m.group(1)
            continue
        yield number, CODE_SPAN.sub(lambda s: " " * len(s.group(0)), line) if blank_code_spans else line


def slug(heading):
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link's text stays
    text = re.sub(r"<[^>]+>", "", text).replace("`", "").replace("*", "")
    text = text.strip().lower()
    text = "".join(c for c in text if c.isalnum() or c in " -_")
    return text.replace(" ", "-")


_anchors = {}


def anchors(path):
    if path not in _anchors:
        found, seen = set(), {}
        for _, line in prose_lines(path, blank_code_spans=False):
            m = HEADING.match(line)
            if m:
                base = slug(m.group(2))
                n = seen.get(base, 0)
                seen[base] = n + 1
                found.add(base if n == 0 else f"{base}-{n}")
            found.update(a.lower() for a in HTML_ANCHOR.findall(line))
        _anchors[path] = found
    return _anchors[path]


def targets(line):
    for m in INLINE.finditer(line):
        yield m.group(1)
    m = REFERENCE.match(line)
    if m:
        yield m.group(1)
    yield from HTML.findall(line)


def check(root, page):
    problems, count = [], 0
    here = os.path.dirname(page)
    for number, line in prose_lines(page):
        for target in targets(line):
            target = target.strip("<>").strip()
            if not target or SCHEME.match(target) or target.startswith("//"):
                continue
            count += 1
            where = f"{os.path.relpath(page, root)}:{number}: {target}"
            path, _, fragment = target.partition("#")
            path = path.split("?", 1)[0]
            if path:
                base = root if path.startswith("/") else here
                resolved = os.path.normpath(os.path.join(base, path.lstrip("/")))
            else:
                resolved = page
            if os.path.commonpath([resolved, root]) != root:
                problems.append(f"{where}: points outside the repository")
                continue
            if not os.path.exists(resolved):
                problems.append(f"{where}: no such file ({os.path.relpath(resolved, root)})")
                continue
            if fragment and resolved.endswith(".md") and os.path.isfile(resolved):
                if fragment.lower() not in anchors(resolved):
                    problems.append(f"{where}: no heading '#{fragment}' in {os.path.relpath(resolved, root)}")
    return problems, count


def main(argv):
    if len(argv) != 2:
        sys.exit(__doc__)
    root = os.path.realpath(argv[1])
    pages = [os.path.join(root, "README.md")]
    pages += sorted(glob.glob(os.path.join(root, "docs", "*.md")))
    pages += sorted(glob.glob(os.path.join(root, "examples", "*", "README.md")))
    pages = [p for p in pages if os.path.isfile(p)]
    if not pages:
        print(f"no Markdown pages under {root}")
        return 1
    problems, total = [], 0
    for page in pages:
        p, n = check(root, page)
        problems += p
        total += n
    for p in problems:
        print(p)
    print(f"{len(pages)} pages, {total} relative links and images, {len(problems)} broken")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
