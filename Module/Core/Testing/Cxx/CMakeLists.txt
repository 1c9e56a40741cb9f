set(tests)
slim_add_tests_cxx(vtkSLIMCoreCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestSLIMTree.cxx)
slim_test_cxx_executable(vtkSLIMCoreCxxTests tests)
