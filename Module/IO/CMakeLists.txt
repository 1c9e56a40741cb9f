# TEMPORARY (while two people add classes to this module at once): only classes whose
# source exists are built. Replace by a plain list once both have landed.
set(candidate_classes
  vtkSLIMReader
  vtkSLIMWriter
  vtkSLIMPointCloudReader)
set(classes)
foreach (class IN LISTS candidate_classes)
  if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${class}.cxx")
    list(APPEND classes "${class}")
  endif ()
endforeach ()

vtk_module_add_module(SLIM::IO
  CLASSES ${classes})
