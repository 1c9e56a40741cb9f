set(classes
  vtkSLIMEGLRenderWindow
  vtkSLIMMapper
  vtkSLIMOpenGLProbe
  vtkSLIMRenderWindowFactory)

# GLSL sources are embedded at build time as C strings (vtk_encode_string).
set(shader_files
  glsl/vtkSLIMBillboardBound.glsl
  glsl/vtkSLIMBillboardGS.glsl
  glsl/vtkSLIMBillboardMath.glsl
  glsl/vtkSLIMBillboardVS.glsl
  glsl/vtkSLIMBlendFS.glsl
  glsl/vtkSLIMBlendMath.glsl
  glsl/vtkSLIMMathMacros.glsl
  glsl/vtkSLIMNearestHitFS.glsl
  glsl/vtkSLIMPeelMaskFS.glsl
  glsl/vtkSLIMProbeBlendFS.glsl
  glsl/vtkSLIMRefineFS.glsl
  glsl/vtkSLIMRayQuadric.glsl
  glsl/vtkSLIMRayQuadricMath.glsl
  glsl/vtkSLIMSharp.glsl
  glsl/vtkSLIMSharpMath.glsl
  glsl/vtkSLIMResolveDec.glsl
  glsl/vtkSLIMResolveDepthImpl.glsl
  glsl/vtkSLIMResolveModeImpl.glsl
  glsl/vtkSLIMResolveNormalImpl.glsl
  glsl/vtkSLIMResolvePositionImpl.glsl
  glsl/vtkSLIMResolveVS.glsl)

set(sources)
set(private_headers)
foreach (file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${file}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND sources "${source}")
  list(APPEND private_headers "${header}")
endforeach ()

# The mapper's parts: plain C++ classes, not wrapped (see vtkSLIMMapper.cxx).
set(mapper_parts
  vtkSLIMColorTable
  vtkSLIMDrawnNodes
  vtkSLIMFrameGeometry
  vtkSLIMNodeBuffers
  vtkSLIMPassTimers
  vtkSLIMPeelMask
  vtkSLIMRenderTargets
  vtkSLIMShaderSources
  vtkSLIMSurfaceBuffers)
foreach (part IN LISTS mapper_parts)
  list(APPEND sources "${part}.cxx")
  list(APPEND private_headers "${part}.h")
endforeach ()

vtk_module_add_module(SLIM::Rendering
  CLASSES         ${classes}
  SOURCES         ${sources}
  PRIVATE_HEADERS ${private_headers} vtkSLIMShaderMath.h)

# GLM (Debian: libglm-dev, header only) compiles the shared GLSL math as C++
# (vtkSLIMShaderMath.h: tests and tools of the build tree; the header is not installed).
vtk_module_find_package(PRIVATE PACKAGE glm)
vtk_module_link(SLIM::Rendering PUBLIC $<BUILD_INTERFACE:glm::glm>)

# The EGL window talks to libEGL directly; the factory checks the X connection itself.
vtk_module_find_package(PACKAGE OpenGL COMPONENTS EGL)
vtk_module_find_package(PACKAGE X11)
vtk_module_link(SLIM::Rendering PRIVATE OpenGL::EGL X11::X11)
