#!/usr/bin/python3
"""Render a small VTK scene off-screen (EGL without X, or X) and save it as a PNG.

    source build/slim-env.sh
    /usr/bin/python3 Examples/Python/headless_scene.py --backend egl -o scene.png
"""

import argparse

from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkSphereSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkWindowToImageFilter)

import vtkslim


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--backend", default="", help="egl, x or osmesa (default: auto)")
    parser.add_argument("--size", default="640x480", help="WxH")
    parser.add_argument("-o", "--output", default="scene.png")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.lower().split("x"))

    win = vtkslim.create_render_window(args.backend, size=(width, height), multisamples=4)
    renderer = vtkRenderer()
    renderer.SetBackground(0.1, 0.1, 0.15)
    win.AddRenderer(renderer)
    for source, color, position in ((vtkSphereSource(), (0.9, 0.55, 0.3), (-0.6, 0, 0)),
                                    (vtkCubeSource(), (0.35, 0.6, 0.9), (0.7, 0, 0))):
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(source.GetOutputPort())
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.SetPosition(*position)
        actor.GetProperty().SetColor(*color)
        renderer.AddActor(actor)
    renderer.ResetCamera()
    win.Render()

    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    writer = vtkPNGWriter()
    writer.SetFileName(args.output)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    print("wrote %s (%dx%d) with %s" % (args.output, width, height, win.GetClassName()))


if __name__ == "__main__":
    main()
