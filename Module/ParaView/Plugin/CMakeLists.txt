# The SLIM modules, compiled from the main source tree's Module/ folders unchanged.
paraview_add_plugin(SLIMParaView
  VERSION      "${PROJECT_VERSION}"
  MODULES      SLIM::Core SLIM::IO SLIM::Rendering SLIM::ParaView
  MODULE_FILES
    "${SLIM_SOURCE_DIR}/Module/Core/vtk.module"
    "${SLIM_SOURCE_DIR}/Module/IO/vtk.module"
    "${SLIM_SOURCE_DIR}/Module/Rendering/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/SLIMParaView/vtk.module"
  # The module tests belong to the main build (VTK 9.1).
  MODULE_ARGS  TEST_DIRECTORY_NAME NONE)
