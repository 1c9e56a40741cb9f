# SLIM::IO tests. vtkSLIMReader / vtkSLIMWriter: numeric, no baselines; they write into
# their own folder under the -T directory.
set(tests)
slim_add_tests_cxx(vtkSLIMIOCxxTests tests
  NO_DATA NO_VALID
  TestSLIMReader.cxx
  TestSLIMReaderBadInput.cxx
  TestSLIMSharpIO.cxx
  TestSLIMWriter.cxx)
slim_test_cxx_executable(vtkSLIMIOCxxTests tests)

# vtkSLIMPointCloudReader (oriented point input for fitting): own executable. The models
# test reads ../shared/data/models in place and skips when it is absent.
set(point_cloud_tests)
slim_add_tests_cxx(vtkSLIMIOPointCloudCxxTests point_cloud_tests
  NO_DATA NO_VALID
  TestSLIMPointCloudReader.cxx
  TestSLIMPointCloudReaderBadInput.cxx
  TestSLIMPointCloudReaderModels.cxx
  TestSLIMFitterFaceSamples.cxx
  TestSLIMFitterSharpModels.cxx
  TestSLIMPointCloudReaderPolicy.cxx)
slim_test_cxx_executable(vtkSLIMIOPointCloudCxxTests point_cloud_tests)

# The repository's Data/ torus (points and fitted tree), read as the examples read it.
set(data_tests)
slim_add_tests_cxx(vtkSLIMIODataCxxTests data_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestSLIMDataTorus.cxx)
slim_test_cxx_executable(vtkSLIMIODataCxxTests data_tests)

# Figures on the big models (prints, not a test): bin/SLIMPointCloudBenchmark [file...].
add_executable(SLIMPointCloudBenchmark SLIMPointCloudBenchmark.cxx)
target_link_libraries(SLIMPointCloudBenchmark PRIVATE SLIM::IO VTK::CommonSystem)
