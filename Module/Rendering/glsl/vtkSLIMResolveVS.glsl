//VTK::System::Dec
// vtkSLIMResolveVS (pass 3): an attribute-less full-screen triangle from gl_VertexID.
// The fragment shader is VTK's polydata template with vtkSLIMMapper's replacements, so
// that colour, lighting and picking are VTK's own.

//VTK::CustomUniforms::Dec

//VTK::Picking::Dec

void main()
{
  vec2 corner = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID >> 1) * 4 - 1));
  gl_Position = vec4(corner, 0.0, 1.0);
  //VTK::Picking::Impl
}
