// SPDX-License-Identifier: MIT
#include "capillary/union_find.hpp"

#include <algorithm>
#include <cstddef>

namespace capnmm {

int findRoot(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i)
    i = parent[static_cast<std::size_t>(i)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
  return i;
}

void join(std::vector<int>& parent, int a, int b) {
  a = findRoot(parent, a), b = findRoot(parent, b);
  if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
}

std::vector<std::vector<int>> groups(std::vector<int>& parent) {
  std::vector<std::vector<int>> out;
  std::vector<int> slot(parent.size(), -1);
  for (int i = 0; i < static_cast<int>(parent.size()); ++i) {
    const int r = findRoot(parent, i);
    if (slot[static_cast<std::size_t>(r)] < 0) {
      slot[static_cast<std::size_t>(r)] = static_cast<int>(out.size());
      out.emplace_back();
    }
    out[static_cast<std::size_t>(slot[static_cast<std::size_t>(r)])].push_back(i);
  }
  return out;
}

}  // namespace capnmm
