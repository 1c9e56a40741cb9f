# Test helpers shared by every SLIM module.
#
# Every rendering test runs once per OpenGL backend:
#   <Module>Cxx-egl-<Test>  label `egl`: SLIM_GL_BACKEND=egl, DISPLAY cleared (no X at all)
#   <Module>Cxx-x11-<Test>  label `x11`: SLIM_GL_BACKEND=x under a private Xvfb server
# Both compare against the same baseline `Testing/Data/Baseline/<Test>.png` (alternates
# `<Test>_1.png`, ...). A failed comparison leaves the rendered image and the difference
# image in `build/Testing/Temporary/<backend>/`.

set(SLIM_TEST_BACKENDS egl x11 CACHE STRING "OpenGL backends the rendering tests run on")
set(SLIM_X11_TEST_WRAPPER "${CMAKE_SOURCE_DIR}/Utilities/Testing/run-x11.sh")
find_program(SLIM_XVFB_RUN xvfb-run)
if (NOT SLIM_XVFB_RUN AND "x11" IN_LIST SLIM_TEST_BACKENDS)
  message(WARNING "xvfb-run not found: the x11 rendering tests are not added "
    "(Utilities/setup.sh installs xvfb)")
  list(REMOVE_ITEM SLIM_TEST_BACKENDS x11)
endif ()

# Debian's VTK has no VTK::vtkpython target; the module's Python tests use our own
# helper below, and this keeps vtk_add_test_python usable should anyone need it.
set(_vtk_testing_python_exe "${Python3_EXECUTABLE}")

# Environment of a test for one backend.
function (_slim_backend_environment backend out_var)
  if (backend STREQUAL "egl")
    set(env "SLIM_GL_BACKEND=egl" "DISPLAY=")
  else ()
    set(env "SLIM_GL_BACKEND=x")
  endif ()
  set("${out_var}" ${env} PARENT_SCOPE)
endfunction ()

#[==[
slim_add_tests_cxx(<exename> <tests_var> <Test.cxx[,OPTIONS]>...)

vtk_add_test_cxx for tests that do not render; they also get SLIM_SHARED_DIR in their
environment, and SLIM_DATA_DIR (the repository's Data/; see slimTestUtilities.h). Follow
with slim_test_cxx_executable().
#]==]
function (slim_add_tests_cxx exename tests_var)
  set(names)
  _slim_test_names(names ${ARGN})
  set(local_tests ${${tests_var}})
  vtk_add_test_cxx("${exename}" local_tests ${ARGN})
  foreach (name IN LISTS names)
    set_property(TEST "${_vtk_build_test}Cxx-${name}" APPEND PROPERTY
      ENVIRONMENT "SLIM_SHARED_DIR=${SLIM_SHARED_DIR}" "SLIM_DATA_DIR=${CMAKE_SOURCE_DIR}/Data")
  endforeach ()
  set("${tests_var}" ${local_tests} PARENT_SCOPE)
endfunction ()

#[==[
slim_test_cxx_executable(<exename> <tests_var> [RENDERING])

vtk_test_cxx_executable with floating-point exceptions off (Mesa's contexts trip them)
and Testing/Cxx (slimTestUtilities.h) on the include path.
#]==]
function (slim_test_cxx_executable exename tests_var)
  cmake_parse_arguments(PARSE_ARGV 2 arg "RENDERING" "" "")
  set(factory)
  if (arg_RENDERING)
    set(factory RENDERING_FACTORY)
  endif ()
  vtk_test_cxx_executable("${exename}" "${tests_var}" ${factory}
    DISABLE_FLOATING_POINT_EXCEPTIONS)
  target_include_directories("${exename}" PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Cxx")
endfunction ()

function (_slim_test_names out_var)
  set(names)
  foreach (spec IN LISTS ARGN)
    if (spec MATCHES "^([^,]+)\\.cxx")
      get_filename_component(name "${CMAKE_MATCH_1}" NAME_WE)
      list(APPEND names "${name}")
    endif ()
  endforeach ()
  set("${out_var}" ${names} PARENT_SCOPE)
endfunction ()

#[==[
slim_add_rendering_tests_cxx(<exename> <tests_var> <Test.cxx[,OPTIONS]>...)

Like vtk_add_test_cxx, but declares each test once per backend in SLIM_TEST_BACKENDS.
Follow with slim_test_cxx_executable(<exename> <tests_var> RENDERING).
#]==]
function (slim_add_rendering_tests_cxx exename tests_var)
  set(all_tests ${${tests_var}})
  set(names)
  _slim_test_names(names ${ARGN})
  foreach (backend IN LISTS SLIM_TEST_BACKENDS)
    set(vtk_test_prefix "${backend}-")
    set(_vtk_build_TEST_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary/${backend}")
    file(MAKE_DIRECTORY "${_vtk_build_TEST_OUTPUT_DIRECTORY}")
    if (backend STREQUAL "x11")
      set(_vtk_test_cxx_pre_args "${SLIM_X11_TEST_WRAPPER}")
    else ()
      unset(_vtk_test_cxx_pre_args)
    endif ()
    set(backend_tests)
    vtk_add_test_cxx("${exename}" backend_tests ${ARGN})
    list(APPEND all_tests ${backend_tests})
    _slim_backend_environment("${backend}" env)
    foreach (name IN LISTS names)
      set(test "${_vtk_build_test}Cxx-${backend}-${name}")
      set_property(TEST "${test}" APPEND PROPERTY LABELS "${backend}" "rendering")
      set_property(TEST "${test}" APPEND PROPERTY ENVIRONMENT ${env}
        "SLIM_SHARED_DIR=${SLIM_SHARED_DIR}" "SLIM_DATA_DIR=${CMAKE_SOURCE_DIR}/Data")
    endforeach ()
  endforeach ()
  list(REMOVE_DUPLICATES all_tests)
  set("${tests_var}" ${all_tests} PARENT_SCOPE)
endfunction ()

#[==[
slim_add_python_test(<prefix> <Test> SCRIPT <file.py> [RENDERING] [BASELINE_DIR <dir>]
                     [LABELS <label>...] [ARGS <arg>...])

Runs `<file.py>` with Debian's Python (Python3_EXECUTABLE) and the build tree's
`vtkslim` on PYTHONPATH, as test `<prefix>-<Test>`. With RENDERING the test is declared
once per backend (`<prefix>-egl-<Test>`, `<prefix>-x11-<Test>`, as the C++ ones), and the
script receives `-B <baseline dir> -T <temp dir>`.
#]==]
function (slim_add_python_test prefix test_name)
  cmake_parse_arguments(PARSE_ARGV 2 arg "RENDERING" "SCRIPT;BASELINE_DIR" "LABELS;ARGS")
  if (NOT arg_SCRIPT)
    message(FATAL_ERROR "slim_add_python_test(${name}): SCRIPT is required")
  endif ()
  get_filename_component(script "${arg_SCRIPT}" ABSOLUTE)
  set(pyenv
    "PYTHONPATH=${CMAKE_BINARY_DIR}/${SLIM_PYTHON_DESTINATION}:${CMAKE_SOURCE_DIR}/Testing/Python"
    "SLIM_SHARED_DIR=${SLIM_SHARED_DIR}"
    "SLIM_BUILD_DIR=${CMAKE_BINARY_DIR}"
    ${SLIM_PYTHON_TEST_ENVIRONMENT}) # SLIM_SANITIZE: libasan preloaded (CMake/SLIMSanitizers.cmake)
  if (NOT arg_RENDERING)
    set(name "${prefix}-${test_name}")
    add_test(NAME "${name}" COMMAND "${Python3_EXECUTABLE}" "${script}" ${arg_ARGS})
    set_tests_properties("${name}" PROPERTIES
      LABELS "python;${arg_LABELS}"
      ENVIRONMENT "${pyenv}"
      SKIP_RETURN_CODE 125)
    return ()
  endif ()
  if (NOT arg_BASELINE_DIR)
    set(arg_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline")
  endif ()
  get_filename_component(baselines "${arg_BASELINE_DIR}" ABSOLUTE)
  foreach (backend IN LISTS SLIM_TEST_BACKENDS)
    set(temp "${CMAKE_BINARY_DIR}/Testing/Temporary/${backend}")
    file(MAKE_DIRECTORY "${temp}")
    set(cmd "${Python3_EXECUTABLE}" "${script}" -B "${baselines}" -T "${temp}" ${arg_ARGS})
    if (backend STREQUAL "x11")
      list(PREPEND cmd "${SLIM_X11_TEST_WRAPPER}")
    endif ()
    set(name "${prefix}-${backend}-${test_name}")
    add_test(NAME "${name}" COMMAND ${cmd})
    _slim_backend_environment("${backend}" env)
    set_tests_properties("${name}" PROPERTIES
      LABELS "python;rendering;${backend};${arg_LABELS}"
      ENVIRONMENT "${pyenv};${env}"
      FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|"
      SKIP_RETURN_CODE 125)
  endforeach ()
endfunction ()
