# Cross-module tests: the Python package, the slim command-line tool, end to end.
add_subdirectory(Python)
add_subdirectory(Cli)
if (SLIM_SANITIZE)
  add_subdirectory(Sanitizers) # the sanitizers report what they must
endif ()

# The sources are formatted as .clang-format says (Debian's clang-format, from setup.sh).
add_test(NAME SLIM::Format
  COMMAND sh "${CMAKE_SOURCE_DIR}/Utilities/Testing/check-format.sh")
