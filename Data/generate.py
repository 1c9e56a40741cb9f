"""Writes the project's generated inputs in Data/ (see Data/README.md), or checks them.

    . build/slim-env.sh
    /usr/bin/python3 Data/generate.py            # rewrite Data/torus.xyz and Data/torus.vtp
    /usr/bin/python3 Data/generate.py --check    # regenerate into a temporary folder and
                                                 # compare byte for byte with Data/

torus.xyz is vtkSLIMTorusSource's torus (major radius 1, minor 0.35, 2,000 points
uniform in area, seed 1) as text; torus.vtp is that file read back by
vtkSLIMPointCloudReader and fitted by vtkSLIMFitter with the defaults of `slim fit` but
sharp features off (the torus is smooth: the default sharp fit gives it a few spurious edge
nodes and a larger error, docs/sharp-features.md), so
`slim fit Data/torus.xyz --no-sharp -o torus.vtp` writes the same bytes. Byte-for-byte equality holds
with the libraries of Debian 12 (libstdc++'s random distributions, zlib's compression of
the .vtp); another platform may need a regeneration.
"""

import argparse
import filecmp
import os
import sys
import tempfile

from vtkslim.vtkSLIMCore import vtkSLIMFitter, vtkSLIMTorusSource, vtkSLIMTree
from vtkslim.vtkSLIMIO import vtkSLIMPointCloudReader, vtkSLIMWriter

DATA = os.path.dirname(os.path.abspath(__file__))
POINTS = 2000
SEED = 1
FILES = ("torus.xyz", "torus.vtp")


def write_points(path):
    source = vtkSLIMTorusSource()
    source.SetNumberOfPoints(POINTS)
    source.SetSeed(SEED)
    source.Update()
    cloud = source.GetOutput()
    normals = cloud.GetPointData().GetNormals()
    with open(path, "w", newline="\n") as out:
        out.write("# x y z nx ny nz: vtkSLIMTorusSource, R %g, r %g, %d points, seed %d "
                  "(Data/generate.py)\n" % (source.GetMajorRadius(), source.GetMinorRadius(),
                                            POINTS, SEED))
        for i in range(cloud.GetNumberOfPoints()):
            out.write("%.7g %.7g %.7g %.7g %.7g %.7g\n"
                      % (cloud.GetPoint(i) + normals.GetTuple3(i)))


def write_tree(points_path, path):
    reader = vtkSLIMPointCloudReader()
    reader.SetFileName(points_path)
    fitter = vtkSLIMFitter()
    fitter.SetInputConnection(reader.GetOutputPort())
    fitter.SetSharpFeatures(False)  # a smooth surface; `slim fit --no-sharp`
    fitter.Update()
    tree = fitter.GetOutput()
    if not vtkSLIMTree.IsValid(tree):
        raise SystemExit("generate.py: the fit of %s failed: %s"
                         % (points_path, vtkSLIMTree.Check(tree)))
    writer = vtkSLIMWriter()
    writer.SetInputData(tree)
    writer.SetFileName(path)
    if not writer.Write():
        raise SystemExit("generate.py: could not write " + path)


def generate(folder):
    write_points(os.path.join(folder, "torus.xyz"))
    write_tree(os.path.join(folder, "torus.xyz"), os.path.join(folder, "torus.vtp"))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--check", action="store_true",
                        help="compare Data/ with freshly generated files instead of writing")
    args = parser.parse_args(argv)
    if not args.check:
        generate(DATA)
        print("generate.py: wrote %s" % ", ".join(os.path.join(DATA, f) for f in FILES))
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        generate(tmp)
        stale = [f for f in FILES if not os.path.exists(os.path.join(DATA, f))
                 or not filecmp.cmp(os.path.join(DATA, f), os.path.join(tmp, f), shallow=False)]
    if stale:
        print("generate.py: Data/%s differ(s) from what the generator writes today; run "
              "Data/generate.py and commit the result" % ", Data/".join(stale))
        return 1
    print("generate.py: %s are up to date" % ", ".join("Data/" + f for f in FILES))
    return 0


if __name__ == "__main__":
    sys.exit(main())
