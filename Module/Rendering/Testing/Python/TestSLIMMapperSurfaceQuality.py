"""The mapper's surface against the truth, per blend (issues 14 and 16).

Pinholes: background pixels enclosed by surface (background components not connected to
the image border) on the authors' pai and on a fitted scan (the bunny) and CAD part
(fandisk), for every blend; on pai the CPU reference vtkSLIMRayCaster's count on the same
camera is printed beside (on the fitted meshes the mesh is the truth, and the reference
takes long at this size). Distance: the rendered surface (GetSurfaceBuffers' Position, 512x512)
to the source mesh (vtkImplicitPolyDataDistance), as quantiles of the bounding-box diagonal.
Bounds: measured figures with a margin (docs/accuracy.md), so that a regression fails.
Skipped when ../shared is absent.
"""

import math
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData

from vtkslim.vtkSLIMCore import vtkSLIMFitter
from vtkslim.vtkSLIMIO import vtkSLIMPointCloudReader, vtkSLIMReader

import slimtesting

SIZE = (512, 512)
BLENDS = (("hits", 0, 0), ("functions", 1, 0), ("refined", 1, 1), ("refined x4", 1, 4))


# Background pixels (mask 0) not 4-connected to the image border.
enclosed_background = slimtesting.enclosed_background


# Unsigned distance of each point to the mesh surface.
distances = slimtesting.mesh_distances


def render(tree, blend, refine, elevation=30, azimuth=40, reference=False):
    win, renderer, camera, mapper = slimtesting.mapper_scene(
        tree, SIZE, elevation, azimuth, blend=blend, refine=refine)
    image = vtkImageData()
    if reference:
        image = slimtesting.reference_image(tree, SIZE, renderer, camera)
    elif not mapper.GetSurfaceBuffers(image):
        return None, None
    pd = image.GetPointData()
    mask = vtk_to_numpy(pd.GetArray("Mask")).reshape(SIZE[1], SIZE[0]) > 0
    pos = vtk_to_numpy(pd.GetArray("Position")).reshape(-1, 3)[mask.ravel()]
    return mask, pos


def fit_mesh(path):
    reader = vtkSLIMPointCloudReader()
    reader.SetFileName(path)
    fitter = vtkSLIMFitter()
    fitter.SetInputConnection(reader.GetOutputPort())
    fitter.Update()
    mesh_reader = vtkSLIMPointCloudReader()
    mesh_reader.SetFileName(path)
    mesh_reader.KeepFacesOn()
    mesh_reader.Update()
    return fitter.GetOutput(), mesh_reader.GetOutput()


def check(name, value, bound, failures):
    if value > bound:
        failures.append("%s: %g above its bound %g" % (name, value, bound))


def main():
    slimtesting.parse_args()
    shared = slimtesting.shared_dir()
    if shared is None:
        slimtesting.skip("../shared absent: pai and the shared models are needed")
    failures = []
    # Enclosed background pixels per blend (the CPU reference's beside; docs/accuracy.md
    # has the history). Before the peel pass and the kept refined hits (2026-12-17, this
    # camera): pai 0 / 416 / 535 / 627. Two peels half a reach behind each rejected hit:
    # pai 0 / 31 / 31 / 31 (CPU reference 1), bunny 1 / 2 / 2 / 2, fandisk 7 / 64 / 64 / 64.
    # Pai's 31 were grazing rays whose pass-1 hit lies inside the blended surface (the
    # surface in front of it, where no node's quadric is hit) and whose root with the
    # weights frozen at the hit lies beyond reach. With the peel's step in front of such
    # hits (FunctionBlendInsideStep): pai 0 / 2 / 2 / 2, bunny 1 / 2 / 2 / 2, fandisk
    # 7 / 39 / 39 / 39 (CPU reference 255 at 512x512: the fitted fandisk's blended
    # implicit has extra sheets near its thin parts and edges, issue 14). Bounds: those
    # figures plus a few pixels: pai's function blends 5 (measured 2, the reference 1;
    # the 31 of two peels alone fail), the bunny's 4 (measured 2), fandisk's 48 (measured
    # 39; 64 fail). The blend of hits shows the spurious hit itself (issue 14's fringes),
    # so it has next to no pinholes: 2, 3 and 10 hold it near its 0, 1 and 7.
    hole_bounds = {"pai": (2, 5, 5, 5), "bunny": (3, 4, 4, 4), "fandisk": (10, 48, 48, 48)}
    # q99 distance to the mesh, x diagonal, per blend (fitted models only). Measured:
    # bunny 0.00068 / 0.00066 / 0.00063 / 0.00063, fandisk 0.0066 / 0.0046 / 0.0042 / 0.0043.
    q99_bounds = {"bunny": (0.001, 0.001, 0.001, 0.001),
                  "fandisk": (0.008, 0.006, 0.0055, 0.0055)}
    reader = vtkSLIMReader()
    reader.SetFileName(os.path.join(shared, "data", "slim", "pai.slim2t"))
    reader.Update()
    models = [("pai", reader.GetOutput(), None)]
    for name, fname in (("bunny", "bunny.ply"), ("fandisk", "fandisk.obj")):
        tree, mesh = fit_mesh(os.path.join(shared, "data", "models", fname))
        models.append((name, tree, mesh))
    for name, tree, mesh in models:
        b = tree.GetBounds()
        diag = math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
        if mesh is None:  # the reference takes long at 512x512: only where it is the truth
            mask, _ = render(tree, 0, 0, reference=True)
            print("%-8s CPU reference: %d enclosed background px" % (
                name, enclosed_background(mask)))
        for k, (label, blend, refine) in enumerate(BLENDS):
            mask, pos = render(tree, blend, refine)
            if mask is None:
                failures.append("%s %s: no surface buffers" % (name, label))
                continue
            holes = enclosed_background(mask)
            line = "%-8s %-10s covered %6d px, %4d enclosed background px" % (
                name, label, mask.sum(), holes)
            check("%s %s enclosed pixels" % (name, label), holes, hole_bounds[name][k], failures)
            if mesh is not None:
                q = np.percentile(distances(pos, mesh), [50, 90, 99, 100]) / diag
                line += "; distance to mesh x diag: q50 %.5f q90 %.5f q99 %.5f max %.4f" % tuple(q)
                check("%s %s q99 distance" % (name, label), q[2], q99_bounds[name][k], failures)
            print(line)
    for f in failures:
        print("ERROR: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
