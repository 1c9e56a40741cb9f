"""vtkSLIMMapper on trees with sharp nodes (edge and corner functions, issue 14 item 2).

Synthetic creases, fitted with vtkSLIMFitter's SharpFeatures (the shapes of
TestSLIMFitterSharp): a cube (convex edges and corners) and an L block (a concave edge).
For every blend (hits, functions, refined) the mapper is compared with the CPU reference
vtkSLIMRayCaster on the same camera (depth within 0.2% of the diagonal, normals within 3
degrees, coverage) and with the truth: the distance of every rendered point (Position) to
the exact surface, and crisp creases (normals within 3 degrees of a face normal, no rounded
band). Every display mode and the level and LOD cuts draw with no GL error, and draw the
same image with the smooth nodes drawn by the smooth programs (SplitSharpNodes, the
default) as with every node drawn by the sharp programs (L block and fandisk; the same
coverage, surface buffers within float rounding); damaged sharp arrays are refused with a
message. With the shared
CAD parts (skipped with a message when absent): regression images of fandisk and block,
fitted with sharp nodes, in the default blend, where the creases show.
"""

import math
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkPoints, vtkStringOutputWindow
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPolyData
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

from vtkslim.vtkSLIMCore import vtkSLIMFitter, vtkSLIMTree
from vtkslim.vtkSLIMIO import vtkSLIMPointCloudReader
from vtkslim.vtkSLIMRendering import vtkSLIMMapper

import slimtesting

SIZE = (200, 200)
BLENDS = (("hits", vtkSLIMMapper.BLEND_HITS, 0), ("functions", vtkSLIMMapper.BLEND_FUNCTIONS, 0),
          ("refined", vtkSLIMMapper.BLEND_FUNCTIONS, 1))

CUBE = [((-0.5, -0.5, -0.5), (0.5, 0.5, 0.5))]
L_BLOCK = [((-0.5, -0.5, -0.3), (0.5, 0.0, 0.3)), ((-0.5, 0.0, -0.3), (0.0, 0.5, 0.3))]

# Bounds: (coverage difference, depth ok, normals ok) against the CPU reference; the q
# quantile of the distance to the truth at most `far` of the diagonal; face normals on at
# least `crisp`. The cube meets the reference's targets (TestSLIMMapperReference) and lies
# on the true cube to within rounding. The L block's GPU image has thin fins beyond two
# outer edges (6.5-7% of its pixels farther than 0.2% of the diagonal from the truth: a
# smooth leaf's plane hit near its support's rim that the blend keeps, issue 14 item 3),
# which the CPU reference's exact blend has not; the smooth fit shows the same fins, more
# of them (8-15% of the pixels, q99 6.8% of the diagonal in both, 2026-12-17). So the L
# block is held to its measured figures with a margin (q90: 7.5e-5 hits, 1.2e-3 functions).
LIMITS = {"cube": ((0.005, 0.99, 0.99), 0.99, 2e-5, 0.99),
          "L block": ((0.015, 0.95, 0.99), 0.9, 2e-3, 0.97)}


def inside_closed(p, box, eps=1e-9):
    lo, hi = np.array(box[0]), np.array(box[1])
    return np.all((p >= lo - eps) & (p <= hi + eps), axis=1)


def sample_union(boxes, step):
    """Points with exact outward normals on the boundary of a union of boxes: the centres
    of a grid of `step` on every face (none on an edge), without those on another box."""
    points, normals = [], []
    for b, (lo, hi) in enumerate(boxes):
        lo, hi = np.array(lo), np.array(hi)
        for axis in range(3):
            u, v = [k for k in range(3) if k != axis]
            nu = max(1, int(round((hi[u] - lo[u]) / step)))
            nv = max(1, int(round((hi[v] - lo[v]) / step)))
            gu = lo[u] + (np.arange(nu) + 0.5) * (hi[u] - lo[u]) / nu
            gv = lo[v] + (np.arange(nv) + 0.5) * (hi[v] - lo[v]) / nv
            uu, vv = np.meshgrid(gu, gv, indexing="ij")
            for side, value in ((-1.0, lo[axis]), (1.0, hi[axis])):
                p = np.zeros((uu.size, 3))
                p[:, u], p[:, v], p[:, axis] = uu.ravel(), vv.ravel(), value
                keep = np.ones(len(p), dtype=bool)
                for o, other in enumerate(boxes):
                    if o != b:
                        keep &= ~inside_closed(p, other)
                n = np.zeros_like(p)
                n[:, axis] = side
                points.append(p[keep])
                normals.append(n[keep])
    return np.concatenate(points), np.concatenate(normals)


def box_distance(p, boxes):
    """|signed distance| to the union (min of the boxes' signed distances)."""
    best = None
    for lo, hi in boxes:
        lo, hi = np.array(lo), np.array(hi)
        c, h = 0.5 * (lo + hi), 0.5 * (hi - lo)
        q = np.abs(p - c) - h
        d = np.linalg.norm(np.maximum(q, 0.0), axis=1) + np.minimum(q.max(axis=1), 0.0)
        best = d if best is None else np.minimum(best, d)
    return np.abs(best)


def fit(points, normals, sharp=True):
    cloud = vtkPolyData()
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(points), deep=True))
    cloud.SetPoints(pts)
    n = numpy_to_vtk(np.ascontiguousarray(normals), deep=True)
    n.SetName("Normals")
    cloud.GetPointData().SetNormals(n)
    fitter = vtkSLIMFitter()
    fitter.SetInputData(cloud)
    fitter.SetTolerance(1e-3)
    fitter.SetSharpFeatures(sharp)
    fitter.Update()
    tree = vtkPolyData()
    tree.ShallowCopy(fitter.GetOutput())
    return tree


def buffers(mapper):
    image = vtkImageData()
    if not mapper.GetSurfaceBuffers(image):
        return None
    return image_arrays(image)


def image_arrays(image):
    pd = image.GetPointData()
    return {name: vtk_to_numpy(pd.GetArray(name)).copy()
            for name in ("Depth", "Normal", "Mask", "Position")}


def diagonal(bounds):
    return math.sqrt(sum((bounds[2 * k + 1] - bounds[2 * k]) ** 2 for k in range(3)))


def check_shape(name, boxes, log, failures):
    points, normals = sample_union(boxes, 0.015)
    tree = fit(points, normals)
    sharp = vtkSLIMTree.GetNumberOfSharpNodes(tree)
    print("%s: %d points, %d nodes, %d sharp" % (name, len(points), tree.GetNumberOfPoints(), sharp))
    if sharp == 0:
        failures.append("%s: the fit has no sharp node" % name)
        return tree
    lo = np.min([b[0] for b in boxes], axis=0)
    hi = np.max([b[1] for b in boxes], axis=0)
    diag = float(np.linalg.norm(hi - lo))
    reference = None
    for blend_name, blend, refine in BLENDS:
        label = "%s, %s" % (name, blend_name)
        win, renderer, camera, mapper = slimtesting.mapper_scene(
            tree, SIZE, 25, 35, blend=blend, refine=refine)
        gpu = buffers(mapper)
        if gpu is None:
            failures.append("%s: no GPU buffers" % label)
            continue
        if reference is None:
            reference = image_arrays(slimtesting.reference_image(tree, SIZE, renderer, camera))
        g, c = gpu["Mask"] > 0, reference["Mask"] > 0
        both = g & c
        coverage = (g != c).mean()
        depth = np.abs(gpu["Depth"][both] - reference["Depth"][both]) / diag
        dots = np.clip((gpu["Normal"][both] * reference["Normal"][both]).sum(axis=1), -1, 1)
        depth_ok = (depth <= 0.002).mean()
        normal_ok = (np.degrees(np.arccos(dots)) <= 3.0).mean()
        # The truth: the rendered points' distance to the exact surface, and their normals
        # against the face normals (the axes): a rounded crease would tilt them.
        truth = box_distance(gpu["Position"][g], boxes) / diag
        agree, q, far, want_crisp = LIMITS[name]
        axis = np.abs(gpu["Normal"][g]).max(axis=1)
        crisp = (axis >= math.cos(math.radians(3.0))).mean()
        print("%-20s %6d px; vs CPU reference: coverage differs %.3f%%, depth within 0.2%% "
              "on %.2f%%, normals within 3 deg on %.2f%%; vs the true shape: q50 %.1e q%d "
              "%.1e q99 %.1e of the diagonal, face normals on %.2f%%"
              % (label, g.sum(), 100 * coverage, 100 * depth_ok, 100 * normal_ok,
                 np.quantile(truth, 0.5), int(100 * q), np.quantile(truth, q),
                 np.quantile(truth, 0.99), 100 * crisp))
        if g.sum() < 5000:
            failures.append("%s: only %d pixels drawn" % (label, g.sum()))
        if coverage > agree[0] or depth_ok < agree[1] or normal_ok < agree[2]:
            failures.append("%s does not agree with the CPU reference" % label)
        if np.quantile(truth, q) > far or np.quantile(truth, 0.5) > 1e-5:
            failures.append("%s: rendered points off the true shape" % label)
        if crisp < want_crisp:
            failures.append("%s: normals not those of the faces (rounded creases)" % label)
        win.Finalize()
    check_modes(name, tree, log, failures)
    return tree


def covered_pixels(win):
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.ReadFrontBufferOff()
    grab.Update()
    rgb = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
    return int((np.abs(rgb - rgb[0]).sum(axis=1) > 0).sum())


def check_modes(name, tree, log, failures):
    """Every display mode, and the level and LOD cuts, draw the sharp tree without a GL
    error (the sharp shader variants compile in all of them)."""
    win, renderer, camera, mapper = slimtesting.mapper_scene(tree, SIZE, 25, 35)
    drawn = []
    for mode in range(vtkSLIMMapper.SHADED, vtkSLIMMapper.BILLBOARDS + 1):
        for blend in (vtkSLIMMapper.BLEND_HITS, vtkSLIMMapper.BLEND_FUNCTIONS):
            mapper.SetDisplayMode(mode)
            mapper.SetBlendMode(blend)
            win.Render()
            drawn.append(covered_pixels(win))
    mapper.SetDisplayModeToShaded()
    mapper.GetTreeCut().SetModeToLevel()
    mapper.GetTreeCut().SetLevel(2)
    win.Render()
    drawn.append(covered_pixels(win))
    mapper.GetTreeCut().SetModeToScreenRadius()
    mapper.GetTreeCut().SetPixelThreshold(8.0)
    win.Render()
    drawn.append(covered_pixels(win))
    win.Finalize()
    print("%s: display modes x blends, level and LOD cuts: pixels drawn %s" % (name, drawn))
    if min(drawn) < 2000:
        failures.append("%s: a display mode or cut drew (almost) nothing" % name)
    if "ERR" in log.GetOutput() or "rror" in log.GetOutput():
        failures.append("%s: VTK/GL errors: %s" % (name, log.GetOutput()[:400]))


def rgb_pixels(win):
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.ReadFrontBufferOff()
    grab.Update()
    return vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())[:, :3].copy()


def check_split(name, tree, failures, elevation=25, azimuth=35):
    """The split draw (the smooth nodes with the smooth programs, the sharp ones with the
    sharp programs) against one draw of every node with the sharp programs: identical
    pixels and surface buffers in every blend and display mode, level and LOD cuts."""
    kinds = vtk_to_numpy(tree.GetPointData().GetArray("SharpKind"))
    children = vtk_to_numpy(tree.GetPointData().GetArray(vtkSLIMTree.ChildCountArrayName()))
    leaves = kinds[children == 0]
    if (leaves == 0).sum() == 0 or (leaves != 0).sum() == 0:
        failures.append("%s: the leaves do not mix smooth and sharp nodes (%d smooth, %d sharp)"
                        % (name, (leaves == 0).sum(), (leaves != 0).sum()))
        return
    win, renderer, camera, mapper = slimtesting.mapper_scene(tree, SIZE, elevation, azimuth)
    configs = [(mode, blend, refine, None)
               for mode in range(vtkSLIMMapper.SHADED, vtkSLIMMapper.BILLBOARDS + 1)
               for blend, refine in ((vtkSLIMMapper.BLEND_HITS, 0),
                                     (vtkSLIMMapper.BLEND_FUNCTIONS, 0),
                                     (vtkSLIMMapper.BLEND_FUNCTIONS, 1))]
    configs += [(vtkSLIMMapper.SHADED, vtkSLIMMapper.BLEND_HITS, 0, "level"),
                (vtkSLIMMapper.SHADED, vtkSLIMMapper.BLEND_FUNCTIONS, 0, "lod")]
    differing = []
    worst = {"rgb pixels": 0, "buffer pixels": 0, "Depth": 0.0, "Position": 0.0, "Normal": 0.0}
    bounds = tree.GetBounds()
    diag = diagonal(bounds)
    win.Render()
    covered = covered_pixels(win)
    for mode, blend, refine, cut in configs:
        mapper.SetDisplayMode(mode)
        mapper.SetBlendMode(blend)
        mapper.SetFunctionBlendRefinement(refine)
        if cut == "level":
            mapper.GetTreeCut().SetModeToLevel()
            mapper.GetTreeCut().SetLevel(3)
        elif cut == "lod":
            mapper.GetTreeCut().SetModeToScreenRadius()
            mapper.GetTreeCut().SetPixelThreshold(4.0)
        images = []
        for split in (True, False):
            mapper.SetSplitSharpNodes(split)
            win.Render()
            images.append((rgb_pixels(win), buffers(mapper)))
        (a, ba), (b, bb) = images
        label = "mode %d, blend %d%s%s" % (mode, blend, ", refined" if refine else "",
                                          ", " + cut if cut else "")
        # A few pixels may differ: the two programs round a smooth node's values
        # differently in the last bits, which moves the function blend's root where the
        # summed polynomial is ill-conditioned (fandisk: 4 of 5,363 pixels, 2026-12-17).
        allowed = max(2, covered // 500)
        rgb = np.abs(a.astype(int) - b.astype(int)).max(axis=1)
        worst["rgb pixels"] = max(worst["rgb pixels"], int((rgb > 0).sum()))
        problems = []
        # DEPTH's grey scale spans the frame's surface depths: compared through the buffers
        # below (one run showed its colours shifted on every pixel with equal buffers).
        if (rgb > 0).sum() > allowed and mode != vtkSLIMMapper.DEPTH:
            problems.append("%d pixels differ, by up to %d levels" % ((rgb > 0).sum(), rgb.max()))
        if ba is not None and bb is not None:
            mask = ba["Mask"] > 0
            if not np.array_equal(ba["Mask"], bb["Mask"]):
                problems.append("coverage differs")
            else:
                off = np.zeros(int(mask.sum()), dtype=bool)
                for key, scale, limit in (("Depth", diag, 1e-6), ("Position", diag, 1e-6),
                                          ("Normal", 1.0, 1e-4)):
                    error = np.abs(ba[key][mask] - bb[key][mask]) / scale
                    error = error.reshape(len(off), -1).max(axis=1)
                    worst[key] = max(worst[key], float(np.quantile(error, 0.99)))
                    off |= ~(error <= limit)
                worst["buffer pixels"] = max(worst["buffer pixels"], int(off.sum()))
                if off.sum() > allowed:
                    problems.append("surface buffers differ on %d pixels" % off.sum())
        if problems:
            differing.append("%s: %s" % (label, ", ".join(problems)))
    mapper.SetSplitSharpNodes(True)
    win.Finalize()
    print("%s: split vs all-sharp programs, %d configurations (leaves %d smooth, %d sharp, "
          "%d pixels covered): at most %d pixels of another colour, %d with other surface "
          "buffers; q99 of the buffers' difference %.2g (depth), %.2g (position) of the "
          "diagonal, %.2g (normal)%s"
          % (name, len(configs), (leaves == 0).sum(), (leaves != 0).sum(), covered,
             worst["rgb pixels"], worst["buffer pixels"], worst["Depth"], worst["Position"],
             worst["Normal"], "" if not differing else ": " + "; ".join(differing)))
    if differing:
        failures.append("%s: the split draw differs from the all-sharp draw: %s"
                        % (name, "; ".join(differing)))


def check_bad_arrays(tree, failures):
    """A tree whose sharp arrays are damaged (an invalid kind, a missing array) is refused
    with a message naming the problem, and nothing is drawn: no wrong creases, no crash."""
    bad = vtkPolyData()
    bad.DeepCopy(tree)
    kinds = bad.GetPointData().GetArray("SharpKind")
    node = next(i for i in range(kinds.GetNumberOfTuples()) if kinds.GetValue(i) != 0)
    kinds.SetValue(node, 3)
    missing = vtkPolyData()
    missing.DeepCopy(tree)
    missing.GetFieldData().RemoveArray("SharpCoefficients")
    import vtkslim
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.vtkConstants import VTK_STRING
    from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer
    for label, damaged, expect in (("invalid kind", bad, "SharpKind 3 is not a valid kind"),
                                   ("missing array", missing, "SharpCoefficients")):
        messages = []

        @calldata_type(VTK_STRING)
        def on_error(obj, event, data):
            messages.append(data)

        mapper = vtkSLIMMapper()
        # Caught here rather than printed (the test's output fails on VTK error lines).
        mapper.AddObserver("ErrorEvent", on_error)
        mapper.SetInputData(damaged)
        actor = vtkActor()
        actor.SetMapper(mapper)
        renderer = vtkRenderer()
        renderer.AddActor(actor)
        win = vtkslim.create_render_window(size=SIZE)
        win.AddRenderer(renderer)
        renderer.ResetCamera()
        win.Render()
        drawn = covered_pixels(win)
        win.Finalize()
        said = [line for m in messages for line in m.splitlines() if "sharp node arrays" in line]
        print("%s: %d pixels drawn; refused: %s" % (label, drawn, said[-1:]))
        if drawn != 0 or not any(expect in m and "sharp node arrays" in m for m in messages):
            failures.append("damaged sharp arrays (%s): not refused with a message" % label)


def fit_shared(path):
    reader = vtkSLIMPointCloudReader()
    reader.SetFileName(path)
    reader.KeepFacesOn()  # as `slim fit PART --sharp`: the fitter samples the faces too
    fitter = vtkSLIMFitter()
    fitter.SetInputConnection(reader.GetOutputPort())
    fitter.SetSharpFeatures(True)
    fitter.Update()
    return fitter.GetOutput()


def main():
    args = slimtesting.parse_args()
    log = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(log)
    failures = []
    cube = check_shape("cube", CUBE, log, failures)
    l_block = check_shape("L block", L_BLOCK, log, failures)
    check_split("L block", l_block, failures)
    check_bad_arrays(cube, failures)
    status = 0
    shared = slimtesting.shared_dir()
    if shared is None:
        print("SKIP part: ../shared absent, no fandisk / block images")
    else:
        for part, fname, elevation, azimuth in (("fandisk", "fandisk.obj", 20, -60),
                                                ("block", "block.off", 30, 40)):
            path = os.path.join(shared, "data", "models", fname)
            if not os.path.exists(path):
                print("SKIP part: %s absent" % path)
                continue
            tree = fit_shared(path)
            print("%s: %d nodes, %d sharp" % (part, tree.GetNumberOfPoints(),
                                             vtkSLIMTree.GetNumberOfSharpNodes(tree)))
            win, _, _, _ = slimtesting.mapper_scene(tree, SIZE, elevation, azimuth)
            status |= slimtesting.compare_image(win, "TestSLIMMapperSharp-" + part, args)
            win.Finalize()
            if part == "fandisk":
                check_split(part, tree, failures, elevation, azimuth)
    for f in failures:
        print("ERROR: " + f)
    return 1 if failures or status else 0


if __name__ == "__main__":
    sys.exit(main())
