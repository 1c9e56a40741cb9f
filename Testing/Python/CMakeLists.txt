slim_add_python_test(SLIM::Python TestImport SCRIPT TestImport.py)
# Examples/Python/fit_model.py (vtkSLIMFitter) end to end.
slim_add_python_test(SLIM::Python TestFitModelExample SCRIPT TestFitModelExample.py)
