# Cross-module tests: the Python package, the slim command-line tool, end to end.
add_subdirectory(Python)
add_subdirectory(Cli)
