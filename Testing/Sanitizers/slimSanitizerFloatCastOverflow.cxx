// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// A double cast to an int it does not fit: -fsanitize=float-cast-overflow must report it
// (Testing/Sanitizers).
#include <cstdio>

int main(int argc, char*[])
{
  volatile double huge = 1e300 * argc;
  const int level = static_cast<int>(huge);
  std::printf("%d\n", level);
  return 0;
}
