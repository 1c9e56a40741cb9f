"""The C++ TestSLIMBasicScene from Python through ``import vtkslim``: a shaded sphere
and a cube on the backend named by SLIM_GL_BACKEND, compared with the same baseline."""

import sys

from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer

import vtkslim
import slimtesting


def main():
    args = slimtesting.parse_args()
    win = vtkslim.create_render_window(size=(300, 300))

    sphere = vtkSphereSource()
    sphere.SetThetaResolution(48)
    sphere.SetPhiResolution(32)
    sphere.SetCenter(-0.6, 0.0, 0.0)
    sphere.SetRadius(0.6)
    sphere_mapper = vtkPolyDataMapper()
    sphere_mapper.SetInputConnection(sphere.GetOutputPort())
    sphere_actor = vtkActor()
    sphere_actor.SetMapper(sphere_mapper)
    sphere_actor.GetProperty().SetColor(0.9, 0.55, 0.3)
    sphere_actor.GetProperty().SetSpecular(0.4)
    sphere_actor.GetProperty().SetSpecularPower(30)

    cube = vtkCubeSource()
    cube.SetCenter(0.7, 0.0, 0.0)
    cube.SetXLength(0.8)
    cube.SetYLength(0.8)
    cube.SetZLength(0.8)
    cube_mapper = vtkPolyDataMapper()
    cube_mapper.SetInputConnection(cube.GetOutputPort())
    cube_actor = vtkActor()
    cube_actor.SetMapper(cube_mapper)
    cube_actor.GetProperty().SetColor(0.35, 0.6, 0.9)
    cube_actor.RotateX(30)
    cube_actor.RotateY(40)

    renderer = vtkRenderer()
    renderer.AddActor(sphere_actor)
    renderer.AddActor(cube_actor)
    renderer.SetBackground(0.1, 0.1, 0.15)
    win.AddRenderer(renderer)
    renderer.ResetCamera()
    renderer.GetActiveCamera().Elevation(15)
    renderer.ResetCameraClippingRange()
    win.Render()

    return slimtesting.compare_image(win, "TestSLIMBasicScene", args, threshold=0.05)


if __name__ == "__main__":
    sys.exit(main())
