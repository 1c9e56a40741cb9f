"""Helpers for SLIM's Python tests: arguments and image comparison with VTK's metric."""

import argparse
import os
import sys

from vtkmodules.vtkTestingRendering import vtkTesting


def parse_args(argv=None):
    parser = argparse.ArgumentParser()
    parser.add_argument("-B", dest="baseline_dir", default=".", help="baseline folder")
    parser.add_argument("-T", dest="temp_dir", default=".", help="folder for failure images")
    parser.add_argument("-I", dest="interactive", action="store_true")
    return parser.parse_args(argv)


def compare_image(win, name, args, threshold=0.15):
    """Compare the window with <baseline_dir>/<name>.png (alternates <name>_1.png, ...)
    exactly as vtkRegressionTestImageThreshold does. Returns a process exit code; on
    failure the rendered and difference images are left in args.temp_dir."""
    baseline = os.path.join(args.baseline_dir, name + ".png")
    testing = vtkTesting()
    for arg in ("-V", baseline, "-T", args.temp_dir):
        testing.AddArgument(arg)
    testing.SetRenderWindow(win)
    result = testing.RegressionTest(threshold)
    if result != vtkTesting.PASSED:
        print("ERROR: image comparison with %s failed (see %s)" % (baseline, args.temp_dir),
              file=sys.stderr)
        return 1
    return 0


def shared_dir():
    """../shared beside the checkout (or $SLIM_SHARED_DIR), or None when absent."""
    path = os.environ.get("SLIM_SHARED_DIR") or os.path.join(
        os.path.dirname(__file__), "..", "..", "..", "shared")
    return path if os.path.isdir(path) else None


def skip(reason):
    print("SKIP: " + reason)
    sys.exit(125)


def mapper_scene(tree, size, elevation, azimuth, parallel=False, blend=0, refine=0):
    """A window of `size` with a vtkSLIMMapper of `tree` (BlendMode `blend`; refine:
    FunctionBlendRefinementIterations, 0 for none), the camera reset, then turned by
    elevation and azimuth, rendered. Returns (window, renderer, camera, mapper)."""
    import vtkslim
    from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer
    from vtkslim.vtkSLIMRendering import vtkSLIMMapper
    win = vtkslim.create_render_window(size=size)
    mapper = vtkSLIMMapper()
    mapper.SetInputData(tree)
    mapper.SetBlendMode(blend)
    mapper.SetFunctionBlendRefinement(refine > 0)
    mapper.SetFunctionBlendRefinementIterations(max(refine, 1))
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    win.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetParallelProjection(parallel)
    renderer.ResetCamera()
    camera.Elevation(elevation)
    camera.Azimuth(azimuth)
    camera.OrthogonalizeViewUp()
    renderer.ResetCameraClippingRange()
    win.Render()
    return win, renderer, camera, mapper


def reference_image(tree, size, renderer, camera):
    """The CPU reference vtkSLIMRayCaster's image of `tree` for the renderer's lights and
    `camera`."""
    from vtkslim.vtkSLIMCore import vtkSLIMRayCaster
    caster = vtkSLIMRayCaster()
    caster.SetInputData(tree)
    caster.SetImageSize(*size)
    caster.SetRenderer(renderer)
    caster.SetCamera(camera)
    caster.Update()
    return caster.GetOutput()


def enclosed_background(mask):
    """Background pixels (mask 0) not 4-connected to the image border."""
    from collections import deque
    import numpy as np
    h, w = mask.shape
    reached = np.zeros(mask.shape, dtype=bool)
    queue = deque()
    for y in range(h):
        for x in range(w):
            if (y in (0, h - 1) or x in (0, w - 1)) and not mask[y, x]:
                reached[y, x] = True
                queue.append((y, x))
    while queue:
        y, x = queue.popleft()
        for yy, xx in ((y + 1, x), (y - 1, x), (y, x + 1), (y, x - 1)):
            if 0 <= yy < h and 0 <= xx < w and not mask[yy, xx] and not reached[yy, xx]:
                reached[yy, xx] = True
                queue.append((yy, xx))
    return int((~mask & ~reached).sum())


def mesh_distances(points, mesh):
    """Unsigned distance of each point (an n x 3 array) to the mesh surface
    (vtkImplicitPolyDataDistance, whose closest-cell search is a vtkStaticCellLocator)."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    from vtkmodules.vtkFiltersCore import vtkImplicitPolyDataDistance
    distance = vtkImplicitPolyDataDistance()
    distance.SetInput(mesh)
    out = vtkDoubleArray()
    distance.FunctionValue(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=True),
                           out)
    return np.abs(vtk_to_numpy(out))
