# AddressSanitizer + UndefinedBehaviorSanitizer build of the whole project and its tests
# (SLIM_SANITIZE=ON; Utilities/setup.sh makes one in build-asan, Utilities/test.sh runs it).
#
# GCC's -fsanitize=undefined leaves out float-cast-overflow (a double cast to an integer
# it does not fit): it is added. Every report is fatal (-fno-sanitize-recover=all), so a
# test that triggers one fails.
#
# The run-time options reach every test through ctest's own environment
# (SLIMSanitizerEnvironment.cmake, included by the top CTestTestfile.cmake):
#   LD_PRELOAD    Mesa's swrast_dri.so, so that the driver stays loaded until LeakSanitizer
#                 looks at exit: Mesa unloads it at exit first, and the ~240 bytes it keeps
#                 from context creation are then reported from an unknown module that no
#                 suppression can name. Loaded, they are reachable: no report. Harmless to
#                 the processes that are not instrumented (sh, cmake, the compiler, Xvfb).
#                 verify_asan_link_order=0 lets an instrumented program start with it
#                 ahead of libasan (which still comes first in the preinit order).
#   ASAN_OPTIONS  leaks detected, the first report fatal.
#   LSAN_OPTIONS  Utilities/Testing/lsan.supp (code outside the project only).
#   UBSAN_OPTIONS stack traces, the first report fatal.
# Python is not instrumented and the vtkslim extension modules are: the Python tests get
# libasan preloaded first (SLIM_PYTHON_TEST_ENVIRONMENT) and no leak detection (the
# interpreter's own allocations at exit are not the project's; the C++ tests check leaks).
# TestSLIMMapperLifecycle measures the process's memory: it runs with no quarantine.
# The tests in Testing/Sanitizers prove the build and its run are sanitized: each must be
# reported, or it fails.
set(SLIM_SANITIZER_COMPILE_FLAGS
  -fsanitize=address,undefined -fsanitize=float-cast-overflow
  -fno-omit-frame-pointer -fno-sanitize-recover=all)
set(SLIM_SANITIZER_LINK_FLAGS -fsanitize=address,undefined)
add_compile_options(${SLIM_SANITIZER_COMPILE_FLAGS})
add_link_options(${SLIM_SANITIZER_LINK_FLAGS})

execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libasan.so
  OUTPUT_VARIABLE slim_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
get_filename_component(slim_libasan "${slim_libasan}" REALPATH)
find_file(SLIM_MESA_SWRAST_DRIVER swrast_dri.so
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri /usr/lib/dri /usr/lib64/dri NO_DEFAULT_PATH)
if (NOT EXISTS "${slim_libasan}" OR NOT SLIM_MESA_SWRAST_DRIVER)
  message(FATAL_ERROR "SLIM_SANITIZE: libasan (${slim_libasan}) or Mesa's swrast_dri.so "
    "(${SLIM_MESA_SWRAST_DRIVER}) not found")
endif ()
set(SLIM_ASAN_OPTIONS "detect_leaks=1:halt_on_error=1:verify_asan_link_order=0")
set(SLIM_LSAN_OPTIONS "suppressions=${CMAKE_SOURCE_DIR}/Utilities/Testing/lsan.supp:print_suppressions=0")
set(SLIM_UBSAN_OPTIONS "print_stacktrace=1:halt_on_error=1")
set(SLIM_PYTHON_TEST_ENVIRONMENT
  "LD_PRELOAD=${slim_libasan}:${SLIM_MESA_SWRAST_DRIVER}"
  "ASAN_OPTIONS=${SLIM_ASAN_OPTIONS}:detect_leaks=0")
set(SLIM_LOW_MEMORY_TEST_ENVIRONMENT "ASAN_OPTIONS=${SLIM_ASAN_OPTIONS}:quarantine_size_mb=0")
configure_file("${CMAKE_CURRENT_LIST_DIR}/SLIMSanitizerEnvironment.cmake.in"
  "${CMAKE_BINARY_DIR}/SLIMSanitizerEnvironment.cmake" @ONLY)
set_property(DIRECTORY "${CMAKE_SOURCE_DIR}" APPEND PROPERTY
  TEST_INCLUDE_FILES "${CMAKE_BINARY_DIR}/SLIMSanitizerEnvironment.cmake")
