// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// A read one past a heap array: AddressSanitizer must report it (Testing/Sanitizers).
#include <cstdio>
#include <vector>

int main(int argc, char*[])
{
  std::vector<int> values(static_cast<size_t>(4 + argc), 1);
  const int* data = values.data();
  std::printf("%d\n", data[values.size()]);
  return 0;
}
