set(classes
  vtkSLIMPointCloudReader
  vtkSLIMReader
  vtkSLIMWriter)

# Private: the file parsers behind vtkSLIMPointCloudReader (not installed, not wrapped).
set(sources
  vtkSLIMPLYParser.cxx
  vtkSLIMPointCloudParsers.cxx)
set(private_headers
  vtkSLIMPointCloudParsers.h
  vtkSLIMVTKMessage.h)

vtk_module_add_module(SLIM::IO
  CLASSES ${classes}
  SOURCES ${sources}
  PRIVATE_HEADERS ${private_headers})

# Header-only third-party library (Debian: libnanoflann-dev), private: vtkSLIMReader's
# k-d tree over the .slim2 ball centres.
vtk_module_find_package(PRIVATE PACKAGE nanoflann)
vtk_module_link(SLIM::IO PRIVATE $<BUILD_INTERFACE:nanoflann::nanoflann>)
