set(tests)
slim_add_tests_cxx(vtkSLIMCoreCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestSLIMImplicitFunction.cxx
  TestSLIMImplicitFunctionSurfaces.cxx
  TestSLIMRayCaster.cxx
  TestSLIMTorusSource.cxx
  TestSLIMTree.cxx
  TestSLIMTreeCut.cxx)
slim_test_cxx_executable(vtkSLIMCoreCxxTests tests)

# Normal estimation and mesh orientation for fitting input (own executable, so other lists
# stay independent).
set(normals_tests)
slim_add_tests_cxx(vtkSLIMCoreNormalsCxxTests normals_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestSLIMNormalEstimation.cxx
  TestSLIMNormalEstimationSources.cxx
  TestSLIMOrientMesh.cxx)
slim_test_cxx_executable(vtkSLIMCoreNormalsCxxTests normals_tests)

# vtkSLIMFitter (own executable).
set(fitter_tests)
slim_add_tests_cxx(vtkSLIMCoreFitterCxxTests fitter_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestSLIMFitterBadInput.cxx
  TestSLIMFitterCoarseMesh.cxx
  TestSLIMFitterDegree.cxx
  TestSLIMFitterScans.cxx
  TestSLIMFitterShapes.cxx
  TestSLIMFitterSharp.cxx
  TestSLIMFitterThreads.cxx)
slim_test_cxx_executable(vtkSLIMCoreFitterCxxTests fitter_tests)

# vtkSLIMPolygonizer (own executable).
set(polygonizer_tests)
slim_add_tests_cxx(vtkSLIMCorePolygonizerCxxTests polygonizer_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestSLIMPolygonizer.cxx)
slim_test_cxx_executable(vtkSLIMCorePolygonizerCxxTests polygonizer_tests)

# vtkSLIMTreePartition: the ParaView plugin's distribution (own executable).
set(partition_tests)
slim_add_tests_cxx(vtkSLIMCorePartitionCxxTests partition_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestSLIMTreePartition.cxx)
slim_test_cxx_executable(vtkSLIMCorePartitionCxxTests partition_tests)
