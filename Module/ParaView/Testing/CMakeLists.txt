# The ParaView plugin's tests, registered from the main build (VTK 9.1) and run through
# Utilities/ParaView/pv-env.sh (ParaView 5.11 in a private mount namespace) under a private
# Xvfb. They skip (exit 77) where the environment cannot be made (not root, no unshare, no
# ParaView packages) or the shared data are absent; a ParaView environment without a built
# plugin fails. Label `paraview`.
set(SLIM_PARAVIEW_PLUGIN
  "${CMAKE_SOURCE_DIR}/build-paraview/build/lib/paraview-5.11/plugins/SLIMParaView/SLIMParaView.so"
  CACHE FILEPATH "The SLIM ParaView plugin (Utilities/ParaView/build.sh builds it)")
set(slim_pv_test "${CMAKE_CURRENT_SOURCE_DIR}/test_paraview.py")
set(slim_pv_out "${CMAKE_CURRENT_BINARY_DIR}/images")

# slim_add_paraview_test(NAME MODE INPUT RANKS [extra test_paraview.py arguments...])
function (slim_add_paraview_test name mode input ranks)
  add_test(NAME SLIM::ParaView-${name}
    COMMAND "${Python3_EXECUTABLE}" "${slim_pv_test}" ${mode} --plugin "${SLIM_PARAVIEW_PLUGIN}"
      --input "${input}" --ranks ${ranks} --out "${slim_pv_out}/${name}" ${ARGN})
  # Each run is up to 3 pvbatch ranks: give it both cores.
  set_tests_properties(SLIM::ParaView-${name} PROPERTIES
    LABELS "paraview" SKIP_RETURN_CODE 77 PROCESSORS 2 TIMEOUT 1500 RUN_SERIAL ON)
endfunction ()

slim_add_paraview_test(RanksTorus ranks "${CMAKE_SOURCE_DIR}/Data/torus.vtp" 1,2,3)
slim_add_paraview_test(RanksMoai ranks "${SLIM_SHARED_DIR}/data/slim/moai_0.02.slim2" 1,2,3)
slim_add_paraview_test(RanksPai ranks "${SLIM_SHARED_DIR}/data/slim/pai.slim2t" 1,2,3)
# The blend of hits' gate through the representation, on distributed pieces.
slim_add_paraview_test(RanksPaiHitsGate ranks "${SLIM_SHARED_DIR}/data/slim/pai.slim2t" 1,3
  --hits-gate 0.5)
slim_add_paraview_test(PVServerMoai pvserver "${SLIM_SHARED_DIR}/data/slim/moai_0.02.slim2" 2)
# The way from points to a tree through the plugin's proxies (and its XML loads cleanly).
slim_add_paraview_test(FitTorus fit "${CMAKE_SOURCE_DIR}/Data/torus.xyz" 1)
set_tests_properties(SLIM::ParaView-FitTorus PROPERTIES ENVIRONMENT
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${SLIM_PYTHON_DESTINATION}")
