// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkSLIMNode.h
 * @brief One SLIM node as a plain struct, for code that builds or edits trees in C++.
 *
 * The canonical storage is the vtkPolyData schema of vtkSLIMTree; this struct is the
 * exchange type of vtkSLIMTree::FromNodes()/ToNodes() (readers, the fitter).
 */
#ifndef vtkSLIMNode_h
#define vtkSLIMNode_h

#include "vtkType.h" // for vtkIdType

struct vtkSLIMNode
{
  double Center[3] = { 0.0, 0.0, 0.0 };
  double Radius = 0.0;               ///< support radius R (> 0)
  double Coefficients[10] = { 0.0 }; ///< quadric in local coordinates, see vtkSLIMQuadric.h
  vtkIdType Parent = -1;             ///< index of the parent node, -1 for a root
  double Error = 0.0;                ///< fitting error of the node (0 if unknown)
  /// Sharp nodes (vtkSLIMSharpFunction.h): 0 for one quadric, else the kind code of
  /// two or three quadrics combined by min/max; the second and third are in Extra.
  int Kind = 0;
  double Extra[20] = { 0.0 };
};

#endif
// VTK-HeaderTest-Exclude: vtkSLIMNode.h
