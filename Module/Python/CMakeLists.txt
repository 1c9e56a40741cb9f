# The pure-Python part of the `vtkslim` package: __init__.py imports the compiled
# modules that vtk_module_wrap_python built beside it.
configure_file(vtkslim/__init__.py.in
  "${CMAKE_BINARY_DIR}/${SLIM_PYTHON_DESTINATION}/vtkslim/__init__.py" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/${SLIM_PYTHON_DESTINATION}/vtkslim/__init__.py"
  DESTINATION "${SLIM_PYTHON_DESTINATION}/vtkslim")

set(slim_python_helpers
  rendering.py
  compare.py)
foreach (helper IN LISTS slim_python_helpers)
  configure_file("vtkslim/${helper}"
    "${CMAKE_BINARY_DIR}/${SLIM_PYTHON_DESTINATION}/vtkslim/${helper}" COPYONLY)
  install(FILES "vtkslim/${helper}" DESTINATION "${SLIM_PYTHON_DESTINATION}/vtkslim")
endforeach ()

# An env script for the build tree: `source build/slim-env.sh`.
file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/slim-env.sh" CONTENT
"# Source this file to use SLIM from the build tree with Debian's /usr/bin/python3.
export PYTHONPATH=\"${CMAKE_BINARY_DIR}/${SLIM_PYTHON_DESTINATION}\${PYTHONPATH:+:\$PYTHONPATH}\"
export LD_LIBRARY_PATH=\"${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}\"
export PATH=\"${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}:\$PATH\"
")
