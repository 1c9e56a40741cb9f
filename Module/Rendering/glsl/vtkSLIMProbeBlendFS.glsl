//VTK::System::Dec
// vtkSLIMOpenGLProbe: writes known float values to two draw buffers so that additive
// blending into RGBA32F targets can be checked by reading them back.
// Inputs: texCoord (vtkOpenGLQuadHelper's default vertex shader, in [0,1]).
// Outputs: gl_FragData[0] = (1.5, -2, 1000, 0.25), gl_FragData[1] = (3, 4, -5, 0.5).

in vec2 texCoord;

//VTK::Output::Dec

void main()
{
  // step() keeps texCoord alive so the linker does not drop the attribute.
  float k = step(-1.0, texCoord.x);
  gl_FragData[0] = k * vec4(1.5, -2.0, 1000.0, 0.25);
  gl_FragData[1] = k * vec4(3.0, 4.0, -5.0, 0.5);
}
