#!/usr/bin/python3
"""Draw a SLIM surface (vtkSLIMMapper, left) beside its polygonization (vtkSLIMPolygonizer
drawn by vtkPolyDataMapper, right) with one camera, off-screen, and save a PNG.

    . build/slim-env.sh
    /usr/bin/python3 Examples/Python/polygonize_side_by_side.py Data/torus.vtp -o side.png
"""

import argparse
import sys
import time

from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkTextActor, vtkWindowToImageFilter)

import vtkmodules.vtkRenderingFreeType  # noqa: F401 (the labels need a text renderer)
import vtkslim
from vtkslim.vtkSLIMCore import vtkSLIMPolygonizer
from vtkslim.vtkSLIMIO import vtkSLIMReader
from vtkslim.vtkSLIMRendering import vtkSLIMMapper


def surface_actor(mapper):
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.85, 0.75, 0.6)
    actor.GetProperty().SetSpecular(0.25)
    actor.GetProperty().SetSpecularPower(25)
    return actor


def label(text):
    actor = vtkTextActor()
    actor.SetInput(text)
    actor.GetTextProperty().SetFontSize(12)
    actor.SetPosition(6, 6)
    return actor


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tree", help="SLIM tree: .slim2t, .slim2 or .vtp")
    parser.add_argument("-o", "--output", default="side_by_side.png")
    parser.add_argument("--cells", type=float, default=64,
                        help="polygonizer cells across the diagonal (default 64)")
    parser.add_argument("--size", default="800x400", help="WxH of the whole picture")
    parser.add_argument("--backend", default="", help="egl, x (default: auto)")
    parser.add_argument("--edges", action="store_true", help="draw the triangles' edges")
    parser.add_argument("--no-labels", action="store_true", help="no text in the picture")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.lower().split("x"))

    reader = vtkSLIMReader()
    reader.SetFileName(args.tree)
    reader.Update()
    tree = reader.GetOutput()
    if tree.GetNumberOfPoints() == 0:
        print("cannot read a SLIM tree from %s: %s" % (args.tree, reader.GetErrorMessage()),
              file=sys.stderr)
        return 1

    polygonizer = vtkSLIMPolygonizer()
    polygonizer.SetInputData(tree)
    polygonizer.SetNumberOfCellsAcrossDiagonal(args.cells)
    start = time.perf_counter()
    polygonizer.Update()
    seconds = time.perf_counter() - start
    if polygonizer.GetErrorMessage():
        print("cannot polygonize %s: %s" % (args.tree, polygonizer.GetErrorMessage()),
              file=sys.stderr)
        return 1
    mesh = polygonizer.GetOutput()

    win = vtkslim.create_render_window(args.backend, size=(width, height))
    slim_mapper = vtkSLIMMapper()
    slim_mapper.SetInputData(tree)
    mesh_mapper = vtkPolyDataMapper()
    mesh_mapper.SetInputData(mesh)
    left = vtkRenderer()
    left.SetViewport(0.0, 0.0, 0.5, 1.0)
    left.AddActor(surface_actor(slim_mapper))
    right = vtkRenderer()
    right.SetViewport(0.5, 0.0, 1.0, 1.0)
    mesh_actor = surface_actor(mesh_mapper)
    if args.edges:
        mesh_actor.GetProperty().EdgeVisibilityOn()
        mesh_actor.GetProperty().SetEdgeColor(0.35, 0.3, 0.25)
    right.AddActor(mesh_actor)
    if not args.no_labels:
        left.AddActor2D(label("SLIM, %d nodes" % tree.GetNumberOfPoints()))
        right.AddActor2D(label("%d triangles, %g cells" % (mesh.GetNumberOfPolys(), args.cells)))
    for renderer in (left, right):
        renderer.SetBackground(0.1, 0.1, 0.15)
        win.AddRenderer(renderer)
    # One camera for both views, framed on the SLIM surface.
    right.SetActiveCamera(left.GetActiveCamera())
    left.ResetCamera()
    left.GetActiveCamera().Elevation(30)
    left.GetActiveCamera().OrthogonalizeViewUp()
    left.ResetCameraClippingRange()
    right.ResetCameraClippingRange()
    win.Render()

    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    writer = vtkPNGWriter()
    writer.SetFileName(args.output)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    print("wrote %s (%dx%d): %d triangles, %d vertices, voxel %.4g, %.3f s to polygonize"
          % (args.output, width, height, mesh.GetNumberOfPolys(), mesh.GetNumberOfPoints(),
             polygonizer.GetLastVoxelSize(), seconds))
    return 0


if __name__ == "__main__":
    sys.exit(main())
