set(classes
  vtkSLIMCompositeMapper
  vtkSLIMDistributedReader
  vtkSLIMSurfaceRepresentation)

vtk_module_add_module(SLIM::ParaView
  CLASSES ${classes})

paraview_add_server_manager_xmls(
  XMLS SLIM.xml)
