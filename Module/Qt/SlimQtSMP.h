// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SlimQtSMP.h
 * @brief The application's choice of vtkSMPTools backend (its own file: TBB's headers,
 * which vtkSMPTools.h includes, do not compile after Qt's `emit` macro).
 */
#ifndef SlimQtSMP_h
#define SlimQtSMP_h

#include "slimQtExport.h"

namespace slimqt
{
/**
 * Selects vtkSMPTools' STDThread backend, which starts the threads of each parallel loop
 * from the calling thread, so that a fit's threads inherit its lower priority (FitTask: nice 10).
 * TBB's workers, started by the first loop of any thread, competed with the window and
 * with llvmpipe's rasterizer threads (0.8 s event-loop stalls during a fit on 2 cores).
 * The fitter's output does not depend on the backend (vtkSLIMFitter). Returns whether the
 * backend is available.
 */
SLIMQT_EXPORT bool UseThreadsThatInheritPriority();
} // namespace slimqt

#endif
