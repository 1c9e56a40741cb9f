// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMCompositeMapper
 * @brief   Draws every SLIM tree leaf of ParaView's composite data with a vtkSLIMMapper.
 *
 * ParaView's geometry representation hands its mapper a composite dataset (a multiblock of
 * the pieces this rank holds). This mapper keeps one vtkSLIMMapper per polydata leaf, gives it
 * the leaf, its own settings (display, blend and cut; the colouring of vtkMapper: scalar
 * visibility, mode, array, lookup table, range) and renders it unchanged.
 *
 * A leaf that is a piece of a partitioned tree (vtkSLIMTreePartition's `SLIMRegionBounds`,
 * more than one piece) is clipped to its region when ClipToRegion is on (default): the SLIM
 * mapper draws into an own framebuffer (colour and a float depth), and a full-screen pass
 * copies to the bound framebuffer, with its depth, only the pixels whose surface point
 * (unprojected from the depth) lies in the region grown by `SLIMRegionMargin` (a box in the
 * frame `SLIMRegionFrame`, the world's axes by default). Inside its
 * region a piece's blend is the whole tree's (its ghosts), outside it lacks neighbours; the
 * clipped pieces tile the surface and IceT's depth compositing joins them without a seam.
 * The copy keeps the depth test, so the surface still composites with other geometry.
 *
 * Statistics sum over the leaves of the last frame. With the environment variable
 * SLIM_PARAVIEW_STATS set to a path prefix, each rank appends one JSON line per frame to
 * PREFIX.RANK: leaves, nodes (and ghosts) held, nodes drawn, the CPU milliseconds of the
 * frame's draws, and the passes' times and fragments (MeasurePasses); the benchmark reads them.
 *
 * @sa vtkSLIMMapper vtkSLIMTreePartition vtkSLIMSurfaceRepresentation
 */
#ifndef vtkSLIMCompositeMapper_h
#define vtkSLIMCompositeMapper_h

#include "vtkCompositePolyDataMapper2.h"
#include "vtkSLIMParaViewModule.h" // For export macro

#include <memory> // for std::unique_ptr

class vtkSLIMMapper;

class VTKSLIMPARAVIEW_EXPORT vtkSLIMCompositeMapper : public vtkCompositePolyDataMapper2
{
public:
  static vtkSLIMCompositeMapper* New();
  vtkTypeMacro(vtkSLIMCompositeMapper, vtkCompositePolyDataMapper2);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Forwarded to each leaf's vtkSLIMMapper (see its documentation). */
  vtkSetClampMacro(DisplayMode, int, 0, 7);
  vtkGetMacro(DisplayMode, int);
  vtkSetClampMacro(BlendMode, int, 0, 1);
  vtkGetMacro(BlendMode, int);
  vtkSetClampMacro(BlendRadiusFactor, double, 1.0, 4.0);
  vtkGetMacro(BlendRadiusFactor, double);
  vtkSetClampMacro(HitsBlendGate, double, 0.0, 10.0);
  vtkGetMacro(HitsBlendGate, double);
  vtkSetMacro(MeasurePasses, bool);
  vtkGetMacro(MeasurePasses, bool);
  ///@}

  ///@{
  /**
   * The leaves' tree cut (vtkSLIMTreeCut): mode (LEAVES 0, LEVEL 1, ERROR_THRESHOLD 2,
   * SCREEN_RADIUS 3, SCREEN_ERROR 4) and threshold: the level for LEVEL, the error for
   * ERROR_THRESHOLD, the pixel radius for the screen modes.
   */
  vtkSetClampMacro(CutMode, int, 0, 4);
  vtkGetMacro(CutMode, int);
  vtkSetClampMacro(CutThreshold, double, 0.0, 1e6);
  vtkGetMacro(CutThreshold, double);
  ///@}

  ///@{
  /** Clip the pieces of a partitioned tree to their regions (default on). */
  vtkSetMacro(ClipToRegion, bool);
  vtkGetMacro(ClipToRegion, bool);
  vtkBooleanMacro(ClipToRegion, bool);
  ///@}

  ///@{
  /** The last frame, summed over the leaves: nodes drawn, and (MeasurePasses on) the three
   * passes' milliseconds and fragments (vtkSLIMMapper::Passes; -1: not measured). */
  vtkGetMacro(NumberOfDrawnNodes, vtkIdType);
  vtkGetMacro(NumberOfLeaves, int);
  double GetPassTime(int pass) const;
  vtkIdType GetPassFragments(int pass) const;
  ///@}

  void Render(vtkRenderer* ren, vtkActor* act) override;
  void ReleaseGraphicsResources(vtkWindow* win) override;
  bool HasOpaqueGeometry() override { return true; }
  bool HasTranslucentPolygonalGeometry() override { return false; }

protected:
  vtkSLIMCompositeMapper();
  ~vtkSLIMCompositeMapper() override;

  void ComputeBounds() override;

  int DisplayMode = 0;
  int BlendMode = 0;
  double BlendRadiusFactor = 1.5;
  double HitsBlendGate = 0.0;
  bool MeasurePasses = false;
  int CutMode = 0;
  double CutThreshold = 2.0;
  bool ClipToRegion = true;
  vtkIdType NumberOfDrawnNodes = 0;
  int NumberOfLeaves = 0;

private:
  vtkSLIMCompositeMapper(const vtkSLIMCompositeMapper&) = delete;
  void operator=(const vtkSLIMCompositeMapper&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;

  int SyncLeaves(); // a configured vtkSLIMMapper per tree leaf; returns their number
  void Configure(vtkSLIMMapper* mapper);
  void WriteStatistics(const char* prefix, double milliseconds);
};

#endif
