# SLIM Studio's QtTest executable; each test function is its own ctest test, run under a
# private Xvfb server (Qt's offscreen platform has no OpenGL context here), label `qt`.
set(CMAKE_AUTOMOC ON)
add_executable(TestSlimStudio TestSlimStudio.cxx slimStudioTestUtilities.h)
target_link_libraries(TestSlimStudio PRIVATE SLIM::Qt Qt5::Test VTK::TestingRendering
  VTK::IOImage VTK::ImagingCore VTK::RenderingOpenGL2 VTK::GUISupportQt)
target_include_directories(TestSlimStudio PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Cxx")
# Per-view visibility (split views, the eye of the active view, state files).
add_executable(TestSlimStudioViews TestSlimStudioViews.cxx slimStudioTestUtilities.h)
target_link_libraries(TestSlimStudioViews PRIVATE SLIM::Qt Qt5::Test VTK::TestingRendering
  VTK::IOImage VTK::ImagingCore VTK::RenderingOpenGL2 VTK::GUISupportQt)
target_include_directories(TestSlimStudioViews PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Cxx")

if (NOT SLIM_XVFB_RUN)
  message(WARNING "xvfb-run not found: the SLIM Studio tests (label qt) are not added")
  return ()
endif ()
set(functions
  OpenMoaiMatchesBaseline
  OpenKindsAndRecentFiles
  BadFilesGiveMessages
  ApplyResetSemantics
  FitTorusReachesFullProgress
  FitCancelLeavesPipeline
  FitKeepsEventLoopResponsive
  ViewInteractiveDuringFit
  FitOfBadDataSaysWhy
  PolygonizeTorusTree
  StateRoundTripSameImage
  SplitViewLinkedCameras
  InteractiveLODWhileDragging
  PickReportsNode
  ScreenshotAnySize
  AboutNamesVersions
  WindowLayout)
set(TestSlimStudio_functions ${functions})
set(TestSlimStudioViews_functions
  PerViewVisibility
  OlderStateOneVisibilityPerItem)
set(out "${CMAKE_BINARY_DIR}/Testing/Temporary/studio")
file(MAKE_DIRECTORY "${out}")
foreach (f IN LISTS TestSlimStudio_functions TestSlimStudioViews_functions)
  if (f IN_LIST TestSlimStudio_functions)
    set(exe TestSlimStudio)
  else ()
    set(exe TestSlimStudioViews)
  endif ()
  add_test(NAME "SlimStudio-${f}"
    # run-x11.sh: a private Xvfb with -noreset (one that resets when its last client leaves
    # refuses a connection made meanwhile) on a display number no parallel test races for.
    COMMAND "${SLIM_X11_TEST_WRAPPER}" $<TARGET_FILE:${exe}> ${f})
  set_tests_properties("SlimStudio-${f}" PROPERTIES
    LABELS "qt;x11"
    TIMEOUT 300
    SKIP_REGULAR_EXPRESSION "SKIP   :"
    ENVIRONMENT "SLIM_SHARED_DIR=${SLIM_SHARED_DIR};SLIM_DATA_DIR=${CMAKE_SOURCE_DIR}/Data;SLIM_STUDIO_BASELINES=${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline;SLIM_STUDIO_OUTPUT=${out};XDG_CONFIG_HOME=${out}/config-${f};SLIM_GL_BACKEND=x")
endforeach ()
# A latency measure: alone, not beside another test's CPU load (ctest -j).
set_tests_properties(SlimStudio-FitKeepsEventLoopResponsive PROPERTIES RUN_SERIAL TRUE)
