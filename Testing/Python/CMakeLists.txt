slim_add_python_test(SLIM::Python TestImport SCRIPT TestImport.py)
# Examples/Python/fit_model.py (vtkSLIMFitter) end to end.
slim_add_python_test(SLIM::Python TestFitModelExample SCRIPT TestFitModelExample.py)
# vtkSLIMRayCaster's shading against VTK's OpenGL Phong (one sphere, three light setups).
slim_add_python_test(SLIM::Python TestSLIMRayCasterVTKShading
  SCRIPT TestSLIMRayCasterVTKShading.py
  RENDERING)
# Data/: the committed files are byte for byte what Data/generate.py writes today.
slim_add_python_test(SLIM::Data UpToDate SCRIPT "${CMAKE_SOURCE_DIR}/Data/generate.py"
  ARGS --check)
# Without a display, plain vtkRenderWindow() / vtkRenderWindowInteractor() are headless.
slim_add_python_test(SLIM::Python TestHeadlessDefaults SCRIPT TestHeadlessDefaults.py)
# Examples/Python/polygonize_side_by_side.py (vtkSLIMMapper beside vtkSLIMPolygonizer).
slim_add_python_test(SLIM::Python TestPolygonizeSideBySide
  SCRIPT TestPolygonizeSideBySide.py
  RENDERING)
# vtkSLIMPolygonizer on a fitted shared scan (pieces, distance to the source mesh).
slim_add_python_test(SLIM::Python TestPolygonizeScan SCRIPT TestPolygonizeScan.py)
# vtkslim.compare and Examples/Python/compare_surfaces.py: `slim compare` from Python.
if ("egl" IN_LIST SLIM_TEST_BACKENDS)
  slim_add_python_test(SLIM::Python TestCompare SCRIPT TestCompare.py LABELS egl)
  set_tests_properties(SLIM::Python-TestCompare PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/${SLIM_PYTHON_DESTINATION};SLIM_BUILD_DIR=${CMAKE_BINARY_DIR};SLIM_GL_BACKEND=egl;DISPLAY=")
endif ()
