// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMBlendAccumulator
 * @brief   The partition-of-unity sums over the nodes that contain a point: the CPU
 *          mirror of the mapper's blend pass (glsl/vtkSLIMBlendFS.glsl).
 *
 * Private to SLIM::Core (not installed, not wrapped). Each node i whose blend sphere
 * (radius s_i) contains x adds, with w_i = vtkSLIMQuadric::BSplineWeight(|x - c_i|, s_i),
 *
 *   sum w_i,  sum w_i f_i,  sum w_i grad f_i  (Blended, Exact),
 *   sum grad w_i,  sum f_i grad w_i           (Exact),
 *
 * f_i the node quadric in coordinates local to c_i. vtkSLIMImplicitFunction feeds it the
 * nodes of its spatial index (vtkSLIMSupportIndex), vtkSLIMRayCaster the supports active
 * on a ray step, vtkSLIMFitter the leaves over each input point (its blended error); all
 * then read F and its gradients with the methods below.
 *
 * @sa vtkSLIMImplicitFunction vtkSLIMRayCaster vtkSLIMSupportIndex
 */
#ifndef vtkSLIMBlendAccumulator_h
#define vtkSLIMBlendAccumulator_h

#include "vtkSLIMQuadric.h"
#include "vtkSLIMSharpFunction.h"

#include <cmath> // for std::sqrt

/// A selected node: support sphere (the hot data of a query, first), blend radius and
/// polynomial; two cache lines. Sharp nodes (vtkSLIMSharpFunction.h) point to their
/// kind and extra quadrics, stored by the owner (vtkSLIMSupportIndex).
struct alignas(64) vtkSLIMBlendNode
{
  double C[3]; ///< centre
  double S2;   ///< squared blend radius
  double S;    ///< blend radius
  double A[10];
  /// nullptr for one quadric, else [kind, the 20 extra coefficients]
  const double* Sharp = nullptr;
};

struct vtkSLIMBlendAccumulator
{
  /// Which sums Add() accumulates.
  enum class Terms
  {
    Value,
    Blended, ///< value and sum w grad f
    Exact    ///< value, sum w grad f and the grad w terms
  };

  double W = 0.0;
  double FW = 0.0;
  double G[3] = { 0.0, 0.0, 0.0 };
  double DW[3] = { 0.0, 0.0, 0.0 };
  double DFW[3] = { 0.0, 0.0, 0.0 };

  /// Add node p at x; nothing when x is not inside its blend sphere.
  template<Terms terms>
  void Add(const vtkSLIMBlendNode& p, const double x[3])
  {
    if (p.Sharp)
    {
      this->Add<terms>(p.C, p.S, p.S2, p.A, x, static_cast<int>(p.Sharp[0]), p.Sharp + 1);
    }
    else
    {
      this->Add<terms>(p.C, p.S, p.S2, p.A, x);
    }
  }

  /// The same for a node of centre c, blend radius s (s2 = s * s) and quadric a; with
  /// kind != 0, a sharp node whose further quadrics are in `extra`.
  template<Terms terms>
  void Add(const double c[3],
    double s,
    double s2,
    const double a[10],
    const double x[3],
    int kind = 0,
    const double* extra = nullptr)
  {
    const double y[3] = { x[0] - c[0], x[1] - c[1], x[2] - c[2] };
    const double d2 = y[0] * y[0] + y[1] * y[1] + y[2] * y[2];
    if (!(d2 < s2))
    {
      return;
    }
    const double d = std::sqrt(d2);
    const double w = vtkSLIMQuadric::BSplineWeight(d, s);
    if (!(w > 0.0))
    {
      return;
    }
    int active = 0;
    const double f = kind == 0 ? vtkSLIMQuadric::Evaluate(a, y)
                               : vtkSLIMSharp::Evaluate(kind, a, extra, y, active);
    this->W += w;
    this->FW += w * f;
    if (terms != Terms::Value)
    {
      double g[3];
      vtkSLIMQuadric::Gradient(vtkSLIMSharp::Function(a, extra, active), y, g);
      this->G[0] += w * g[0];
      this->G[1] += w * g[1];
      this->G[2] += w * g[2];
    }
    if (terms == Terms::Exact)
    {
      const double dw = vtkSLIMQuadric::BSplineWeightDerivativeOverD(d, s);
      for (int k = 0; k < 3; ++k)
      {
        this->DW[k] += dw * y[k];
        this->DFW[k] += dw * f * y[k];
      }
    }
  }

  /// Whether some node contains the point (F is defined).
  bool Inside() const { return this->W > 0.0; }

  /// F = sum w f / sum w (call when Inside()).
  double Value() const { return this->FW / this->W; }

  /// The blended gradient sum w grad f / sum w (Blended or Exact; call when Inside()).
  void BlendedGradient(double g[3]) const
  {
    for (int k = 0; k < 3; ++k)
    {
      g[k] = this->G[k] / this->W;
    }
  }

  /// The exact gradient of F, given value = Value() (Exact; call when Inside()).
  void ExactGradient(double value, double g[3]) const
  {
    for (int k = 0; k < 3; ++k)
    {
      g[k] = (this->G[k] + this->DFW[k] - value * this->DW[k]) / this->W;
    }
  }
};

#endif
