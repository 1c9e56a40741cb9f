"""Writes N points of the unit sphere with outward normals as an .xyz file, or as a VTK XML
PolyData file with a 'Normals' point array when OUT ends in .vtp (points, not a tree).

Usage: make_points.py OUT COUNT [FAR]

The points lie on a Fibonacci spiral (deterministic). With FAR, point 0's x coordinate is
set to FAR (e.g. 1e38): one damaged coordinate, for the CLI tests of `slim fit`.
"""

import math
import sys


def main():
    out, count = sys.argv[1], int(sys.argv[2])
    far = float(sys.argv[3]) if len(sys.argv) > 3 else None
    golden = math.pi * (3.0 - math.sqrt(5.0))
    rows = []
    for i in range(count):
        z = 1.0 - 2.0 * (i + 0.5) / count
        r = math.sqrt(max(0.0, 1.0 - z * z))
        x, y = r * math.cos(golden * i), r * math.sin(golden * i)
        px = far if (far is not None and i == 0) else x
        rows.append(((px, y, z), (x, y, z)))
    with open(out, "w") as f:
        if out.endswith(".vtp"):
            f.write('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1">\n'
                    '<PolyData><Piece NumberOfPoints="%d">\n<PointData>\n'
                    '<DataArray type="Float64" Name="Normals" NumberOfComponents="3" '
                    'format="ascii">\n' % count)
            f.write("".join("%.9g %.9g %.9g\n" % n for _, n in rows))
            f.write('</DataArray>\n</PointData>\n<Points>\n<DataArray type="Float64" '
                    'NumberOfComponents="3" format="ascii">\n')
            f.write("".join("%.9g %.9g %.9g\n" % p for p, _ in rows))
            f.write("</DataArray>\n</Points>\n</Piece></PolyData>\n</VTKFile>\n")
            return 0
        f.write("# x y z nx ny nz: unit sphere, %d points (Testing/Cli/make_points.py)\n" % count)
        for p, n in rows:
            f.write("%.9g %.9g %.9g %.9g %.9g %.9g\n" % (p + n))
    return 0


if __name__ == "__main__":
    sys.exit(main())
