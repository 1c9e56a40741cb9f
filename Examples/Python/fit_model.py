"""Fit a SLIM tree (sparse low-degree implicit) to oriented points and write it.

    . build/slim-env.sh
    /usr/bin/python3 Examples/Python/fit_model.py -o torus.vtp
    /usr/bin/python3 Examples/Python/fit_model.py -i ../shared/data/models/bunny_pts.xyz -o bunny.slim2t

Without ``-i`` the input is a generated torus (major radius 1, minor 0.35) sampled with
exact outward normals (vtkSLIMTorusSource); with ``-i`` any point file vtkSLIMPointCloudReader reads (.ply,
.obj, .off, .stl, .xyz, ...). The tree is written by vtkSLIMWriter (.vtp, .slim2t or
.slim2 by extension) and the fit's figures are printed. Sharp nodes (edge and corner
functions, vtkSLIMFitter's SharpFeatures) are on by default, as in `slim fit`; the authors'
formats cannot hold them, so ``-o X.slim2t`` fits without them (said in one line) and
``--sharp`` with such an output is refused before fitting.
"""

import argparse
import os
import sys
import time

from vtkslim.vtkSLIMCore import vtkSLIMFitter, vtkSLIMTorusSource, vtkSLIMTree
from vtkslim.vtkSLIMIO import vtkSLIMPointCloudReader, vtkSLIMWriter


def torus_points(count, seed=1):
    """`count` points spread uniformly (in area) on a torus (major radius 1, minor 0.35),
    with exact outward unit normals: vtkSLIMTorusSource, the project's one generator."""
    source = vtkSLIMTorusSource()
    source.SetNumberOfPoints(count)
    source.SetSeed(seed)
    source.Update()
    return source.GetOutput()


def read_points(path):
    reader = vtkSLIMPointCloudReader()
    reader.SetFileName(path)
    reader.KeepFacesOn()  # a mesh's faces: the fitter samples them too (SampleFaces)
    reader.Update()
    if reader.GetOutput().GetNumberOfPoints() == 0:
        raise SystemExit("fit_model.py: could not read oriented points from %s" % path)
    return reader.GetOutput()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("-i", "--input", help="point file (default: a generated torus)")
    parser.add_argument("-o", "--output", default="fit_model.vtp",
                        help="tree file to write (.vtp, .slim2t, .slim2)")
    parser.add_argument("--points", type=int, default=20000,
                        help="points of the generated torus")
    parser.add_argument("--tolerance", type=float, default=1e-3,
                        help="tolerance relative to the bounding-box diagonal")
    parser.add_argument("--degree", choices=("adaptive", "linear", "quadratic"),
                        default="adaptive")
    sharp = parser.add_mutually_exclusive_group()
    sharp.add_argument("--sharp", dest="sharp", action="store_const", const=True,
                       help="edge and corner nodes (the default; .vtp only)")
    sharp.add_argument("--no-sharp", dest="sharp", action="store_const", const=False,
                       help="smooth nodes only")
    args = parser.parse_args(argv)
    authors_format = os.path.splitext(args.output)[1].lower() in (".slim2t", ".slim2")
    if authors_format and args.sharp:
        raise SystemExit("fit_model.py: %s cannot hold sharp nodes: write .vtp, or fit with "
                         "--no-sharp; nothing fitted" % args.output)
    if authors_format and args.sharp is None:
        print("fit_model.py: %s cannot hold sharp nodes: fitting without them (as --no-sharp)"
              % args.output, file=sys.stderr)
        args.sharp = False

    cloud = read_points(args.input) if args.input else torus_points(args.points)

    fitter = vtkSLIMFitter()
    fitter.SetInputData(cloud)
    fitter.SetTolerance(args.tolerance)
    fitter.SetDegreePolicy({"adaptive": vtkSLIMFitter.ADAPTIVE, "linear": vtkSLIMFitter.LINEAR,
                            "quadratic": vtkSLIMFitter.QUADRATIC}[args.degree])
    if args.sharp is not None:
        fitter.SetSharpFeatures(args.sharp)
    start = time.perf_counter()
    fitter.Update()
    seconds = time.perf_counter() - start
    tree = fitter.GetOutput()
    if not vtkSLIMTree.IsValid(tree):
        raise SystemExit("fit_model.py: the fit failed: %s" % vtkSLIMTree.Check(tree))

    writer = vtkSLIMWriter()
    writer.SetInputData(tree)
    writer.SetFileName(args.output)
    if not writer.Write():
        raise SystemExit("fit_model.py: could not write %s" % args.output)

    diagonal = fitter.GetBoundingBoxDiagonal()
    print("input:     %s (%d points)" % (args.input or "generated torus",
                                          cloud.GetNumberOfPoints()))
    if fitter.GetNumberOfFaceSamples() > 0:
        print("faces:     %d points sampled, spacing %.3g x diagonal"
              % (fitter.GetNumberOfFaceSamples(), fitter.GetUsedFaceSampleSpacing() / diagonal))
    print("nodes:     %d" % fitter.GetNumberOfNodes())
    print("leaves:    %d (%d linear, %d sharp)" % (fitter.GetNumberOfLeaves(),
                                                   fitter.GetNumberOfLinearLeaves(),
                                                   fitter.GetNumberOfSharpLeaves()))
    print("depth:     %d" % fitter.GetDepth())
    print("RMS error: %.3g x diagonal" % (fitter.GetBlendedRMSError() / diagonal))
    print("max error: %.3g x diagonal" % (fitter.GetBlendedMaximumError() / diagonal))
    print("seconds:   %.2f" % seconds)
    print("written:   %s" % args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
