"""vtkSLIMRayCaster's shading against VTK's own OpenGL Phong.

The caster renders a one-node sphere tree (f = |x - c|^2 - r^2); VTK renders a finely
tessellated vtkSphereSource of the same sphere with the same property, camera and lights
on the backend named by SLIM_GL_BACKEND. Inside the silhouette the colours must agree
within 2/255 (the tessellation's interpolated normals differ from the exact ones by
~1e-5): headlight (light complexity 1), two directional lights (2), a positional spot
light (3).
"""

import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdTypeArray, vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkPolyDataMapper, vtkRenderer,
                                         vtkWindowToImageFilter)

import vtkslim
from vtkslim.vtkSLIMCore import vtkSLIMRayCaster

import slimtesting

SIZE = (160, 120)
CENTRE = (0.1, -0.05, 0.2)
RADIUS = 0.5


def sphere_tree():
    tree = vtkPolyData()
    points = vtkPoints()
    points.SetDataTypeToDouble()
    points.InsertNextPoint(*CENTRE)
    tree.SetPoints(points)
    verts = vtkCellArray()
    verts.InsertNextCell(1)
    verts.InsertCellPoint(0)
    tree.SetVerts(verts)
    for cls, name, values in ((vtkDoubleArray, "Radius", (1.0,)),
                              (vtkDoubleArray, "Coefficients",
                               (1, 1, 1, 0, 0, 0, 0, 0, 0, -RADIUS ** 2)),
                              (vtkIdTypeArray, "Parent", (-1,)), (vtkIntArray, "Level", (0,)),
                              (vtkIdTypeArray, "FirstChild", (-1,)),
                              (vtkIntArray, "ChildCount", (0,)), (vtkDoubleArray, "Error", (0.0,))):
        a = cls()
        a.SetName(name)
        a.SetNumberOfComponents(len(values))
        a.InsertNextTuple(values)
        tree.GetPointData().AddArray(a)
    for name in ("SLIMOriented", "SLIMSchemaVersion"):
        a = vtkIntArray()
        a.SetName(name)
        a.InsertNextValue(1)
        tree.GetFieldData().AddArray(a)
    return tree


def lights(config):
    if config == "headlight":
        return []  # the renderer creates its headlight
    if config == "light kit":
        key = vtkLight()
        key.SetLightTypeToSceneLight()
        key.SetPosition(1, 1, 1)
        key.SetFocalPoint(0, 0, 0)
        key.SetDiffuseColor(1.0, 0.9, 0.8)
        key.SetIntensity(0.8)
        fill = vtkLight()
        fill.SetLightTypeToCameraLight()
        fill.SetPosition(-1, 0.3, 1)
        fill.SetFocalPoint(0, 0, 0)
        fill.SetDiffuseColor(0.5, 0.6, 1.0)
        fill.SetIntensity(0.5)
        return [key, fill]
    spot = vtkLight()
    spot.SetLightTypeToSceneLight()
    spot.SetPositional(True)
    spot.SetPosition(0.8, 1.2, 1.5)
    spot.SetFocalPoint(*CENTRE)
    spot.SetConeAngle(14)
    spot.SetExponent(3)
    spot.SetAttenuationValues(1.0, 0.2, 0.05)
    spot.SetIntensity(1.5)
    fill = vtkLight()
    fill.SetLightTypeToSceneLight()
    fill.SetPosition(-1, 0.2, 0.5)
    fill.SetFocalPoint(0, 0, 0)
    fill.SetIntensity(0.3)
    return [spot, fill]


def compare(win, config, complexity):
    source = vtkSphereSource()
    source.SetCenter(*CENTRE)
    source.SetRadius(RADIUS)
    source.SetThetaResolution(400)
    source.SetPhiResolution(400)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.SetColor(0.8, 0.6, 0.4)
    prop.SetAmbient(0.15)
    prop.SetAmbientColor(1.0, 0.5, 0.25)
    prop.SetDiffuse(0.7)
    prop.SetSpecular(0.4)
    prop.SetSpecularColor(0.9, 0.9, 1.0)
    prop.SetSpecularPower(25)
    prop.SetInterpolationToPhong()

    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(0.1, 0.2, 0.3)
    for light in lights(config):
        renderer.AddLight(light)
    win.GetRenderers().RemoveAllItems()
    win.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0.5, 0.6, 2.6)
    camera.SetFocalPoint(*CENTRE)
    camera.SetViewUp(0, 1, 0)
    camera.SetViewAngle(30)
    renderer.ResetCameraClippingRange()
    win.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    gl = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).astype(int)

    caster = vtkSLIMRayCaster()
    caster.SetInputData(sphere_tree())
    caster.SetImageSize(*SIZE)
    caster.SetRenderer(renderer)
    caster.SetCamera(camera)
    caster.SetProperty(prop)
    caster.Update()
    out = caster.GetOutput().GetPointData()
    cpu = vtk_to_numpy(out.GetArray("Colors")).astype(int)
    mask = (vtk_to_numpy(out.GetArray("Mask")) > 0).reshape(SIZE[1], SIZE[0])
    # Away from the silhouette: the pixel and its 8 neighbours hit.
    inner = mask.copy()
    for dj in (-1, 0, 1):
        for di in (-1, 0, 1):
            inner &= np.roll(np.roll(mask, dj, axis=0), di, axis=1)
    inner = inner.reshape(-1)
    diff = np.abs(gl[inner] - cpu[inner])
    background = np.abs(gl[~mask.reshape(-1)] - cpu[~mask.reshape(-1)])
    print("%-10s complexity %d: %d pixels, colour difference max %d, mean %.3f; "
          "background max %d" % (config, caster.GetLastLightComplexity(), inner.sum(),
                                 diff.max(), diff.mean(), background.max() if background.size else 0))
    ok = (caster.GetLastLightComplexity() == complexity and inner.sum() > 3000 and
          diff.max() <= 2 and diff.mean() < 0.5 and cpu[inner].max() > 150)
    if not ok:
        print("ERROR: %s: the ray caster's shading differs from VTK's" % config)
    return ok


def main():
    slimtesting.parse_args()
    win = vtkslim.create_render_window(size=SIZE)
    win.SetMultiSamples(0)
    ok = True
    for config, complexity in (("headlight", 1), ("light kit", 2), ("spot", 3)):
        ok = compare(win, config, complexity) and ok
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
