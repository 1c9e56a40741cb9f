// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Colouring a SLIM surface by a per-node array (ScalarVisibility, a lookup table): a value
// that grows with x makes the left of a torus the table's low colour and its right the
// high colour, blended smoothly between; ScalarVisibility off gives the property's colour
// again; the mapper's ScalarRange and the magnitude of a 3-component array are honoured;
// both blends colour alike; the default lookup table works without a call to Build().
#include "vtkSLIMMapper.h"

#include "slimSyntheticTrees.h"
#include "slimTestRendering.h"
#include "slimTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDoubleArray.h"
#include "vtkLookupTable.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

#include <iostream>

namespace
{
using slimtest::Expect;
const unsigned char Background[3] = { 0, 0, 0 };

// Mean red and blue of the covered pixels in the left and right thirds of the image.
void Sides(vtkImageData* image, double left[2], double right[2])
{
  auto* p = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int* dims = image->GetDimensions();
  double sums[2][2] = { { 0, 0 }, { 0, 0 } };
  int counts[2] = { 0, 0 };
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      const vtkIdType i = static_cast<vtkIdType>(y) * dims[0] + x;
      const int r = p->GetTypedComponent(i, 0), g = p->GetTypedComponent(i, 1),
                b = p->GetTypedComponent(i, 2);
      if (r + g + b < 30)
      {
        continue;
      }
      const int side = x < dims[0] / 3 ? 0 : (x >= 2 * dims[0] / 3 ? 1 : -1);
      if (side < 0)
      {
        continue;
      }
      // Chromaticity: shading scales all channels alike.
      sums[side][0] += double(r) / (r + g + b);
      sums[side][1] += double(b) / (r + g + b);
      ++counts[side];
    }
  }
  for (int k = 0; k < 2; ++k)
  {
    left[k] = counts[0] ? sums[0][k] / counts[0] : 0.0;
    right[k] = counts[1] ? sums[1][k] / counts[1] : 0.0;
  }
}
} // namespace

int TestSLIMMapperScalarColors(int, char*[])
{
  slimtest::Verbose() = true; // "ok: ..." for every check
  auto renWin = slimtest::MakeWindow(300, 200);
  if (!renWin)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkRenderer> renderer;
  renWin->AddRenderer(renderer);
  vtkSmartPointer<vtkPolyData> tree = slimtest::TorusPatchTree(1.0, 0.35, 48, 16, 1, 1);
  // A value per node growing with x, and a 3-component array whose magnitude does.
  vtkNew<vtkDoubleArray> along;
  along->SetName("AlongX");
  vtkNew<vtkDoubleArray> vectors;
  vectors->SetName("Vectors");
  vectors->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < tree->GetNumberOfPoints(); ++i)
  {
    double p[3];
    tree->GetPoint(i, p);
    along->InsertNextValue(p[0]);
    const double m = p[0] + 1.5; // 0.15 .. 2.85
    vectors->InsertNextTuple3(0.6 * m, 0.8 * m, 0.0);
  }
  tree->GetPointData()->AddArray(along);
  tree->GetPointData()->AddArray(vectors);

  vtkNew<vtkSLIMMapper> mapper;
  mapper->SetInputData(tree);
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.0, 0.6667); // red (low) to blue (high)
  lut->Build();
  mapper->SetLookupTable(lut);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.2, 0.9, 0.2); // green: not a colour of the table's ends
  renderer->AddActor(actor);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(70);
  renderer->ResetCameraClippingRange();

  // The property's colour.
  renWin->Render();
  double left[2], right[2];
  Sides(slimtest::Grab(renWin), left, right);
  Expect(left[0] < 0.3 && right[0] < 0.3, "no scalar colouring: the property's green");

  // Coloured by AlongX over [-1.35, 1.35].
  mapper->ScalarVisibilityOn();
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("AlongX");
  mapper->SetScalarRange(-1.35, 1.35);
  renWin->Render();
  auto hits = slimtest::Grab(renWin);
  Sides(hits, left, right);
  std::cout << "AlongX: left red " << left[0] << " blue " << left[1] << ", right red " << right[0]
            << " blue " << right[1] << "\n";
  Expect(left[0] > 0.6 && right[1] > 0.6, "low values red (left), high values blue (right)");
  Expect(slimtest::CountNot(hits, Background, 10) > 5000, "the coloured surface is drawn");

  // The range decides: a range far above every value makes the whole surface red.
  mapper->SetScalarRange(10.0, 20.0);
  renWin->Render();
  Sides(slimtest::Grab(renWin), left, right);
  Expect(left[0] > 0.6 && right[0] > 0.6, "values below the range: the low colour everywhere");
  mapper->SetScalarRange(-1.35, 1.35);

  // The function blend colours alike.
  mapper->SetBlendModeToFunctions();
  renWin->Render();
  auto functions = slimtest::Grab(renWin);
  Sides(functions, left, right);
  Expect(left[0] > 0.6 && right[1] > 0.6, "the function blend: the same colouring");
  mapper->SetBlendModeToHits();

  // The magnitude of a 3-component array, over [0.15, 2.85].
  mapper->SelectColorArray("Vectors");
  lut->SetVectorModeToMagnitude();
  mapper->SetScalarRange(0.15, 2.85);
  renWin->Render();
  Sides(slimtest::Grab(renWin), left, right);
  Expect(left[0] > 0.6 && right[1] > 0.6, "the magnitude of a vector array");

  // Back to the property's colour.
  mapper->ScalarVisibilityOff();
  renWin->Render();
  Sides(slimtest::Grab(renWin), left, right);
  Expect(left[0] < 0.3 && right[0] < 0.3, "ScalarVisibility off again: green");

  // The mapper's default lookup table (built on first use, red to blue), no call here.
  vtkNew<vtkSLIMMapper> plain;
  plain->SetInputData(tree);
  plain->ScalarVisibilityOn();
  plain->SetScalarModeToUsePointFieldData();
  plain->SelectColorArray("AlongX");
  plain->SetScalarRange(-1.35, 1.35);
  actor->SetMapper(plain);
  renWin->Render();
  Sides(slimtest::Grab(renWin), left, right);
  Expect(left[0] > 0.6 && right[1] > 0.6, "the default lookup table: red (low) to blue (high)");
  return slimtest::ExitCode();
}
