# The SLIM ParaView plugin: the SLIM modules built from ../Core, ../IO and ../Rendering,
# unchanged, against ParaView 5.11's own VTK 9.2, plus SLIM::ParaView (reader, representation, the region clip)
# and the server-manager XML. A project of its own (ParaView's VTK and Debian's VTK 9.1
# cannot share a build or a process): Utilities/ParaView/build.sh configures it in
# build-paraview/ inside Utilities/ParaView/pv-env.sh.
cmake_minimum_required(VERSION 3.16)
project(SLIMParaView
  VERSION 0.1.0
  DESCRIPTION "SLIM surfaces in ParaView (pvserver, pvbatch; IceT compositing)"
  LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif ()

find_package(ParaView 5.11 REQUIRED)
message(STATUS "SLIM ParaView plugin: ParaView ${ParaView_VERSION}, VTK ${VTK_VERSION}")

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(BUILD_SHARED_LIBS ON)

get_filename_component(SLIM_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(SLIM_SOURCE_DIR "${SLIM_SOURCE_DIR}" CACHE INTERNAL "SLIM-VTK source tree")

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  PROVIDES_PLUGINS  slim_plugins)
paraview_plugin_build(
  PLUGINS             ${slim_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins")
