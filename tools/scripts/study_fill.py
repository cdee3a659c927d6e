#!/usr/bin/env python3
"""Put the study's tables into docs/results.md (the last step of tools/scripts/study.sh tables).

    tools/scripts/study_fill.py DOC TABLE_DIR

Replaces the text between `<!-- table:NAME -->` and `<!-- /table -->` in DOC with the content of
TABLE_DIR/NAME.md, so that the tables in the document are the ones the study printed and never
edited by hand. A marker whose table file is missing is an error (one line, exit 2), and the
document is left unchanged. Only the standard library.
"""
import os
import re
import sys

MARK = re.compile(r"(<!-- table:([A-Za-z0-9_]+) -->\n)(.*?)(<!-- /table -->)", re.S)


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__.strip())
    doc, tables = argv[1], argv[2]
    try:
        text = open(doc).read()
    except OSError as e:
        print(f"study_fill: {doc}: {e.strerror}", file=sys.stderr)
        return 2
    missing = []

    def fill(m):
        path = os.path.join(tables, m.group(2) + ".md")
        try:
            body = open(path).read().strip() + "\n"
        except OSError:
            missing.append(path)
            return m.group(0)
        return m.group(1) + "\n" + body + "\n" + m.group(4)

    out, n = MARK.subn(fill, text)
    if missing:
        print(f"study_fill: {doc}: no table file {missing[0]} (run its study step first)", file=sys.stderr)
        return 2
    with open(doc + ".tmp", "w") as f:
        f.write(out)
    os.replace(doc + ".tmp", doc)
    print(f"study_fill: {doc}: {n} tables from {tables}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
