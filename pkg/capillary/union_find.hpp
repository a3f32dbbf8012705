// SPDX-License-Identifier: MIT
// union_find.hpp: disjoint sets over indices 0..n-1, as a parent vector (parent[i] == i at a
// root); the root of a set is its smallest index.
#pragma once

#include <vector>

namespace capnmm {

/// The root of i's set, halving the path on the way.
int findRoot(std::vector<int>& parent, int i);

/// Joins the sets of a and b under the smaller root.
void join(std::vector<int>& parent, int a, int b);

/// The sets, each in increasing order, in the order of their smallest member.
std::vector<std::vector<int>> groups(std::vector<int>& parent);

}  // namespace capnmm
