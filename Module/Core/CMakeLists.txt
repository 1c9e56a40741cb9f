set(classes
  vtkSLIMTree)

set(headers
  vtkSLIMNode.h
  vtkSLIMQuadric.h)

vtk_module_add_module(SLIM::Core
  CLASSES ${classes}
  NOWRAP_HEADERS ${headers})
