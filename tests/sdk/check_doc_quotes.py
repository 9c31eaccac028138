#!/usr/bin/env python3
"""Keeps a tutorial true to the files it quotes.

A fenced code block right after `<!-- quote: PATH -->` (PATH relative to the repository root)
must appear verbatim in PATH; a line that is only `// ...` or `# ...` stands for omitted lines,
so each run between such lines must appear, in order.
usage: check_doc_quotes.py REPO_ROOT DOC.md
"""
import re
import sys
from pathlib import Path


def chunks(block):
    out, cur = [], []
    for line in block:
        if line.strip() in ("// ...", "# ..."):
            if cur:
                out.append(cur)
            cur = []
        else:
            cur.append(line)
    if cur:
        out.append(cur)
    return out


def main():
    root, doc = Path(sys.argv[1]), Path(sys.argv[2])
    lines = doc.read_text().splitlines()
    quotes, errors = 0, []
    i = 0
    while i < len(lines):
        m = re.match(r"<!-- quote: (\S+) -->", lines[i].strip())
        if not m:
            i += 1
            continue
        where = f"{doc}:{i + 1}"
        path = root / m.group(1)
        i += 1
        if i >= len(lines) or not lines[i].startswith("```"):
            errors.append(f"{where}: a quote marker must be followed by a fenced block")
            continue
        start = i + 1
        end = start
        while end < len(lines) and not lines[end].startswith("```"):
            end += 1
        i = end + 1
        quotes += 1
        if not path.is_file():
            errors.append(f"{where}: quoted file {m.group(1)} does not exist")
            continue
        text = path.read_text().splitlines()
        pos = 0
        for chunk in chunks(lines[start:end]):
            found = next((k for k in range(pos, len(text) - len(chunk) + 1) if text[k:k + len(chunk)] == chunk), None)
            if found is None:
                errors.append(f"{where}: not in {m.group(1)} (in this order): {chunk[0]!r}...")
                break
            pos = found + len(chunk)
    if quotes == 0:
        errors.append(f"{doc}: no quotes found; the tutorial must quote the example it teaches")
    for e in errors:
        print(e)
    print(f"{quotes} quotes checked, {len(errors)} problems")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
