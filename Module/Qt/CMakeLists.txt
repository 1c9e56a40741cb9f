# SLIM::Qt: the reusable parts of SLIM Studio (issue #13), a plain library beside the VTK
# modules (ParaView keeps its Qt components apart from its client the same way): the
# pipeline model and browser, the properties panel with Apply/Reset, render views and
# their layout, the fit task, messages, information, state files and the main window.
# Built only where Qt5 and VTK's Qt support (libvtk9-qt-dev) are installed.
find_package(Qt5 5.15 QUIET COMPONENTS Widgets OpenGL Test)
find_package(VTK 9.1 QUIET COMPONENTS GUISupportQt RenderingAnnotation InteractionWidgets IOImage)
if (NOT Qt5_FOUND OR NOT TARGET VTK::GUISupportQt OR NOT TARGET VTK::RenderingAnnotation)
  message(STATUS "SLIM: SLIM::Qt and slim-studio not built (they need qtbase5-dev, "
    "libqt5opengl5-dev and libvtk9-qt-dev: Utilities/setup.sh installs them)")
  return ()
endif ()

set(CMAKE_AUTOMOC ON)
set(sources
  SlimQtFileLoader.cxx
  SlimQtFilterController.cxx
  SlimQtFilterTask.cxx
  SlimQtInfoPanel.cxx
  SlimQtMainWindow.cxx
  SlimQtMessages.cxx
  SlimQtPipeline.cxx
  SlimQtPropertiesPanel.cxx
  SlimQtRenderView.cxx
  SlimQtRepresentation.cxx
  SlimQtSettings.cxx
  SlimQtSMP.cxx
  SlimQtStateFile.cxx
  SlimQtViewLayout.cxx)
set(headers
  slimQtExport.h
  SlimQtFileLoader.h
  SlimQtFilterController.h
  SlimQtFilterTask.h
  SlimQtInfoPanel.h
  SlimQtMainWindow.h
  SlimQtMessages.h
  SlimQtPipeline.h
  SlimQtPropertiesPanel.h
  SlimQtRenderView.h
  SlimQtRepresentation.h
  SlimQtSettings.h
  SlimQtSMP.h
  SlimQtStateFile.h
  SlimQtViewLayout.h)
add_library(slimQt ${sources} ${headers})
add_library(SLIM::Qt ALIAS slimQt)
set_target_properties(slimQt PROPERTIES
  OUTPUT_NAME vtkSLIMQt
  VERSION "${PROJECT_VERSION}"
  SOVERSION 0
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(slimQt PRIVATE SLIMQT_BUILDING)
target_include_directories(slimQt PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/slim>")
target_link_libraries(slimQt
  PUBLIC
    SLIM::Core SLIM::IO SLIM::Rendering
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::GUISupportQt
    Qt5::Widgets
  PRIVATE
    VTK::RenderingOpenGL2 VTK::RenderingAnnotation VTK::InteractionWidgets
    VTK::InteractionStyle VTK::IOImage)
install(TARGETS slimQt
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(FILES ${headers} DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/slim")

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
