// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimQtSMP.h"

#include "vtkSMPTools.h"

namespace slimqt
{
bool UseThreadsThatInheritPriority()
{
  return vtkSMPTools::SetBackend("STDThread");
}
} // namespace slimqt
