"""The blend of hits' gate (vtkSLIMMapper::HitsBlendGate, issue 14) against the source mesh.

Two shared meshes fitted at test time as `slim fit PART --sharp` fits them (faces sampled,
sharp nodes): the CAD part casting.off, whose default blend of hits frays at its rims
(pass-1 hits on a node's quadric beyond its data, which few neighbours share: a small sum
of weights), and the bunny scan, which the gate must leave as it is. Each is rendered at
512x512 with the gate off and at 0.5 and judged against the mesh: the q99 distance of the
rendered surface (GetSurfaceBuffers' Position) to it (vtkImplicitPolyDataDistance), the
*fringe* (covered pixels where the mesh, drawn by vtkPolyDataMapper with the same camera,
has background, one pixel in from its outline) and the *holes* (pixels the mesh covers,
one pixel in from its outline, that the mapper leaves empty), and the enclosed background
pixels (pinholes). The window's depth buffer (the resolve's) must cover exactly the
pixels GetSurfaceBuffers reports, so that the resolve shader and vtkSLIMSurfaceBuffers
apply the same gate. Bounds: measured figures with a margin (docs/accuracy.md), so that a
regression fails. Skipped when ../shared is absent.
"""

import math
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkWindowToImageFilter

from vtkslim.vtkSLIMCore import vtkSLIMFitter
from vtkslim.vtkSLIMIO import vtkSLIMPointCloudReader

import slimtesting

SIZE = (512, 512)
GATE = 0.5


def grow(mask):
    """The mask grown by one pixel (4-neighbours)."""
    out = mask.copy()
    out[1:] |= mask[:-1]
    out[:-1] |= mask[1:]
    out[:, 1:] |= mask[:, :-1]
    out[:, :-1] |= mask[:, 1:]
    return out


def depth_covered(win):
    """Pixels where the window's depth buffer holds a surface."""
    z = vtkWindowToImageFilter()
    z.SetInput(win)
    z.SetInputBufferTypeToZBuffer()
    z.ReadFrontBufferOff()
    z.Update()
    return (vtk_to_numpy(z.GetOutput().GetPointData().GetScalars()) < 1.0).reshape(
        SIZE[1], SIZE[0])


def fit_part(path):
    """The tree `slim fit PART --sharp` writes, and the part's mesh."""
    reader = vtkSLIMPointCloudReader()
    reader.SetFileName(path)
    reader.KeepFacesOn()  # as `slim fit`: the fitter samples the faces too
    fitter = vtkSLIMFitter()
    fitter.SetInputConnection(reader.GetOutputPort())
    fitter.SetSharpFeatures(True)
    fitter.Update()
    reader.Update()
    return fitter.GetOutput(), reader.GetOutput()


def main():
    slimtesting.parse_args()
    shared = slimtesting.shared_dir()
    if shared is None:
        slimtesting.skip("../shared absent: the shared meshes are needed")
    # Measured (2026-12-17, AMD EPYC VM, llvmpipe), gate off / 0.5, with the sharp selection's
    # thresholds 0.7 / 0.2 (sharp fits by default): casting q99 0.00418 / 0.00150 x diag,
    # fringe 191 / 8 px, holes 0 / 1, enclosed 1 / 1; bunny q99 0.00056 / 0.00054, fringe
    # 28 / 0, holes 0 / 0, enclosed 0 / 0. (With the thresholds 0.5 / 0.1 before: casting
    # 0.00604 / 0.00197, fringe 304 / 41, holes 0 / 3, enclosed 11 / 1.) Since the coarse
    # meshes' support balls hold 8 points (vtkSLIMFitter::FaceSampledMinimumPoints, same
    # VM): casting 0.00124 / 0.00076, fringe 112 / 1, holes 0 / 0, enclosed 0 / 0: the fit
    # frays less, so the ungated casting is held to at least 0.0010 (0.0035 before).
    bounds = {  # gated: q99, fringe, holes, enclosed; ungated q99 at least (the gate's work)
        "casting": (0.0020, 30, 6, 4, 0.0010),
        "bunny": (0.0007, 8, 2, 0, 0.0005),
    }
    failures = []
    for name, fname in (("casting", "casting.off"), ("bunny", "bunny.ply")):
        path = os.path.join(shared, "data", "models", fname)
        tree, mesh = fit_part(path)
        b = tree.GetBounds()
        diag = math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
        figures = {}
        for gate in (0.0, GATE):
            win, renderer, camera, mapper = slimtesting.mapper_scene(tree, SIZE, 0, 0)
            mapper.SetHitsBlendGate(gate)
            win.Render()
            image = vtkImageData()
            if not mapper.GetSurfaceBuffers(image):
                failures.append("%s gate %g: no surface buffers" % (name, gate))
                continue
            pd = image.GetPointData()
            mask = vtk_to_numpy(pd.GetArray("Mask")).reshape(SIZE[1], SIZE[0]) > 0
            pos = vtk_to_numpy(pd.GetArray("Position")).reshape(-1, 3)[mask.ravel()]
            disagree = int((depth_covered(win) != mask).sum())
            if disagree:
                failures.append("%s gate %g: the resolve and GetSurfaceBuffers disagree on %d px"
                                % (name, gate, disagree))
            # The mesh under the same camera.
            mesh_mapper = vtkPolyDataMapper()
            mesh_mapper.SetInputData(mesh)
            actor = vtkActor()
            actor.SetMapper(mesh_mapper)
            renderer.RemoveAllViewProps()
            renderer.AddActor(actor)
            win.Render()
            truth = depth_covered(win)
            fringe = int((mask & ~grow(truth)).sum())
            holes = int((~mask & ~grow(~truth)).sum())
            q99 = np.percentile(slimtesting.mesh_distances(pos, mesh), 99) / diag
            figures[gate] = (q99, fringe, holes, slimtesting.enclosed_background(mask))
            print("%-8s gate %.1f: covered %6d px (mesh %6d), q99 distance %.5f x diag, fringe "
                  "%4d px, holes %3d px, enclosed background %4d px" % (
                      name, gate, mask.sum(), truth.sum(), *figures[gate]))
        if len(figures) < 2:
            continue
        q99, fringe, holes, enclosed = figures[GATE]
        bound = bounds[name]
        for label, value, limit in (("q99", q99, bound[0]), ("fringe", fringe, bound[1]),
                                    ("holes", holes, bound[2]), ("enclosed", enclosed, bound[3])):
            if value > limit:
                failures.append("%s gated %s %g above its bound %g" % (name, label, value, limit))
        if figures[0.0][0] < bound[4]:
            failures.append("%s ungated q99 %g below %g: the test no longer shows the gate's work"
                            % (name, figures[0.0][0], bound[4]))
        if q99 > figures[0.0][0] or fringe > figures[0.0][1]:
            failures.append("%s: the gate made q99 or the fringe worse" % name)
    for f in failures:
        print("ERROR: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
