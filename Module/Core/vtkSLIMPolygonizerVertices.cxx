// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The last passes of vtkSLIMPolygonizer (vtkSLIMPolygonizerPasses.h, BuildMesh): the sparse
// edge-vertex table, then per vertex its position (Newton steps along the edge), normal
// (the blended gradient) and the proximity gate.
#include "vtkSLIMPolygonizerPasses.h"

#include "vtkSLIMBlendAccumulator.h"
#include "vtkSLIMQuadric.h"
#include "vtkSLIMSharpFunction.h"
#include "vtkSLIMSupportIndex.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace
{
using namespace vtkSLIMPolygonizerPasses;

/// The root s of qa s^2 + qb s + qc nearest to 0 with |s| <= reach, where the polynomial
/// rises when oriented (a surface facing +n); false if none.
bool NearestRoot(double qa, double qb, double qc, double reach, bool oriented, double& t)
{
  double roots[2];
  const int count = vtkSLIMQuadric::SolveQuadratic(qa, qb, qc, reach, roots);
  bool found = false;
  for (int r = 0; r < count; ++r)
  {
    const double s = roots[r];
    if (std::abs(s) <= reach * (1.0 + 1e-9) && (!oriented || qb + 2.0 * qa * s >= 0.0) &&
      (!found || std::abs(s) < std::abs(t)))
    {
      t = s;
      found = true;
    }
  }
  return found;
}

/// The root t of node's f(y + t n) nearest to 0 with |t| <= reach, facing +n when
/// oriented (the mapper's slimRootNear with the ray direction -n); false if none. A
/// sharp node's roots are those of its combined function (vtkSLIMSharp::IntersectRay),
/// searched on both sides of y.
bool RootNear(const vtkSLIMBlendNode& node,
  const double y[3],
  const double n[3],
  double reach,
  bool oriented,
  double& t)
{
  if (node.Sharp)
  {
    const int kind = static_cast<int>(node.Sharp[0]);
    const double* extra = node.Sharp + 1;
    const int count = vtkSLIMSharp::Count(kind);
    const double tMax = reach * (1.0 + 1e-9);
    // The ray polynomial of each function along +n; along -n it is (A, -B, C), exactly.
    double qa[3], qb[3], qc[3];
    for (int k = 0; k < count; ++k)
    {
      vtkSLIMQuadric::RayPolynomial(
        vtkSLIMSharp::Function(node.A, extra, k), y, n, qa[k], qb[k], qc[k]);
    }
    bool found = false;
    for (int side = 0; side < 2; ++side)
    {
      const double sign = side == 0 ? 1.0 : -1.0;
      const double d[3] = { sign * n[0], sign * n[1], sign * n[2] };
      // The first side includes 0; each side takes its nearest root that faces +n.
      double lo = side == 0 ? -1e-12 * reach : 0.0;
      // The roots on the combined surface in (lo, tMax), in the order
      // vtkSLIMSharp::IntersectRay meets them (which returns the smallest, the first on
      // ties): computed once for the tries below, which each call it did.
      double roots[6];
      int actives[6];
      int m = 0;
      for (int k = 0; k < count; ++k)
      {
        double r[2];
        const int nk = vtkSLIMQuadric::SolveQuadratic(qa[k], sign * qb[k], qc[k], reach, r);
        for (int i = 0; i < nk; ++i)
        {
          const double root = r[i];
          if (!(root > lo && root < tMax))
          {
            continue;
          }
          const double x[3] = { y[0] + root * d[0], y[1] + root * d[1], y[2] + root * d[2] };
          double v[3];
          for (int j = 0; j < count; ++j)
          {
            v[j] =
              j == k ? 0.0 : vtkSLIMQuadric::Evaluate(vtkSLIMSharp::Function(node.A, extra, j), x);
          }
          int active = 0;
          if (vtkSLIMSharp::Combine(kind, v, active) == 0.0)
          {
            roots[m] = root;
            actives[m] = k;
            ++m;
          }
        }
      }
      for (int tries = 0; tries < 6; ++tries)
      {
        int best = -1;
        for (int i = 0; i < m; ++i)
        {
          if (roots[i] > lo && (best < 0 || roots[i] < roots[best]))
          {
            best = i;
          }
        }
        if (best < 0)
        {
          break;
        }
        const double hit = roots[best];
        const double p[3] = { y[0] + hit * d[0], y[1] + hit * d[1], y[2] + hit * d[2] };
        double g[3];
        vtkSLIMQuadric::Gradient(vtkSLIMSharp::Function(node.A, extra, actives[best]), p, g);
        if (!oriented || g[0] * n[0] + g[1] * n[1] + g[2] * n[2] >= 0.0)
        {
          if (!found || hit < std::abs(t))
          {
            t = sign * hit;
            found = true;
          }
          break;
        }
        lo = hit;
      }
    }
    return found;
  }
  double qa, qb, qc;
  vtkSLIMQuadric::RayPolynomial(node.A, y, n, qa, qb, qc);
  return NearestRoot(qa, qb, qc, reach, oriented, t);
}

/// A node whose blend sphere holds a vertex x: what the normal's blend computed there,
/// which the gate reuses.
struct NearNode
{
  const vtkSLIMBlendNode* Node;
  double Y[3]; ///< x - centre
  double D2;   ///< |Y|^2
  double F;    ///< the node's function at x (the active one for a sharp node)
  double G[3]; ///< its gradient
  double T;    ///< gate pass 1: the root nearest x along n (when Hit)
  bool Hit;
};

/// The roots of a smooth node's f(y + t n) from the value and gradient at y (RootNear).
bool RootNearFrom(const NearNode& m, const double n[3], double reach, bool oriented, double& t)
{
  const double* a = m.Node->A;
  const double qa = a[0] * n[0] * n[0] + a[1] * n[1] * n[1] + a[2] * n[2] * n[2] +
    a[3] * n[0] * n[1] + a[4] * n[1] * n[2] + a[5] * n[2] * n[0];
  const double qb = m.G[0] * n[0] + m.G[1] * n[1] + m.G[2] * n[2];
  return NearestRoot(qa, qb, m.F, reach, oriented, t);
}

/**
 * The mapper's surface along the line x + t n, seen from +n (vtkSLIMMapper's passes 1
 * and 2 for that ray): pass 1 takes the node hit nearest the viewer among the nodes' own
 * zero sets inside their support spheres (within factor x R of x, facing the viewer when
 * oriented); pass 2 blends, with the weights at that hit P, the hits of the nodes whose
 * blend sphere holds P within factor x R of P. x passes when the blended point lies
 * within half the first node's reach of x: the mapper draws the surface there. On a
 * phantom sheet of F (where two quadrics extrapolated beyond their data blend to 0), the
 * nodes' own surfaces are far from x and the mapper draws them, not x.
 *
 * Pass 1 walks `near` (the nodes whose blend sphere holds x). When P is within a
 * twentieth of the smallest of their blend radii from x, pass 2 reuses their roots
 * (shifted to P) with the weights at P: a node whose sphere holds P but not x then
 * weighs less than 0.4% of a centre weight there. Farther, it queries the index at P.
 */
bool PassesGate(const vtkSLIMSupportIndex& index,
  std::vector<NearNode>& near,
  const double x[3],
  const double n[3],
  double factor,
  bool oriented)
{
  // Pass 1: the hit nearest the viewer (largest t).
  bool hit = false;
  bool inSupport = false;
  double tP = 0.0, reachP = 0.0, smallest = VTK_DOUBLE_MAX;
  for (NearNode& m : near)
  {
    m.Hit = false;
    const vtkSLIMBlendNode& node = *m.Node;
    smallest = std::min(smallest, node.S);
    const double r = index.GetRadius(node);
    inSupport = inSupport || m.D2 <= r * r;
    double t = 0.0;
    m.Hit = node.Sharp ? RootNear(node, m.Y, n, factor * r, oriented, t)
                       : RootNearFrom(m, n, factor * r, oriented, t);
    if (!m.Hit)
    {
      continue;
    }
    m.T = t;
    const double p[3] = { m.Y[0] + t * n[0], m.Y[1] + t * n[1], m.Y[2] + t * n[2] };
    if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] <= r * r && (!hit || std::abs(t) < std::abs(tP)))
    {
      hit = true;
      tP = t;
      reachP = factor * r;
    }
  }
  if (!hit || !inSupport)
  {
    return false;
  }
  // Pass 2: the blend of hits around P.
  const double P[3] = { x[0] + tP * n[0], x[1] + tP * n[1], x[2] + tP * n[2] };
  double sumW = 0.0, sumWS = 0.0;
  if (std::abs(tP) <= 0.05 * smallest)
  {
    for (const NearNode& m : near)
    {
      const double y[3] = { m.Y[0] + tP * n[0], m.Y[1] + tP * n[1], m.Y[2] + tP * n[2] };
      const double d2 = y[0] * y[0] + y[1] * y[1] + y[2] * y[2];
      const double reach = factor * index.GetRadius(*m.Node);
      if (m.Hit && d2 < m.Node->S2 && std::abs(m.T - tP) <= reach * (1.0 + 1e-9))
      {
        const double w = vtkSLIMQuadric::BSplineWeight(std::sqrt(d2), m.Node->S);
        sumW += w;
        sumWS += w * (m.T - tP);
      }
    }
  }
  else
  {
    index.ForEachCandidate(P,
      [&](const vtkSLIMBlendNode& node)
      {
        const double y[3] = { P[0] - node.C[0], P[1] - node.C[1], P[2] - node.C[2] };
        const double d2 = y[0] * y[0] + y[1] * y[1] + y[2] * y[2];
        if (!(d2 < node.S2))
        {
          return;
        }
        const double w = vtkSLIMQuadric::BSplineWeight(std::sqrt(d2), node.S);
        double s;
        if (w > 0.0 && RootNear(node, y, n, factor * index.GetRadius(node), oriented, s))
        {
          sumW += w;
          sumWS += w * s;
        }
      });
  }
  // P itself contributes (its node's root is 0 at P), so sumW > 0.
  const double offset = sumW > 0.0 ? tP + sumWS / sumW : tP;
  return std::abs(offset) <= 0.5 * reachP;
}

/// Vertex positions (zero of F on the edge), normals and the gate. One index query per
/// vertex gathers the nodes whose blend sphere holds its first estimate; the vertex then
/// moves by a small fraction of a voxel along the edge (a node whose sphere it enters on
/// the way weighs about (move / blend radius)^2 of a centre weight there, negligible),
/// and everything else is computed from that list.
struct PlaceVertices
{
  const vtkSLIMSupportIndex& Index;
  const Grid& G;
  const std::vector<EdgeVertex>& Edges;
  bool Gate;
  double Factor;
  bool Oriented;
  float* Points;
  float* Normals;
  std::vector<unsigned char>& Keep;
  const BlockNodeLists* BlockLists;
  /// A node whose blend sphere holds a vertex's first estimate, with k = 1.5 / s.
  struct Candidate
  {
    const vtkSLIMBlendNode* Node;
    double K;
  };
  struct Scratch
  {
    std::vector<Candidate> Candidates;
    std::vector<NearNode> Near;
  };
  vtkSMPThreadLocal<Scratch> Lists;

  PlaceVertices(const vtkSLIMSupportIndex& index,
    const Grid& g,
    const std::vector<EdgeVertex>& edges,
    bool gate,
    double factor,
    bool oriented,
    Mesh& mesh,
    const BlockNodeLists* lists)
    : Index(index)
    , G(g)
    , Edges(edges)
    , Gate(gate)
    , Factor(factor)
    , Oriented(oriented)
    , Points(mesh.Points.data())
    , Normals(mesh.Normals.data())
    , Keep(mesh.Keep)
    , BlockLists(lists)
  {
  }
  void Initialize() {}
  void Reduce() {}

  /// The blend at x over the candidates: the records of the nodes whose sphere holds x
  /// (near, written in place), the weight sum w, the blended gradient sum g (not
  /// normalized), F (in `value`); returns the exact derivative of F along the axis. The
  /// weight and its derivative are vtkSLIMQuadric's B-spline with the candidate's scale
  /// k = 1.5 / s (BSplineWeightWithScale, BSplineWeightDerivativeOverDWithScale).
  static double Blend(const std::vector<Candidate>& candidates,
    const double x[3],
    int axis,
    std::vector<NearNode>& near,
    double& w,
    double g[3],
    double& value)
  {
    near.resize(candidates.size());
    NearNode* out = near.data();
    w = 0.0;
    g[0] = g[1] = g[2] = 0.0;
    double fw = 0.0, dw = 0.0, dfw = 0.0;
    for (const Candidate& c : candidates)
    {
      NearNode& m = *out;
      const vtkSLIMBlendNode* node = c.Node;
      m.Node = node;
      for (int d = 0; d < 3; ++d)
      {
        m.Y[d] = x[d] - node->C[d];
      }
      m.D2 = m.Y[0] * m.Y[0] + m.Y[1] * m.Y[1] + m.Y[2] * m.Y[2];
      if (!(m.D2 < node->S2))
      {
        continue;
      }
      const double dist = std::sqrt(m.D2);
      const double wi = vtkSLIMQuadric::BSplineWeightWithScale(dist, c.K);
      if (!(wi > 0.0))
      {
        continue;
      }
      if (node->Sharp)
      {
        m.F = vtkSLIMSharp::EvaluateWithGradient(
          static_cast<int>(node->Sharp[0]), node->A, node->Sharp + 1, m.Y, m.G);
      }
      else
      {
        m.F = vtkSLIMQuadric::Evaluate(node->A, m.Y);
        vtkSLIMQuadric::Gradient(node->A, m.Y, m.G);
      }
      const double dwi =
        vtkSLIMQuadric::BSplineWeightDerivativeOverDWithScale(dist, c.K) * m.Y[axis];
      w += wi;
      fw += wi * m.F;
      dw += dwi;
      dfw += dwi * m.F;
      for (int d = 0; d < 3; ++d)
      {
        g[d] += wi * m.G[d];
      }
      ++out;
    }
    near.resize(static_cast<size_t>(out - near.data()));
    if (!(w > 0.0))
    {
      value = 0.0;
      return 0.0;
    }
    value = fw / w;
    return (g[axis] + dfw - value * dw) / w;
  }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    Scratch& scratch = this->Lists.Local();
    std::vector<Candidate>& candidates = scratch.Candidates;
    std::vector<NearNode>& near = scratch.Near;
    std::uint64_t listKey = ~std::uint64_t(0);
    const NodeList* list = nullptr;
    for (vtkIdType v = begin; v < end; ++v)
    {
      const EdgeVertex& e = this->Edges[v];
      std::int64_t ijk[3];
      int axis;
      DecodeEdgeKey(e.Key, ijk, axis);
      double x[3];
      for (int d = 0; d < 3; ++d)
      {
        x[d] = this->G.Origin[d] + ijk[d] * this->G.H;
      }
      const double x0 = x[axis];
      // From linear interpolation, Newton steps along the edge on the exact derivative of
      // F, kept inside the bracket [t0, t1] (regula falsi with the Illinois rule
      // otherwise), until a step is below 1e-3 voxel (one or two on smooth surfaces), at most
      // eight (creases). The normal and the gate's records are those of the last
      // evaluation, at most 1e-3 voxel from the vertex.
      double t0 = 0.0, t1 = 1.0, f0 = e.F0, f1 = e.F1;
      double t = f0 / (f0 - f1);
      x[axis] = x0 + t * this->G.H;
      candidates.clear();
      // The nodes of the edge's block (the edge lies in its box; consecutive edges share
      // blocks), else an index query.
      if (this->BlockLists)
      {
        const std::uint64_t key =
          PackIndex(ijk[0] / BlockCells, ijk[1] / BlockCells, ijk[2] / BlockCells);
        if (key != listKey)
        {
          listKey = key;
          list = this->BlockLists->Find(key);
        }
      }
      if (list)
      {
        list->ForEachContaining(x,
          [&candidates](const vtkSLIMBlendNode& node, double k) {
            candidates.push_back(Candidate{ &node, k });
          });
      }
      else
      {
        this->Index.ForEachCandidate(x,
          [&candidates, &x](const vtkSLIMBlendNode& node)
          {
            const double y[3] = { x[0] - node.C[0], x[1] - node.C[1], x[2] - node.C[2] };
            if (y[0] * y[0] + y[1] * y[1] + y[2] * y[2] < node.S2)
            {
              candidates.push_back(Candidate{ &node, 1.5 / node.S });
            }
          });
      }
      int side = -1;
      double w = 0.0, g[3] = { 0.0, 0.0, 0.0 };
      double at[3] = { x[0], x[1], x[2] };
      for (int it = 0; it < 8 && !candidates.empty(); ++it)
      {
        double f = 0.0;
        const double slope = Blend(candidates, x, axis, near, w, g, f);
        std::copy_n(x, 3, at);
        if (!(w > 0.0))
        {
          break;
        }
        if (f == 0.0)
        {
          break;
        }
        // The bracket; the Illinois rule halves the value kept at the end that stays.
        if ((f < 0.0) == (f0 < 0.0))
        {
          t0 = t;
          f0 = f;
          f1 *= side == 1 ? 0.5 : 1.0;
          side = 1;
        }
        else
        {
          t1 = t;
          f1 = f;
          f0 *= side == 0 ? 0.5 : 1.0;
          side = 0;
        }
        const double newton = t - f / (slope * this->G.H);
        const double next = newton > t0 && newton < t1 ? newton : t0 + (t1 - t0) * f0 / (f0 - f1);
        const double step = next - t;
        t = next;
        x[axis] = x0 + t * this->G.H;
        if (std::abs(step) < 1e-3)
        {
          break;
        }
      }
      double len = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      if (!(w > 0.0) || !(len > 0.0))
      {
        // A degenerate gradient: the edge direction, towards the positive end.
        g[0] = g[1] = g[2] = 0.0;
        g[axis] = e.F1 > e.F0 ? 1.0 : -1.0;
        len = 1.0;
      }
      for (int d = 0; d < 3; ++d)
      {
        g[d] /= len;
        this->Points[3 * v + d] = static_cast<float>(x[d]);
        this->Normals[3 * v + d] = static_cast<float>(g[d]);
      }
      // Only where the blend is defined, and (with the gate) where the mapper draws.
      this->Keep[v] = w > 0.0 &&
          (!this->Gate || PassesGate(this->Index, near, at, g, this->Factor, this->Oriented))
        ? 1
        : 0;
    }
  }
};
} // namespace

//------------------------------------------------------------------------------
bool vtkSLIMPolygonizerPasses::BuildMesh(const vtkSLIMSupportIndex& index,
  const Grid& grid,
  std::vector<CellsResult>& results,
  bool gate,
  double proximityFactor,
  bool oriented,
  const Progress& progress,
  double from,
  Mesh& mesh,
  const BlockNodeLists* lists)
{
  const vtkIdType numResults = static_cast<vtkIdType>(results.size());
  // The sparse edge-vertex table: every crossing edge once, sorted by key.
  std::vector<vtkIdType> edgeOffsets(results.size() + 1, 0);
  std::vector<vtkIdType> cornerOffsets(results.size() + 1, 0);
  for (size_t b = 0; b < results.size(); ++b)
  {
    edgeOffsets[b + 1] = edgeOffsets[b] + static_cast<vtkIdType>(results[b].Edges.size());
    cornerOffsets[b + 1] = cornerOffsets[b] + static_cast<vtkIdType>(results[b].Corners.size());
  }
  std::vector<EdgeVertex> edges(static_cast<size_t>(edgeOffsets.back()));
  vtkSLIMPolygonizerPasses::For(0,
    numResults,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType b = begin; b < end; ++b)
      {
        std::copy(results[b].Edges.begin(), results[b].Edges.end(), edges.begin() + edgeOffsets[b]);
        std::vector<EdgeVertex>().swap(results[b].Edges);
      }
    });
  const auto byKey = [](const EdgeVertex& l, const EdgeVertex& r) { return l.Key < r.Key; };
  vtkSLIMPolygonizerPasses::Sort(edges.begin(), edges.end(), byKey);
  edges.erase(std::unique(edges.begin(),
                edges.end(),
                [](const EdgeVertex& l, const EdgeVertex& r) { return l.Key == r.Key; }),
    edges.end());
  const vtkIdType numEdges = static_cast<vtkIdType>(edges.size());
  std::vector<vtkIdType>& corners = mesh.Corners;
  corners.assign(static_cast<size_t>(cornerOffsets.back()), 0);
  vtkSLIMPolygonizerPasses::For(0,
    numResults,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType b = begin; b < end; ++b)
      {
        vtkIdType* out = corners.data() + cornerOffsets[b];
        for (std::uint64_t key : results[b].Corners)
        {
          const auto it =
            std::lower_bound(edges.begin(), edges.end(), EdgeVertex{ key, 0.0, 0.0 }, byKey);
          *out++ = static_cast<vtkIdType>(it - edges.begin());
        }
        std::vector<std::uint64_t>().swap(results[b].Corners);
      }
    });
  std::vector<CellsResult>().swap(results);
  if (!progress(from + 0.1 * (1.0 - from)))
  {
    return false;
  }

  // Vertices, normals and the gate, in batches for progress and abort.
  mesh.Points.assign(3 * static_cast<size_t>(numEdges), 0.0f);
  mesh.Normals.assign(3 * static_cast<size_t>(numEdges), 0.0f);
  mesh.Keep.assign(static_cast<size_t>(numEdges), 0);
  PlaceVertices place(index, grid, edges, gate, proximityFactor, oriented, mesh, lists);
  const vtkIdType batch = std::max<vtkIdType>(4096, numEdges / 20);
  for (vtkIdType v = 0; v < numEdges; v += batch)
  {
    vtkSLIMPolygonizerPasses::For(v, std::min(numEdges, v + batch), place);
    const double done = static_cast<double>(std::min(numEdges, v + batch)) / numEdges;
    if (!progress(from + (0.1 + 0.9 * done) * (1.0 - from)))
    {
      return false;
    }
  }
  return true;
}
