//VTK::System::Dec
// vtkSLIMBillboardVS: one vertex per SLIM node, drawn as GL_POINTS through an index list;
// passes the node's data to vtkSLIMBillboardGS. gl_VertexID is the node id (the index
// fetched from the element buffer).
//
// Inputs (per node, vtkSLIMMapper::BuildBufferObjects):
//   vertexMC  node centre in model coordinates minus the mapper's shift (xyz)
//   radiusMC  support radius R
//   coefA     a0 a1 a2 a3   (x^2, y^2, z^2, xy)
//   coefB     a4 a5 a6 a7   (yz, zx, x, y)
//   coefC     a8 a9         (z, 1)
//   levelMC   depth of the node in the tree

in vec4 vertexMC;
in float radiusMC;
in vec4 coefA;
in vec4 coefB;
in vec2 coefC;
in float levelMC;

out vec4 centerMCVSOutput; // xyz centre, w radius
out vec4 coefAVSOutput;
out vec4 coefBVSOutput;
out vec2 coefCVSOutput;
out vec2 nodeVSOutput; // node id, level

void main()
{
  centerMCVSOutput = vec4(vertexMC.xyz, radiusMC);
  coefAVSOutput = coefA;
  coefBVSOutput = coefB;
  coefCVSOutput = coefC;
  nodeVSOutput = vec2(float(gl_VertexID), levelMC);
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
