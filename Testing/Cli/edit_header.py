"""Writes a copy of a file with the first occurrence of a byte string replaced.

Usage: edit_header.py IN OUT OLD NEW

Makes damaged inputs for the CLI tests from files made by earlier tests (e.g. an XML
array header given NumberOfComponents="-1"); fails when OLD is not in IN.
"""

import sys


def main():
    source, target, old, new = sys.argv[1:5]
    data = open(source, "rb").read()
    if old.encode() not in data:
        print("edit_header.py: '%s' is not in %s" % (old, source))
        return 1
    open(target, "wb").write(data.replace(old.encode(), new.encode(), 1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
