// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMPassTimers.h"

#include "vtk_glew.h"

//------------------------------------------------------------------------------
vtkSLIMPassTimers::vtkSLIMPassTimers() = default;

//------------------------------------------------------------------------------
vtkSLIMPassTimers::~vtkSLIMPassTimers() = default;

//------------------------------------------------------------------------------
void vtkSLIMPassTimers::ReadFrameTimers()
{
  // The older timer first, so that the newer result wins.
  for (int k : { this->FrameIndex, 1 - this->FrameIndex })
  {
    if (this->FramePending[k] && this->FrameTimer[k].Ready())
    {
      this->FrameTime = this->FrameTimer[k].GetElapsedSeconds();
      this->FramePending[k] = false;
    }
  }
}

//------------------------------------------------------------------------------
void vtkSLIMPassTimers::BeginFrame(bool measurePasses)
{
  this->ReadFrameTimers();
  // A timer two frames old that is still not ready is dropped rather than waited for.
  this->FramePending[this->FrameIndex] = false;
  this->FrameTimer[this->FrameIndex].Start();
  this->MeasuringPasses = measurePasses;
  if (measurePasses && !this->FragmentQueries[0] && GLEW_ARB_pipeline_statistics_query)
  {
    glGenQueries(NumberOfPasses, this->FragmentQueries);
  }
}

//------------------------------------------------------------------------------
void vtkSLIMPassTimers::AbandonFrame()
{
  this->FrameTimer[this->FrameIndex].Reset();
  this->MeasuringPasses = false;
}

//------------------------------------------------------------------------------
double vtkSLIMPassTimers::EndFrame()
{
  vtkOpenGLRenderTimer& timer = this->FrameTimer[this->FrameIndex];
  timer.Stop();
  if (this->FrameTime <= 0.0 || this->MeasuringPasses)
  {
    // No earlier frame to report (or the passes are read now anyway): wait for this one.
    glFinish();
  }
  if (this->FrameTime <= 0.0 && timer.Ready())
  {
    this->FrameTime = timer.GetElapsedSeconds();
  }
  else
  {
    this->FramePending[this->FrameIndex] = true;
    this->FrameIndex = 1 - this->FrameIndex;
  }
  if (this->MeasuringPasses)
  {
    for (int pass = 0; pass < NumberOfPasses; ++pass)
    {
      this->PassTime[pass] = this->PassTimer[pass].GetElapsedMilliseconds();
      this->PassFragments[pass] = -1;
      if (this->FragmentQueries[0])
      {
        GLuint64 count = 0;
        glGetQueryObjectui64v(this->FragmentQueries[pass], GL_QUERY_RESULT, &count);
        this->PassFragments[pass] = static_cast<vtkIdType>(count);
      }
    }
  }
  return this->FrameTime;
}

//------------------------------------------------------------------------------
void vtkSLIMPassTimers::BeginPass(int pass)
{
  if (!this->MeasuringPasses)
  {
    return;
  }
  this->PassTimer[pass].Start();
  if (this->FragmentQueries[0])
  {
    glBeginQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB, this->FragmentQueries[pass]);
  }
}

//------------------------------------------------------------------------------
void vtkSLIMPassTimers::EndPass(int pass)
{
  if (!this->MeasuringPasses)
  {
    return;
  }
  this->PassTimer[pass].Stop();
  if (this->FragmentQueries[0])
  {
    glEndQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB);
  }
}

//------------------------------------------------------------------------------
double vtkSLIMPassTimers::GetPassTime(int pass) const
{
  return (pass >= 0 && pass < NumberOfPasses) ? this->PassTime[pass] : 0.0;
}

//------------------------------------------------------------------------------
vtkIdType vtkSLIMPassTimers::GetPassFragments(int pass) const
{
  return (pass >= 0 && pass < NumberOfPasses) ? this->PassFragments[pass] : -1;
}

//------------------------------------------------------------------------------
void vtkSLIMPassTimers::ReleaseGraphicsResources()
{
  for (auto& timer : this->FrameTimer)
  {
    timer.ReleaseGraphicsResources();
  }
  for (auto& timer : this->PassTimer)
  {
    timer.ReleaseGraphicsResources();
  }
  this->FramePending[0] = this->FramePending[1] = false;
  if (this->FragmentQueries[0])
  {
    glDeleteQueries(NumberOfPasses, this->FragmentQueries);
  }
  for (auto& q : this->FragmentQueries)
  {
    q = 0;
  }
}
