#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the damaged-input corpus of this folder from good-tree.vtp (an ascii 9-node tree
fitted by `slim fit` to every 4th point of Data/torus.xyz, --tolerance 0.02 --max-depth 1)
and Data/torus.xyz. Run once; the files are committed. Each file is one damage that a
fuzzing run (or #16) found or that a user makes by mistake; EXPECTED lists what `slim`
must answer for it (Testing/Cli/damaged_corpus.py runs them).

    make_corpus.py
"""
import os
import re
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
TORUS = os.path.join(HERE, "..", "..", "..", "Data", "torus.xyz")


def write(name, data):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def tree_with(pattern, replacement):
    text = open(os.path.join(HERE, "good-tree.vtp")).read()
    changed, n = re.subn(pattern, replacement, text, count=1, flags=re.S)
    assert n == 1, pattern
    return changed


def array_values(name, values, float64=False):
    """good-tree.vtp with the ascii values of point array `name` replaced (and its type
    made Float64, as a tree written by another program may have it)."""
    text = tree_with(r'(Name="%s"[^>]*>)\s*[^<]*' % name, r"\g<1>\n" + values + "\n")
    if float64:
        text, n = re.subn(r'type="\w+"((?: \w+="[^"]*")* Name="%s")' % name, r'type="Float64"\1', text)
        assert n == 1, name
    return text


points = [line for line in open(TORUS) if line.strip() and not line.startswith("#")][::40]

# Trees (slim info).
write("tree-components-minus1.vtp",
      tree_with(r'Name="Radius"', 'Name="Radius" NumberOfComponents="-1"'))
write("tree-level-1e300.vtp", array_values("Level", " ".join(["1e300"] * 9), True))
write("tree-parent-1e300.vtp", array_values("Parent", "-1 " + " ".join(["1e300"] * 8), True))
write("tree-childcount-huge.vtp", array_values("ChildCount", "8 " + " ".join(["4e9"] * 8), True))
write("tree-radius-nan.vtp", array_values("Radius", " ".join(["nan"] * 9)))
write("tree-truncated.vtp", open(os.path.join(HERE, "good-tree.vtp")).read()[:3000])
write("tree-text.vtp", "this is a text file, not a tree\n")
write("tree-empty.slim2t", b"")
write("tree-garbage.slim2", b"\x00\x01\x02garbage" * 10)

# Points and meshes (slim fit).
write("points-far.xyz", "".join(points[:-1]) + "1e30 0 0 1 0 0\n")
write("points-three.xyz", "".join(points[:3]))
write("points-nan-normal.xyz", "".join(points[:-1]) + "0 0 0 nan 0 1\n")
write("points-letters.xyz", "".join(points[:5]) + "1 2 three 0 0 1\n")
write("mesh-bad-vertex.stl",
      "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 abc\n")
write("mesh-binary-truncated.stl",
      b"binary header".ljust(80, b" ") + struct.pack("<I", 12) + b"\x00" * 50 * 3)
write("mesh-ply-count.ply",
      "ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n0 0 0\n")
write("mesh-off-faces.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")
