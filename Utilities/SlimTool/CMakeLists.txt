# `slim`: the command-line front end (subcommands share the SLIM classes).
find_package(CLI11 CONFIG QUIET)
if (NOT TARGET CLI11::CLI11)
  find_path(SLIM_CLI11_INCLUDE_DIR NAMES CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE "${SLIM_CLI11_INCLUDE_DIR}")
endif ()
# Also for the executables of Utilities/Benchmarks, which parse their options with it.
set_target_properties(CLI11::CLI11 PROPERTIES IMPORTED_GLOBAL TRUE)

# The bench's machine description and number formatting, shared with Utilities/Benchmarks.
add_library(slimBenchFormat STATIC SlimBenchFormat.h SlimBenchFormat.cxx)
target_include_directories(slimBenchFormat PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(slim
  SlimMain.cxx
  SlimCommands.h
  SlimOptions.h
  SlimMessages.h
  SlimMessages.cxx
  SlimInfo.cxx
  SlimConvert.cxx
  SlimFit.cxx
  SlimRender.cxx
  SlimScene.h
  SlimScene.cxx
  SlimBench.h
  SlimBench.cxx
  SlimBenchBillboards.h
  SlimBenchBillboards.cxx
  SlimBenchCut.h
  SlimBenchCut.cxx
  SlimBenchLod.cxx
  SlimBenchModels.cxx
  SlimBenchRender.cxx
  SlimBenchSurface.cxx
  SlimBenchTable.cxx
  SlimBenchTiming.cxx
  SlimTreeFile.h
  SlimTreeFile.cxx
  # Polygonization (vtkSLIMPolygonizer).
  SlimPolygonize.cxx)

# `slim compare`: the comparison with marching-cubes meshes (SlimCompare.h); its plots use
# VTK's charts, its captions FreeType, its equal-memory mesh OpenMesh's decimater.
find_package(VTK 9.1 REQUIRED COMPONENTS
  ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2 RenderingFreeType)
find_package(OpenMesh REQUIRED)
target_sources(slim PRIVATE
  SlimCompare.h
  SlimCompare.cxx
  SlimCompareImages.cxx
  SlimCompareMeshes.cxx
  SlimComparePlots.cxx
  SlimCompareReport.cxx)
target_link_libraries(slim PRIVATE
  OpenMeshCore
  OpenMeshTools
  VTK::ChartsCore
  VTK::ViewsContext2D
  VTK::RenderingContext2D
  VTK::RenderingContextOpenGL2
  VTK::RenderingFreeType
  VTK::InteractionStyle)
target_link_libraries(slim PRIVATE
  CLI11::CLI11
  slimBenchFormat
  SLIM::Core
  SLIM::IO
  SLIM::Rendering
  VTK::CommonCore
  VTK::FiltersCore
  VTK::IOGeometry
  VTK::IOImage
  VTK::IOPLY
  VTK::IOXML
  VTK::RenderingCore
  VTK::RenderingOpenGL2
  # render --color-by's legend (vtkScalarBarActor) and its text.
  VTK::RenderingAnnotation
  VTK::RenderingFreeType)
target_compile_definitions(slim PRIVATE "SLIM_VERSION=\"${PROJECT_VERSION}\"")
vtk_module_autoinit(TARGETS slim MODULES VTK::RenderingOpenGL2 SLIM::Rendering
  VTK::RenderingContextOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
install(TARGETS slim RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
