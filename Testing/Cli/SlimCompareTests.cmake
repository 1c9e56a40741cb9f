# slim compare (issue #12): end to end at small sizes on the project's torus tree and a torus
# mesh made by the check (fitted, the truth); the content of what it writes; the decimated
# rows' bytes; bad input, refused with one line before anything is rendered.
if ("egl" IN_LIST SLIM_TEST_BACKENDS)
  set(compare_out "${CMAKE_CURRENT_BINARY_DIR}/compare")
  _slim_backend_environment(egl env)
  add_test(NAME SLIM::Cli-Compare-egl
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_compare.py" run
      "$<TARGET_FILE:slim>" "${compare_out}" "${CMAKE_SOURCE_DIR}/Data/torus.vtp")
  set_tests_properties(SLIM::Cli-Compare-egl PROPERTIES
    LABELS "cli;egl"
    ENVIRONMENT "${env}"
    FIXTURES_SETUP slim_compare
    PASS_REGULAR_EXPRESSION "ok: report.md has both models"
    FAIL_REGULAR_EXPRESSION "FAILED: ;ERROR: ")
  add_test(NAME SLIM::Cli-CompareDecimated
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_compare.py" decimated
      "${compare_out}")
  set_tests_properties(SLIM::Cli-CompareDecimated PROPERTIES
    LABELS "cli"
    FIXTURES_REQUIRED slim_compare
    PASS_REGULAR_EXPRESSION "ok: ring: decimated mesh [0-9]+ bytes.*ok: torus: decimated mesh [0-9]+ bytes"
    FAIL_REGULAR_EXPRESSION "FAILED: ")
endif ()
set(compare_dir "${CMAKE_CURRENT_BINARY_DIR}/compare-bad")
set(torus_tree "${CMAKE_SOURCE_DIR}/Data/torus.vtp")
_slim_bad_argument_test(CompareMissingModel "[^\n]*no-such-tree.slim2t[^\n]*"
  compare "${CMAKE_CURRENT_BINARY_DIR}/no-such-tree.slim2t" -o "${compare_dir}")
_slim_bad_argument_test(CompareNoOutput "--output is required" compare "${torus_tree}")
_slim_bad_argument_test(CompareResolutionWord
  "--resolutions: must be an integer in \\[4, 4096\\], got abc"
  compare "${torus_tree}" -o "${compare_dir}" --resolutions 64,abc)
_slim_bad_argument_test(CompareResolutionZero
  "--resolutions: must be an integer in \\[4, 4096\\], got 0"
  compare "${torus_tree}" -o "${compare_dir}" --resolutions 0,64)
_slim_bad_argument_test(CompareResolutionHuge
  "--resolutions: must be an integer in \\[4, 4096\\], got 100000"
  compare "${torus_tree}" -o "${compare_dir}" --resolutions 100000)
_slim_bad_argument_test(CompareResolutionFraction
  "--resolutions: must be an integer in \\[4, 4096\\], got 64.5"
  compare "${torus_tree}" -o "${compare_dir}" --resolutions 64.5)
_slim_bad_argument_test(CompareOutputIsFile "-o [^\n]*torus.vtp: is not a folder"
  compare "${torus_tree}" -o "${torus_tree}")
_slim_bad_argument_test(CompareOutputNoParent
  "-o [^\n]*no-such-folder/out: the folder [^\n]*no-such-folder does not exist"
  compare "${torus_tree}" -o "${CMAKE_CURRENT_BINARY_DIR}/no-such-folder/out")
_slim_bad_argument_test(CompareOutputUnwritable "-o /proc/slim-compare: cannot be created"
  compare "${torus_tree}" -o /proc/slim-compare)
_slim_bad_argument_test(CompareViewsZero "--views: must be an integer in \\[1, 64\\], got 0"
  compare "${torus_tree}" -o "${compare_dir}" --views 0)
