slim_add_python_test(SLIM::RenderingPython TestSLIMBasicScene
  SCRIPT TestSLIMBasicScene.py
  RENDERING)
slim_add_python_test(SLIM::RenderingPython TestSLIMMapperReference
  SCRIPT TestSLIMMapperReference.py
  RENDERING)
slim_add_python_test(SLIM::RenderingPython TestSLIMMapperSurfaceQuality
  SCRIPT TestSLIMMapperSurfaceQuality.py
  RENDERING)
slim_add_python_test(SLIM::RenderingPython TestSLIMMapperSharp
  SCRIPT TestSLIMMapperSharp.py
  RENDERING)
slim_add_python_test(SLIM::RenderingPython TestSLIMMapperHitsGate
  SCRIPT TestSLIMMapperHitsGate.py
  RENDERING)
slim_add_python_test(SLIM::RenderingPython TestSLIMMapperPeelCulling
  SCRIPT TestSLIMMapperPeelCulling.py
  RENDERING)
