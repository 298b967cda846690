#!/usr/bin/env python3
"""Checks the links of Markdown files: every relative link names a file that exists, and every
#anchor (in the same file or another checked one) names a heading of that file, as GitHub makes
anchors from headings (lower case, punctuation but '-' and '_' dropped, spaces to '-').
Links inside fenced code blocks and inline code are not links and are skipped.

Usage: scripts/check_docs.py FILE.md [...]   (prints one line per broken link; exit 1 if any)
"""
import os
import re
import sys

LINK = re.compile(r'!?\[[^\]]*\]\(([^)\s]+)\)')


def slug(heading):
    return re.sub(r'[^\w\- ]', '', heading.strip().lower()).replace(' ', '-')


def prose_lines(path, keep_code=False):
    """(line number, text) of the lines outside fenced code, inline code removed unless keep_code."""
    fenced = False
    with open(path, encoding='utf-8') as f:
        for number, line in enumerate(f, 1):
            if line.lstrip().startswith('```'):
                fenced = not fenced
                continue
            if not fenced:
                yield number, line if keep_code else re.sub(r'`[^`]*`', '', line)


def anchors(path):
    found = set()
    for _, line in prose_lines(path, keep_code=True):  # a heading's code is part of its anchor
        m = re.match(r'^#+ (.*)', line)
        if m:
            found.add(slug(m.group(1)))
    return found


def broken_links(path, cache):
    for number, line in prose_lines(path):
        for target in LINK.findall(line):
            if re.match(r'^[a-z]+:', target):  # http:, https:, mailto:
                continue
            file_part, _, anchor = target.partition('#')
            resolved = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
            if not os.path.exists(resolved):
                yield f'{path}:{number}: link to a missing file: {target}'
            elif anchor and resolved.endswith('.md'):
                if resolved not in cache:
                    cache[resolved] = anchors(resolved)
                if anchor not in cache[resolved]:
                    yield f'{path}:{number}: no heading for anchor: {target}'


def main(paths):
    if not paths:
        print('usage: check_docs.py FILE.md [...]', file=sys.stderr)
        return 2
    cache, problems = {}, 0
    for path in paths:
        if not os.path.isfile(path):
            print(f'error: no such file: {path}', file=sys.stderr)
            return 2
        for problem in broken_links(path, cache):
            print(problem)
            problems += 1
    print(f'{len(paths)} files, {problems} broken links', file=sys.stderr)
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
