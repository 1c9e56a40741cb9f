# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DTREE=... -P CheckInstall.cmake
# Installs SLIM-VTK into WORK_DIR/prefix, builds Examples/Cxx/RenderTree against it with
# find_package(SLIM) and runs it on TREE. With -DEXAMPLE_FLAGS=... (the sanitizer build:
# its libraries need libasan first in the program) the example is compiled and linked so.
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed (${rc}):\n${err}")
endif ()
# The headers install into include/slim, not flat into include/.
file(GLOB flat "${WORK_DIR}/prefix/include/*.h")
if (flat OR NOT EXISTS "${WORK_DIR}/prefix/include/slim/vtkSLIMMapper.h")
  message(FATAL_ERROR "headers not in PREFIX/include/slim (flat: ${flat})")
endif ()
foreach (step
    "${CMAKE_COMMAND};-S;${SOURCE_DIR}/Examples/Cxx/RenderTree;-B;${WORK_DIR}/example;-G;Ninja;-DSLIM_DIR=${WORK_DIR}/prefix/lib/cmake/slim;-DCMAKE_CXX_FLAGS=${EXAMPLE_FLAGS}"
    "${CMAKE_COMMAND};--build;${WORK_DIR}/example"
    "${WORK_DIR}/example/RenderTree;${TREE};${WORK_DIR}/torus.png")
  execute_process(COMMAND ${step} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}")
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${step}\n${err}")
  endif ()
endforeach ()
