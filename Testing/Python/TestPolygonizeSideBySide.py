"""Examples/Python/polygonize_side_by_side.py end to end: it writes the picture, and the
SLIM surface (left) and its polygonization (right) cover the same pixels."""

import os
import re
import subprocess
import sys

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "..", "Examples", "Python", "polygonize_side_by_side.py")
TREE = os.path.join(HERE, "..", "..", "Data", "torus.vtp")


def main():
    temp = sys.argv[sys.argv.index("-T") + 1] if "-T" in sys.argv else "."
    out = os.path.join(temp, "TestPolygonizeSideBySide.png")
    if os.path.exists(out):
        os.remove(out)
    run = subprocess.run([sys.executable, EXAMPLE, TREE, "-o", out, "--size", "400x200",
                          "--cells", "96", "--no-labels"],
                         capture_output=True, text=True, timeout=120, check=False)
    print(run.stdout + run.stderr)
    assert run.returncode == 0, "the example failed"
    found = re.search(r"(\d+) triangles, (\d+) vertices", run.stdout)
    assert found and int(found.group(1)) > 1000, run.stdout
    # A closed surface: V - E + F = 2 - 2g with E = 3F / 2 gives F = 2 V for the torus.
    assert int(found.group(1)) == 2 * int(found.group(2)), run.stdout

    reader = vtkPNGReader()
    reader.SetFileName(out)
    reader.Update()
    width, height, _ = reader.GetOutput().GetDimensions()
    assert (width, height) == (400, 200), (width, height)
    rgb = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
    rgb = rgb.reshape(height, width, -1)[:, :, :3].astype(int)
    background = rgb[0, 0]
    covered = (abs(rgb - background).sum(axis=2) > 30)
    left, right = covered[:, : width // 2], covered[:, width // 2:]
    both = (left & right).sum()
    either = (left | right).sum()
    print("covered: left %d, right %d pixels; overlap %.3f" % (left.sum(), right.sum(),
                                                               both / max(either, 1)))
    assert left.sum() > 0.1 * left.size, "no SLIM surface on the left"
    assert right.sum() > 0.1 * right.size, "no mesh on the right"
    # One camera, one surface: the silhouettes agree but for a rim of pixels.
    assert both / either > 0.95, "the two views differ"
    return 0


if __name__ == "__main__":
    sys.exit(main())
