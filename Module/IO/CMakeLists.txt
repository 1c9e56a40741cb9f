set(classes
  vtkSLIMPointCloudReader
  vtkSLIMReader
  vtkSLIMWriter)

# Private: the file parsers behind vtkSLIMPointCloudReader (not installed, not wrapped).
set(sources
  vtkSLIMPLYParser.cxx
  vtkSLIMPointCloudParsers.cxx)
set(private_headers
  vtkSLIMPointCloudParsers.h)

vtk_module_add_module(SLIM::IO
  CLASSES ${classes}
  SOURCES ${sources}
  PRIVATE_HEADERS ${private_headers})
