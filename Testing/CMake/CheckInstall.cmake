# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DTREE=... -P CheckInstall.cmake
# Installs SLIM-VTK into WORK_DIR/prefix, builds Examples/Cxx/RenderTree against it with
# find_package(SLIM) and runs it on TREE.
file(REMOVE_RECURSE "${WORK_DIR}")
foreach (step
    "${CMAKE_COMMAND};--install;${BUILD_DIR};--prefix;${WORK_DIR}/prefix"
    "${CMAKE_COMMAND};-S;${SOURCE_DIR}/Examples/Cxx/RenderTree;-B;${WORK_DIR}/example;-G;Ninja;-DSLIM_DIR=${WORK_DIR}/prefix/lib/cmake/slim"
    "${CMAKE_COMMAND};--build;${WORK_DIR}/example"
    "${WORK_DIR}/example/RenderTree;${TREE};${WORK_DIR}/torus.png")
  execute_process(COMMAND ${step} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}")
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${step}\n${err}")
  endif ()
endforeach ()
