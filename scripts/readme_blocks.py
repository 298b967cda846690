#!/usr/bin/env python3
"""Prints the shell commands of a Markdown file's ```sh blocks, one per line, as a test runs them.

A block may open with a comment `# test: --option value ...`: each option named there replaces
that option's value in every command of the block (or is added), so that a README example runs
with small counts. Lines that run `make` are left out: they are the two commands that CI itself
runs. `--out DIR` is pointed into the folder given as the second argument.

Usage: scripts/readme_blocks.py README.md OUT_DIR
"""
import re
import shlex
import sys


def blocks(path):
    block, inside = [], False
    for line in open(path, encoding='utf-8'):
        if line.startswith('```'):
            if inside:
                yield block
            inside, block = line.strip() == '```sh', []
        elif inside:
            block.append(line.rstrip('\n'))


def apply(words, overrides):
    out = list(words)
    for key, value in overrides.items():
        if key in out:
            i = out.index(key)
            if value is None:
                continue
            out[i + 1] = value
        else:
            out += [key] + ([value] if value is not None else [])
    return out


def main():
    path, out_dir = sys.argv[1], sys.argv[2]
    n = 0
    for block in blocks(path):
        overrides = {}
        for line in block:
            m = re.match(r'\s*#\s*test:\s*(.*)', line)
            if m:
                words = shlex.split(m.group(1))
                i = 0
                while i < len(words):
                    value = words[i + 1] if i + 1 < len(words) and not words[i + 1].startswith('--') else None
                    overrides[words[i]] = value
                    i += 2 if value is not None else 1
        for line in block:
            line = line.split(' #')[0].strip() if not line.lstrip().startswith('#') else ''
            if not line or line.startswith('make '):
                continue
            words = apply(shlex.split(line), overrides)
            n += 1
            if '--out' in words:
                words[words.index('--out') + 1] = f'{out_dir}/block-{n}'
            print(shlex.join(words))


if __name__ == '__main__':
    main()
