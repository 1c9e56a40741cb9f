set(classes
  vtkSLIMPointCloudReader
  vtkSLIMReader
  vtkSLIMWriter)

vtk_module_add_module(SLIM::IO
  CLASSES ${classes})
