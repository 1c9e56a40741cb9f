set(classes
  vtkSLIMFitter
  vtkSLIMImplicitFunction
  vtkSLIMNormalEstimation
  vtkSLIMRayCaster
  vtkSLIMTree
  vtkSLIMTreeCut)

set(headers
  vtkSLIMDisjointSets.h
  vtkSLIMNode.h
  vtkSLIMQuadric.h
  vtkSLIMTreeDataCache.h)

vtk_module_add_module(SLIM::Core
  CLASSES ${classes}
  NOWRAP_HEADERS ${headers})

# Header-only third-party libraries (Debian: libeigen3-dev, libnanoflann-dev), private.
vtk_module_find_package(PRIVATE PACKAGE Eigen3)
vtk_module_find_package(PRIVATE PACKAGE nanoflann)
vtk_module_link(SLIM::Core PRIVATE
  $<BUILD_INTERFACE:Eigen3::Eigen>
  $<BUILD_INTERFACE:nanoflann::nanoflann>)
