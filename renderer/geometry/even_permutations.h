#pragma once
// even_permutations: the 12 even permutations of four positions, and sign patterns, used to list
// the vertices of the 600-cell and the 120-cell from their standard coordinates.

#include <Eigen/Dense>
#include <array>
#include <vector>

namespace ndr {

// The 12 permutations p of {0, 1, 2, 3} with an even number of inversions.
const std::array<std::array<int, 4>, 12>& even_permutations_of_4();

// Every point obtained from `base` by (all or only even) permutations of its coordinates and
// every choice of sign of its non-zero coordinates, without duplicates, appended to `out`.
void append_signed_permutations(const Eigen::Vector4d& base, bool even_only,
                                std::vector<Eigen::Vector4d>& out);

}  // namespace ndr
