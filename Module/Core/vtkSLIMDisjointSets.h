// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkSLIMDisjointSets.h
 * @brief Union-find over ids 0..n-1 (header only), shared by normal estimation and the
 *        point-cloud reader's component labelling.
 *
 * Path halving; the smaller id becomes the root, so the labels do not depend on the order
 * of the unions (deterministic results for any thread schedule that feeds them).
 */
#ifndef vtkSLIMDisjointSets_h
#define vtkSLIMDisjointSets_h

#include "vtkType.h" // for vtkIdType

#include <algorithm> // for std::min
#include <numeric>   // for std::iota
#include <vector>    // for std::vector

struct vtkSLIMDisjointSets
{
  std::vector<vtkIdType> Parent;

  explicit vtkSLIMDisjointSets(vtkIdType n)
    : Parent(static_cast<size_t>(n))
  {
    std::iota(this->Parent.begin(), this->Parent.end(), vtkIdType(0));
  }

  vtkIdType Find(vtkIdType i)
  {
    while (this->Parent[i] != i)
    {
      this->Parent[i] = this->Parent[this->Parent[i]];
      i = this->Parent[i];
    }
    return i;
  }

  void Union(vtkIdType a, vtkIdType b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a != b)
    {
      this->Parent[std::max(a, b)] = std::min(a, b);
    }
  }
};

#endif
// VTK-HeaderTest-Exclude: vtkSLIMDisjointSets.h
