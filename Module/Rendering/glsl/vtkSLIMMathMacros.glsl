// vtkSLIMMathMacros: the GLSL meaning of the macros of the shared math files
// (vtkSLIM*Math.glsl), which compile both as GLSL and, through vtkSLIMShaderMath.h, as C++
// against GLM. Each of them starts with this file's tag; vtkSLIMShaderMath.h defines the
// C++ meaning (SLIM_OUT(T), SLIM_INOUT(T): T&, SLIM_INLINE: inline) and lists the rules of
// that subset.
#ifndef SLIM_OUT
#define SLIM_OUT(T) out T
#define SLIM_INOUT(T) inout T
#define SLIM_INLINE
#endif
