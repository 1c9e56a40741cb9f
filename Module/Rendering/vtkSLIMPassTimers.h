// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMPassTimers
 * @brief   GPU timing of vtkSLIMMapper's frames and passes (vtkOpenGLRenderTimer).
 *
 * The whole frame is timed with two vtkOpenGLRenderTimers used in turn, read when their
 * result is available (usually at the next frame), so that nothing waits; only a mapper's
 * first frame waits for its own time, so that TimeToDraw (what vtkLODProp3D and the
 * renderer's time allocation read) is never a placeholder.
 *
 * With pass measurement on, each pass is timed as well and, where the driver has
 * ARB_pipeline_statistics_query, its fragment-shader invocations are counted (a counter
 * vtkOpenGLRenderTimer does not offer); reading them waits for the GPU at the end of the
 * frame.
 *
 * @sa vtkSLIMMapper vtkOpenGLRenderTimer
 */
#ifndef vtkSLIMPassTimers_h
#define vtkSLIMPassTimers_h

#include "vtkOpenGLRenderTimer.h"   // for vtkOpenGLRenderTimer
#include "vtkSLIMRenderingModule.h" // For export macro
#include "vtkType.h"                // for vtkIdType

class VTKSLIMRENDERING_EXPORT vtkSLIMPassTimers
{
public:
  static constexpr int NumberOfPasses = 3;

  vtkSLIMPassTimers();
  ~vtkSLIMPassTimers();

  /** Start timing a frame; `measurePasses` also times each pass of it. */
  void BeginFrame(bool measurePasses);
  /** End the frame. Returns the GPU time of a recent frame (seconds), 0 if none yet. */
  double EndFrame();
  /** Stop timing a frame that was abandoned (nothing drawn). */
  void AbandonFrame();

  /** Bracket pass `pass` (0 .. NumberOfPasses - 1) when passes are measured. */
  void BeginPass(int pass);
  void EndPass(int pass);

  /** Of the last measured frame: milliseconds and fragments (-1: not available). */
  double GetPassTime(int pass) const;
  vtkIdType GetPassFragments(int pass) const;

  /** Delete the queries (the context must be current). */
  void ReleaseGraphicsResources();

private:
  vtkSLIMPassTimers(const vtkSLIMPassTimers&) = delete;
  void operator=(const vtkSLIMPassTimers&) = delete;

  void ReadFrameTimers();

  vtkOpenGLRenderTimer FrameTimer[2];
  bool FramePending[2] = { false, false };
  int FrameIndex = 0;
  double FrameTime = 0.0;

  bool MeasuringPasses = false;
  vtkOpenGLRenderTimer PassTimer[NumberOfPasses];
  unsigned int FragmentQueries[NumberOfPasses] = { 0, 0, 0 };
  double PassTime[NumberOfPasses] = { 0.0, 0.0, 0.0 };
  vtkIdType PassFragments[NumberOfPasses] = { -1, -1, -1 };
};

#endif
