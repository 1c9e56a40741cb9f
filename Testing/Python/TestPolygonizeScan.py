"""vtkSLIMPolygonizer on a fitted shared scan (../shared/data/models/xyzrgb_dragon.obj,
skipped when absent): at 256 cells across, the mesh has as many connected pieces as the
source mesh, and the 99th percentile of its vertices' distances to the source mesh is
at most 0.3% of the diagonal. The plain VTK route (vtkSampleFunction of
vtkSLIMImplicitFunction over the support bounds at 128^3, vtkFlyingEdges3D at 0) with
OUTSIDE_CLASSIFIED gives as many pieces as the source mesh, closed, within the same q99
distance; the default outside mode gives stray sheets there."""

import math
import os
import sys
import time

from vtkmodules.vtkCommonCore import reference
from vtkmodules.vtkCommonDataModel import vtkStaticCellLocator
from vtkmodules.vtkFiltersCore import (
    vtkFeatureEdges,
    vtkFlyingEdges3D,
    vtkPolyDataConnectivityFilter,
)
from vtkmodules.vtkImagingHybrid import vtkSampleFunction
from vtkmodules.vtkIOGeometry import vtkOBJReader
from vtkslim.vtkSLIMCore import vtkSLIMFitter, vtkSLIMImplicitFunction, vtkSLIMPolygonizer
from vtkslim.vtkSLIMIO import vtkSLIMPointCloudReader

import slimtesting


def pieces(mesh):
    connectivity = vtkPolyDataConnectivityFilter()
    connectivity.SetInputData(mesh)
    connectivity.SetExtractionModeToAllRegions()
    connectivity.Update()
    return connectivity.GetNumberOfExtractedRegions()


def open_edges(mesh):
    """Edges not shared by exactly two polygons."""
    edges = vtkFeatureEdges()
    edges.SetInputData(mesh)
    edges.BoundaryEdgesOn()
    edges.NonManifoldEdgesOn()
    edges.FeatureEdgesOff()
    edges.ManifoldEdgesOff()
    edges.Update()
    return edges.GetOutput().GetNumberOfLines()


def distance_quantiles(mesh, source, diagonal):
    """Median and 99th percentile of the vertices' distances to `source`, over diagonal."""
    locator = vtkStaticCellLocator()
    locator.SetDataSet(source)
    locator.BuildLocator()
    closest = [0.0, 0.0, 0.0]
    cell, sub, d2 = reference(0), reference(0), reference(0.0)
    d = []
    for i in range(mesh.GetNumberOfPoints()):
        locator.FindClosestPoint(mesh.GetPoint(i), closest, cell, sub, d2)
        d.append(math.sqrt(float(d2)))
    d.sort()
    return d[len(d) // 2] / diagonal, d[int(0.99 * (len(d) - 1))] / diagonal


def plain_route(tree, classified):
    """vtkSampleFunction (128^3 over the support bounds) and vtkFlyingEdges3D at 0."""
    function = vtkSLIMImplicitFunction()
    function.SetTree(tree)
    if classified:
        function.SetOutsideModeToClassified()
    bounds = [0.0] * 6
    function.GetSupportBounds(bounds)
    sample = vtkSampleFunction()
    sample.SetImplicitFunction(function)
    sample.SetModelBounds(bounds)
    sample.SetSampleDimensions(128, 128, 128)
    sample.ComputeNormalsOff()
    contour = vtkFlyingEdges3D()
    contour.SetInputConnection(sample.GetOutputPort())
    contour.SetValue(0, 0.0)
    contour.Update()
    return contour.GetOutput()


def main():
    shared = slimtesting.shared_dir()
    path = shared and os.path.join(shared, "data", "models", "xyzrgb_dragon.obj")
    if not path or not os.path.exists(path):
        slimtesting.skip("../shared/data/models/xyzrgb_dragon.obj is not present")
    points = vtkSLIMPointCloudReader()
    points.SetFileName(path)
    fitter = vtkSLIMFitter()
    fitter.SetInputConnection(points.GetOutputPort())
    fitter.Update()
    tree = fitter.GetOutput()
    source_reader = vtkOBJReader()
    source_reader.SetFileName(path)
    source_reader.Update()
    source = source_reader.GetOutput()
    b = source.GetBounds()
    diagonal = math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
    source_pieces = pieces(source)

    polygonizer = vtkSLIMPolygonizer()
    polygonizer.SetInputData(tree)
    polygonizer.SetNumberOfCellsAcrossDiagonal(256)
    start = time.perf_counter()
    polygonizer.Update()
    seconds = time.perf_counter() - start
    assert polygonizer.GetErrorMessage() == "", polygonizer.GetErrorMessage()
    mesh = polygonizer.GetOutput()
    mesh_pieces = pieces(mesh)
    median, q99 = distance_quantiles(mesh, source, diagonal)
    print("%s: %d leaves; 256 cells: %d triangles, %d pieces (source %d), %d gated, "
          "distance to the source median %.5f q99 %.5f x diagonal, %.2f s"
          % (os.path.basename(path), fitter.GetNumberOfLeaves(), mesh.GetNumberOfPolys(),
             mesh_pieces, source_pieces, polygonizer.GetLastNumberOfGatedTriangles(), median,
             q99, seconds))
    assert mesh.GetNumberOfPolys() > 50000, "too few triangles"
    assert mesh_pieces == source_pieces, "pieces: %d, source %d" % (mesh_pieces, source_pieces)
    assert q99 <= 0.003, "q99 distance %.5f of the diagonal" % q99

    nearest = plain_route(tree, False)
    classified = plain_route(tree, True)
    n_pieces, c_pieces = pieces(nearest), pieces(classified)
    c_open = open_edges(classified)
    c_median, c_q99 = distance_quantiles(classified, source, diagonal)
    print("plain route, 128^3: nearest-node outside %d pieces; classified %d pieces, %d open "
          "edges, %d triangles, distance to the source median %.5f q99 %.5f x diagonal"
          % (n_pieces, c_pieces, c_open, classified.GetNumberOfPolys(), c_median, c_q99))
    assert n_pieces > 10 * source_pieces, "nearest-node outside: only %d pieces" % n_pieces
    assert c_pieces == source_pieces, "classified: %d pieces, source %d" % (c_pieces, source_pieces)
    assert c_open == 0, "classified: %d open edges" % c_open
    assert classified.GetNumberOfPolys() > 50000, "classified: too few triangles"
    assert c_q99 <= 0.003, "classified: q99 distance %.5f of the diagonal" % c_q99
    return 0


if __name__ == "__main__":
    sys.exit(main())
