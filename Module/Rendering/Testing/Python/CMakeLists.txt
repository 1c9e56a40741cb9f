slim_add_python_test(SLIM::RenderingPython TestSLIMBasicScene
  SCRIPT TestSLIMBasicScene.py
  RENDERING)
