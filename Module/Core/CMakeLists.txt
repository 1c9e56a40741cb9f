set(classes
  vtkSLIMFitter
  vtkSLIMImplicitFunction
  vtkSLIMNormalEstimation
  vtkSLIMOrientMesh
  vtkSLIMPolygonizer
  vtkSLIMRayCaster
  vtkSLIMTorusSource
  vtkSLIMTree
  vtkSLIMTreeCut
  vtkSLIMTreePartition)

set(headers
  vtkSLIMDisjointSets.h
  vtkSLIMNode.h
  vtkSLIMQuadric.h
  vtkSLIMSharpFunction.h
  vtkSLIMTreeDataCache.h)

# Implementation classes shared inside the module: not installed, not wrapped. The
# fitter's octree cells and local fits, the estimation passes behind vtkSLIMNormalEstimation, the ray caster's VTK lighting, the
# implicit function's spatial index, the polygonizer's passes, and the blend sums (the CPU mirror of the blend pass).
set(private_classes
  vtkSLIMFitterCells
  vtkSLIMFitterFaces
  vtkSLIMFitterSharp
  vtkSLIMNormalEstimationPasses
  vtkSLIMPhongShading
  vtkSLIMPolygonizerPasses
  vtkSLIMSupportIndex
  vtkSLIMSurfaceSides)

# The polygonizer's traced route and its vertex pass (declared in vtkSLIMPolygonizerPasses.h).
set(private_sources
  vtkSLIMPolygonizerTrace.cxx
  vtkSLIMPolygonizerVertices.cxx)

set(private_headers
  vtkSLIMBlendAccumulator.h
  vtkSLIMFitterMath.h)

vtk_module_add_module(SLIM::Core
  CLASSES ${classes}
  NOWRAP_HEADERS ${headers}
  PRIVATE_CLASSES ${private_classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})

# Header-only third-party libraries (Debian: libeigen3-dev, libnanoflann-dev), private.
vtk_module_find_package(PRIVATE PACKAGE Eigen3)
vtk_module_find_package(PRIVATE PACKAGE nanoflann)
vtk_module_link(SLIM::Core PRIVATE
  $<BUILD_INTERFACE:Eigen3::Eigen>
  $<BUILD_INTERFACE:nanoflann::nanoflann>)
