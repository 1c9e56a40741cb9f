"""The peels' culling (vtkSLIMMapper::PeelCulling, vtkSLIMPeelMask) changes no pixel and culls.

The peels (the blend of hits' gate at 0.5 and the function blend) redraw passes 1 and 2
behind the rejected pixels only; with PeelCulling on, their vertex shaders cull the nodes
that cover none of those pixels by a max pyramid of them. On the authors' moai and pai
(camera of TestSLIMMapperReference.py, 512x512), for both blends: the window's image and
the surface GetSurfaceBuffers reads back (Mask, Position, WeightSum) are identical with the
culling on and off (a culled node that could draw on a pixel to peel changes them), and,
where the driver counts pipeline statistics (GetPeelPrimitives), the culled peels pass at
most a bound of the primitives of the unculled ones to the rasterizer (measured, 2026-12-17,
llvmpipe: moai 0.62 / 0.63, pai 0.83 / 0.82; bounds 0.75 / 0.9), so that a culling that
culls nothing fails too. The gate off runs no peel: 0 primitives. Skipped when ../shared
is absent.
"""

import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

from vtkslim.vtkSLIMIO import vtkSLIMReader
from vtkslim.vtkSLIMRendering import vtkSLIMMapper

import slimtesting

SIZE = (512, 512)


def frame(win, mapper):
    """The window's RGB pixels and the read-back surface's arrays of the last render."""
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.ReadFrontBufferOff()
    grab.Update()
    rgb = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).copy()
    surface = vtkImageData()
    if not mapper.GetSurfaceBuffers(surface):
        return None
    pd = surface.GetPointData()
    arrays = {n: vtk_to_numpy(pd.GetArray(n)).copy() for n in ("Mask", "Position", "WeightSum")}
    arrays["rgb"] = rgb
    return arrays


def differing(a, b):
    """Pixels where any of the arrays differs (NaN equal to NaN)."""
    out = np.zeros(SIZE[0] * SIZE[1], dtype=bool)
    for name in a:
        x, y = a[name].reshape(out.size, -1), b[name].reshape(out.size, -1)
        same = (x == y) | (np.isnan(x) & np.isnan(y)) if x.dtype.kind == "f" else x == y
        out |= ~np.all(same, axis=1)
    return int(out.sum())


def check(name, tree, bound):
    win, renderer, camera, mapper = slimtesting.mapper_scene(tree, SIZE, 10, 30)
    mapper.MeasurePassesOn()
    ok = True
    mapper.SetHitsBlendGate(0.0)
    win.Render()
    if mapper.GetPeelPrimitives() not in (0, -1):
        print("ERROR: %s: the gate off ran a peel (%d primitives)" % (name, mapper.GetPeelPrimitives()))
        ok = False
    for label, blend, gate in (("gate 0.5", vtkSLIMMapper.BLEND_HITS, 0.5),
                               ("functions", vtkSLIMMapper.BLEND_FUNCTIONS, 0.0)):
        mapper.SetBlendMode(blend)
        mapper.SetHitsBlendGate(gate)
        result = {}
        for cull in (False, True):
            mapper.SetPeelCulling(cull)
            win.Render()
            result[cull] = (frame(win, mapper), mapper.GetPeelPrimitives())
        (off, drawn_off), (on, drawn_on) = result[False], result[True]
        if off is None or on is None:
            print("ERROR: %s %s: no surface read back" % (name, label))
            ok = False
            continue
        diff = differing(off, on)
        covered = int((on["Mask"] > 0).sum())
        print("%-5s %-9s covered %d px, %d differ with the culling; peel primitives %d unculled, "
              "%d culled (%.2f)" % (name, label, covered, diff, drawn_off, drawn_on,
                                    drawn_on / drawn_off if drawn_off > 0 else float("nan")))
        if diff != 0 or covered < 10000:
            print("ERROR: %s %s: the culled peel's image differs from the unculled one" % (name, label))
            ok = False
        if drawn_off < 0 or drawn_on < 0:
            print("%s %s: no pipeline statistics here: the culling's count is not checked" % (name, label))
        elif not (0 < drawn_on <= bound * drawn_off):
            print("ERROR: %s %s: the peels drew %d of %d primitives (bound %.2f)"
                  % (name, label, drawn_on, drawn_off, bound))
            ok = False
    return ok


def main():
    slimtesting.parse_args()
    shared = slimtesting.shared_dir()
    if shared is None:
        slimtesting.skip("../shared absent: the authors' trees are needed")
    ok = True
    for name, file, bound in (("moai", "moai_0.02.slim2", 0.75), ("pai", "pai.slim2t", 0.9)):
        reader = vtkSLIMReader()
        reader.SetFileName(os.path.join(shared, "data", "slim", file))
        reader.Update()
        ok = check(name, reader.GetOutput(), bound) and ok
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
