// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Memory no pointer reaches at exit: LeakSanitizer must report it, with the suppressions
// of the sanitizer run in effect (Testing/Sanitizers).
#include <cstdio>
#include <cstdlib>

int main(int argc, char*[])
{
  volatile char* lost = static_cast<char*>(std::malloc(static_cast<size_t>(64 * argc)));
  lost[0] = 'x';
  std::printf("%c\n", lost[0]);
  lost = nullptr;
  return 0;
}
