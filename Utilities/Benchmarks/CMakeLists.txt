# Benchmark executables: built always, never registered as tests (they print figures;
# the speed targets are checked by reading them, not by timed tests). Their options are
# parsed with CLI11, as in `slim`; the CLI11 target and slimBenchFormat (the CPU's name)
# come from Utilities/SlimTool.
add_executable(BenchImplicitFunction BenchImplicitFunction.cxx)
target_link_libraries(BenchImplicitFunction PRIVATE
  CLI11::CLI11 slimBenchFormat SLIM::Core VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem
  VTK::RenderingCore)
target_include_directories(BenchImplicitFunction PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Cxx")

# vtkSLIMFitter: 1 million generated oriented points, 1 vs 2 threads.
add_executable(BenchFitter BenchFitter.cxx)
target_link_libraries(BenchFitter PRIVATE
  CLI11::CLI11 slimBenchFormat SLIM::Core VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem)

# vtkSLIMPolygonizer against vtkSampleFunction at the same voxel size (issue #12).
add_executable(BenchPolygonizer BenchPolygonizer.cxx)
target_link_libraries(BenchPolygonizer PRIVATE
  CLI11::CLI11 slimBenchFormat SLIM::Core SLIM::IO VTK::CommonCore VTK::CommonDataModel
  VTK::CommonSystem VTK::FiltersCore VTK::ImagingHybrid VTK::IOXML)

# The plain VTK route (vtkSampleFunction + vtkFlyingEdges3D) per outside mode (issue #12).
add_executable(BenchPlainRoute BenchPlainRoute.cxx)
target_link_libraries(BenchPlainRoute PRIVATE
  CLI11::CLI11 slimBenchFormat SLIM::Core SLIM::IO VTK::CommonCore VTK::CommonDataModel
  VTK::CommonSystem VTK::FiltersCore VTK::ImagingHybrid VTK::IOGeometry VTK::IOPLY VTK::IOXML)
target_include_directories(BenchPlainRoute PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Cxx")
