#!/usr/bin/python3
"""Ray cast a SLIM tree with vtkSLIMMapper, off-screen, and save a PNG (optionally also the
CPU reference picture and how far the two agree).

    . build/slim-env.sh
    /usr/bin/python3 Examples/Python/render_tree.py Data/torus.vtp -o torus.png --reference
"""

import argparse
import math
import sys

from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer, vtkWindowToImageFilter
from vtkmodules.util.numpy_support import vtk_to_numpy

import vtkslim
from vtkslim.vtkSLIMCore import vtkSLIMRayCaster
from vtkslim.vtkSLIMIO import vtkSLIMReader
from vtkslim.vtkSLIMRendering import vtkSLIMMapper


def write_png(image_or_window, path):
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    if isinstance(image_or_window, vtkImageData):
        writer.SetInputData(image_or_window)
    else:
        grab = vtkWindowToImageFilter()
        grab.SetInput(image_or_window)
        writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tree", help="SLIM tree: .slim2t, .slim2 or .vtp")
    parser.add_argument("-o", "--output", default="tree.png")
    parser.add_argument("--size", default="512x512", help="WxH")
    parser.add_argument("--backend", default="", help="egl, x (default: auto)")
    parser.add_argument("--lod", action="store_true", help="screen-radius level of detail")
    parser.add_argument("--blend", choices=("hits", "functions", "refined"), default="hits",
                        help="the paper's blend of hits, the function blend, or refined")
    parser.add_argument("--color-by", default="",
                        help="colour by a per-node array of the tree (Level, Radius, Error...)")
    parser.add_argument("--reference", action="store_true",
                        help="also render with the CPU reference and compare depths")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.lower().split("x"))

    reader = vtkSLIMReader()
    reader.SetFileName(args.tree)
    reader.Update()
    tree = reader.GetOutput()
    if tree.GetNumberOfPoints() == 0:
        print("cannot read a SLIM tree from %s" % args.tree, file=sys.stderr)
        return 1

    win = vtkslim.create_render_window(args.backend, size=(width, height))
    mapper = vtkSLIMMapper()
    mapper.SetInputData(tree)
    if args.lod:
        mapper.GetTreeCut().SetModeToScreenRadius()
    if args.blend != "hits":
        mapper.SetBlendModeToFunctions()
        mapper.SetFunctionBlendRefinement(args.blend == "refined")
    if args.color_by:
        values = tree.GetPointData().GetArray(args.color_by)
        if values is None:
            print("the tree has no point array %r" % args.color_by, file=sys.stderr)
            return 1
        mapper.ScalarVisibilityOn()
        mapper.SetScalarModeToUsePointFieldData()
        mapper.SelectColorArray(args.color_by)
        mapper.SetScalarRange(values.GetRange())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.85, 0.75, 0.6)
    actor.GetProperty().SetSpecular(0.25)
    actor.GetProperty().SetSpecularPower(25)
    renderer = vtkRenderer()
    renderer.SetBackground(0.1, 0.1, 0.15)
    renderer.AddActor(actor)
    win.AddRenderer(renderer)
    renderer.ResetCamera()
    renderer.GetActiveCamera().Elevation(30)
    renderer.GetActiveCamera().OrthogonalizeViewUp()
    renderer.ResetCameraClippingRange()
    win.Render()
    write_png(win, args.output)
    print("wrote %s: %d nodes drawn of %d (%d culled)"
          % (args.output, mapper.GetNumberOfDrawnNodes(), tree.GetNumberOfPoints(),
             mapper.GetNumberOfCulledNodes()))

    if args.reference:
        gpu = vtkImageData()
        mapper.GetSurfaceBuffers(gpu)
        caster = vtkSLIMRayCaster()
        caster.SetInputData(tree)
        caster.SetImageSize(width, height)
        caster.SetRenderer(renderer)
        caster.SetCamera(renderer.GetActiveCamera())
        caster.SetProperty(actor.GetProperty())
        caster.Update()
        cpu = caster.GetOutput()
        picture = vtkImageData()
        picture.SetDimensions(width, height, 1)
        picture.GetPointData().SetScalars(cpu.GetPointData().GetArray("Colors"))
        reference_path = args.output.rsplit(".", 1)[0] + "-reference.png"
        write_png(picture, reference_path)
        g = vtk_to_numpy(gpu.GetPointData().GetArray("Mask")) > 0
        c = vtk_to_numpy(cpu.GetPointData().GetArray("Mask")) > 0
        both = g & c
        dg = vtk_to_numpy(gpu.GetPointData().GetArray("Depth"))[both]
        dc = vtk_to_numpy(cpu.GetPointData().GetArray("Depth"))[both]
        b = mapper.GetBounds()
        diag = math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
        within = (abs(dg - dc) <= 0.002 * diag).mean() if both.any() else 0.0
        print("wrote %s; depths within 0.2%% of the diagonal on %.2f%% of %d pixels covered by "
              "both; coverage differs on %.3f%%"
              % (reference_path, 100 * within, both.sum(), 100 * (g != c).mean()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
