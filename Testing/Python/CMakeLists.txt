slim_add_python_test(SLIM::Python TestImport SCRIPT TestImport.py)
