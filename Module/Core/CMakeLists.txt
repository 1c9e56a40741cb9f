set(classes
  vtkSLIMFitter
  vtkSLIMImplicitFunction
  vtkSLIMNormalEstimation
  vtkSLIMOrientMesh
  vtkSLIMRayCaster
  vtkSLIMTorusSource
  vtkSLIMTree
  vtkSLIMTreeCut)

set(headers
  vtkSLIMDisjointSets.h
  vtkSLIMNode.h
  vtkSLIMQuadric.h
  vtkSLIMTreeDataCache.h)

# Private: the estimation passes behind vtkSLIMNormalEstimation (not installed, not wrapped).
set(sources
  vtkSLIMNormalEstimationPasses.cxx)
set(private_headers
  vtkSLIMNormalEstimationPasses.h)

vtk_module_add_module(SLIM::Core
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${headers}
  PRIVATE_HEADERS ${private_headers})

# Header-only third-party libraries (Debian: libeigen3-dev, libnanoflann-dev), private.
vtk_module_find_package(PRIVATE PACKAGE Eigen3)
vtk_module_find_package(PRIVATE PACKAGE nanoflann)
vtk_module_link(SLIM::Core PRIVATE
  $<BUILD_INTERFACE:Eigen3::Eigen>
  $<BUILD_INTERFACE:nanoflann::nanoflann>)
