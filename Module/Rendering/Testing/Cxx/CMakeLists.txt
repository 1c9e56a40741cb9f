set(tests)
slim_add_rendering_tests_cxx(vtkSLIMRenderingCxxTests tests
  TestSLIMBasicScene.cxx
  TestSLIMEGLRenderWindow.cxx,NO_VALID
  TestSLIMMapperAuthorsModels.cxx
  TestSLIMMapperBillboardKinds.cxx,NO_VALID
  TestSLIMMapperCompositing.cxx
  TestSLIMMapperDisplayModes.cxx
  TestSLIMMapperFittedScans.cxx
  TestSLIMMapperInteractiveLOD.cxx,NO_VALID
  TestSLIMMapperLifecycle.cxx,NO_VALID
  TestSLIMMapperLOD.cxx,NO_VALID
  TestSLIMMapperNodes.cxx
  TestSLIMMapperPicking.cxx,NO_VALID
  TestSLIMMapperScalarColors.cxx,NO_VALID
  TestSLIMMapperTorus.cxx)
slim_test_cxx_executable(vtkSLIMRenderingCxxTests tests RENDERING)
if (SLIM_SANITIZE)
  # It measures the process's memory: ASan's quarantine would hold what it frees.
  foreach (backend IN LISTS SLIM_TEST_BACKENDS)
    set_property(TEST "SLIM::RenderingCxx-${backend}-TestSLIMMapperLifecycle" APPEND PROPERTY
      ENVIRONMENT ${SLIM_LOW_MEMORY_TEST_ENVIRONMENT})
  endforeach ()
endif ()

# The mapper's math without OpenGL (own executable: no render window, no backend): the
# frame geometry, the settings, and the shaders' math through GLM (vtkSLIMShaderMath.h).
set(math_tests)
slim_add_tests_cxx(vtkSLIMRenderingMathCxxTests math_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestSLIMFrameGeometry.cxx
  TestSLIMMapperSettings.cxx
  TestSLIMShaderMath.cxx
  TestSLIMSharpShaderMath.cxx)
slim_test_cxx_executable(vtkSLIMRenderingMathCxxTests math_tests)
