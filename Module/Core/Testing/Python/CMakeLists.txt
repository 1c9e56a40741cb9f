slim_add_python_test(SLIM::CorePython TestSLIMRayCaster SCRIPT TestSLIMRayCaster.py)
