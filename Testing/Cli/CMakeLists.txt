# The slim tool from the command line.
add_test(NAME SLIM::Cli-Help COMMAND "$<TARGET_FILE:slim>" --help)
set_tests_properties(SLIM::Cli-Help PROPERTIES
  LABELS "cli"
  PASS_REGULAR_EXPRESSION "info")

add_test(NAME SLIM::Cli-BadSubcommand COMMAND "$<TARGET_FILE:slim>" frobnicate)
set_tests_properties(SLIM::Cli-BadSubcommand PROPERTIES LABELS "cli" WILL_FAIL TRUE)

foreach (backend IN LISTS SLIM_TEST_BACKENDS)
  set(cmd "$<TARGET_FILE:slim>" info --gl --backend "${backend}")
  if (backend STREQUAL "x11")
    list(PREPEND cmd "${SLIM_X11_TEST_WRAPPER}")
  endif ()
  _slim_backend_environment("${backend}" env)
  add_test(NAME "SLIM::Cli-InfoGL-${backend}" COMMAND ${cmd})
  set_tests_properties("SLIM::Cli-InfoGL-${backend}" PROPERTIES
    LABELS "cli;${backend}"
    ENVIRONMENT "${env}"
    PASS_REGULAR_EXPRESSION "2 draw buffers: yes"
    FAIL_REGULAR_EXPRESSION "available: +no")
endforeach ()
