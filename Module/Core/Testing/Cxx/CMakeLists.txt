vtk_add_test_cxx(vtkSLIMCoreCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestSLIMTree.cxx)
vtk_test_cxx_executable(vtkSLIMCoreCxxTests tests)
