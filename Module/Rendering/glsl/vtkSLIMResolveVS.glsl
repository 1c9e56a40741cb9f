//VTK::System::Dec
// vtkSLIMResolveVS (pass 3): an attribute-less rectangle from gl_VertexID (a triangle
// strip of four), slimResolveRect in NDC (x0, y0, x1, y1): the screen bound of the drawn
// nodes' spheres, so that pixels no node can reach cost nothing. The fragment shader is
// VTK's polydata template with vtkSLIMMapper's replacements, so that colour, lighting
// and picking are VTK's own.

uniform vec4 slimResolveRect;

//VTK::CustomUniforms::Dec

//VTK::Picking::Dec

void main()
{
  vec2 corner = vec2((gl_VertexID & 1) != 0 ? slimResolveRect.z : slimResolveRect.x,
    (gl_VertexID & 2) != 0 ? slimResolveRect.w : slimResolveRect.y);
  gl_Position = vec4(corner, 0.0, 1.0);
  //VTK::Picking::Impl
}
