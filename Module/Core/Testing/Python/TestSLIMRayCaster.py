"""vtkSLIMRayCaster and vtkSLIMImplicitFunction through the vtkslim package.

A one-node sphere tree (f = |x - c|^2 - r^2), built here with plain VTK arrays, is
evaluated and ray cast; depth, normals, mask and the headlight colour are checked against
the analytic sphere with the pixel rays computed from the camera's geometry.
"""

import math
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdTypeArray, vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkRenderingCore import vtkCamera

import vtkslim  # noqa: F401
from vtkslim.vtkSLIMCore import vtkSLIMImplicitFunction, vtkSLIMRayCaster, vtkSLIMTree

CENTRE = (0.2, -0.1, 0.3)
R_SPHERE = 0.5
SIZE = (41, 31)


def one_node_tree():
    tree = vtkPolyData()
    points = vtkPoints()
    points.SetDataTypeToDouble()
    points.InsertNextPoint(*CENTRE)
    tree.SetPoints(points)
    verts = vtkCellArray()
    verts.InsertNextCell(1)
    verts.InsertCellPoint(0)
    tree.SetVerts(verts)

    def array(cls, name, values):
        a = cls()
        a.SetName(name)
        a.SetNumberOfComponents(len(values))
        a.InsertNextTuple(values)
        tree.GetPointData().AddArray(a)

    array(vtkDoubleArray, "Radius", (1.0,))
    array(vtkDoubleArray, "Coefficients", (1, 1, 1, 0, 0, 0, 0, 0, 0, -R_SPHERE ** 2))
    array(vtkIdTypeArray, "Parent", (-1,))
    array(vtkIntArray, "Level", (0,))
    array(vtkIdTypeArray, "FirstChild", (-1,))
    array(vtkIntArray, "ChildCount", (0,))
    array(vtkDoubleArray, "Error", (0.0,))
    oriented = vtkIntArray()
    oriented.SetName("SLIMOriented")
    oriented.InsertNextValue(1)
    tree.GetFieldData().AddArray(oriented)
    version = vtkIntArray()
    version.SetName("SLIMSchemaVersion")
    version.InsertNextValue(1)
    tree.GetFieldData().AddArray(version)
    return tree


def pixel_rays(camera, w, h):
    eye = np.array(camera.GetPosition())
    fwd = np.array(camera.GetFocalPoint()) - eye
    fwd /= np.linalg.norm(fwd)
    up = np.array(camera.GetViewUp())
    right = np.cross(fwd, up)
    right /= np.linalg.norm(right)
    up = np.cross(right, fwd)
    t = math.tan(math.radians(camera.GetViewAngle() / 2))
    i, j = np.meshgrid(np.arange(w), np.arange(h))
    x = (i + 0.5) / w * 2 - 1
    y = (j + 0.5) / h * 2 - 1
    d = fwd + (x * t * w / h)[..., None] * right + (y * t)[..., None] * up
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    return eye, d.reshape(-1, 3)


def main():
    tree = one_node_tree()
    problem = vtkSLIMTree.Check(tree)
    assert problem == "", problem

    f = vtkSLIMImplicitFunction()
    f.SetTree(tree)
    assert f.GetNumberOfSelectedNodes() == 1
    assert abs(f.EvaluateFunction(CENTRE) + R_SPHERE ** 2) < 1e-14
    g = [0.0, 0.0, 0.0]
    f.EvaluateGradient((CENTRE[0] + 0.3, CENTRE[1], CENTRE[2]), g)
    assert abs(g[0] - 0.6) < 1e-12 and abs(g[1]) < 1e-12, g

    camera = vtkCamera()
    camera.SetPosition(CENTRE[0] + 0.2, CENTRE[1] + 0.1, CENTRE[2] + 3.0)
    camera.SetFocalPoint(*CENTRE)
    camera.SetViewUp(0, 1, 0)
    camera.SetViewAngle(30)
    camera.SetClippingRange(1.0, 5.0)
    caster = vtkSLIMRayCaster()
    caster.SetInputData(tree)
    caster.SetCamera(camera)
    caster.SetImageSize(*SIZE)
    caster.Update()
    img = caster.GetOutput()
    assert img.GetDimensions() == (SIZE[0], SIZE[1], 1), img.GetDimensions()
    pd = img.GetPointData()
    depth = vtk_to_numpy(pd.GetArray("Depth"))
    normal = vtk_to_numpy(pd.GetArray("Normal"))
    mask = vtk_to_numpy(pd.GetArray("Mask")) > 0
    colors = vtk_to_numpy(pd.GetArray("Colors"))
    assert pd.GetScalars().GetName() == "Colors"

    eye, d = pixel_rays(camera, *SIZE)
    oc = eye - np.array(CENTRE)
    b = d @ oc
    disc = b * b - (oc @ oc - R_SPHERE ** 2)
    expected = disc > 0
    t = -b - np.sqrt(np.where(expected, disc, 0))
    clear = np.abs(disc) > 1e-3  # away from the silhouette
    assert np.array_equal(mask[clear], expected[clear]), "mask differs from the analytic sphere"
    assert caster.GetLastNumberOfHits() == mask.sum()
    hit = mask & expected
    assert hit.sum() > 200, hit.sum()
    assert np.all(np.isnan(depth[~mask]))
    assert np.max(np.abs(depth[hit] - t[hit])) < 1e-5
    n = (eye + t[:, None] * d - np.array(CENTRE)) / R_SPHERE
    assert np.min((n[hit] * normal[hit]).sum(axis=1)) > 1 - 1e-6
    # Default property and headlight: colour = max(0, n_view.z) in every channel.
    view = -np.array(camera.GetDirectionOfProjection())
    grey = np.floor(np.clip(n[hit] @ view, 0, 1) * 255 + 0.5)
    assert np.max(np.abs(colors[hit].astype(float) - grey[:, None])) <= 1
    assert np.all(colors[~mask] == 0)
    print("vtkSLIMRayCaster: %d hits, depth error %.2e, %.3f s"
          % (hit.sum(), np.max(np.abs(depth[hit] - t[hit])), caster.GetLastRenderTime()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
