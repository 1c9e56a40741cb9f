# The sanitizer run must catch these (SLIM_SANITIZE=ON only): each program has one defect,
# built with the project's flags and run with its test environment; the test passes only
# when the sanitizer reports it, so the run cannot pass with the sanitizers off.
foreach (defect IN ITEMS HeapOverflow FloatCastOverflow Leak)
  add_executable(slimSanitizer${defect} slimSanitizer${defect}.cxx)
  add_test(NAME SLIM::Sanitizer-${defect} COMMAND slimSanitizer${defect})
  set_tests_properties(SLIM::Sanitizer-${defect} PROPERTIES LABELS "sanitizer")
endforeach ()
set_tests_properties(SLIM::Sanitizer-HeapOverflow PROPERTIES
  PASS_REGULAR_EXPRESSION "ERROR: AddressSanitizer: heap-buffer-overflow")
# GCC's -fsanitize=undefined alone would not see it.
set_tests_properties(SLIM::Sanitizer-FloatCastOverflow PROPERTIES
  PASS_REGULAR_EXPRESSION "runtime error: 1e\\+300 is outside the range of representable values of type 'int'")
set_tests_properties(SLIM::Sanitizer-Leak PROPERTIES
  PASS_REGULAR_EXPRESSION "ERROR: LeakSanitizer: detected memory leaks")
