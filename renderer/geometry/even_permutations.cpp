#include <ndrender/geometry/even_permutations.h>

#include <algorithm>

namespace ndr {
namespace {

int inversions(const std::array<int, 4>& p) {
  int count = 0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) count += p[a] > p[b];
  return count;
}

}  // namespace

const std::array<std::array<int, 4>, 12>& even_permutations_of_4() {
  static const std::array<std::array<int, 4>, 12> table = [] {
    std::array<std::array<int, 4>, 12> t{};
    std::array<int, 4> p{0, 1, 2, 3};
    int k = 0;
    do {
      if (inversions(p) % 2 == 0) t[k++] = p;
    } while (std::next_permutation(p.begin(), p.end()));
    return t;
  }();
  return table;
}

void append_signed_permutations(const Eigen::Vector4d& base, bool even_only,
                                std::vector<Eigen::Vector4d>& out) {
  std::vector<std::array<int, 4>> perms;
  if (even_only) {
    const auto& even = even_permutations_of_4();
    perms.assign(even.begin(), even.end());
  } else {
    std::array<int, 4> p{0, 1, 2, 3};
    do perms.push_back(p);
    while (std::next_permutation(p.begin(), p.end()));
  }
  const auto seen = [&out](const Eigen::Vector4d& q) {
    // Exact comparison is right here: every candidate is built from the same four doubles by
    // permutation and negation, so duplicates are bit-identical.
    return std::any_of(out.begin(), out.end(), [&q](const Eigen::Vector4d& o) { return o == q; });
  };
  for (const auto& p : perms)
    for (int signs = 0; signs < 16; ++signs) {
      Eigen::Vector4d q;
      for (int k = 0; k < 4; ++k) q[k] = ((signs >> k) & 1) ? -base[p[k]] : base[p[k]];
      if (!seen(q)) out.push_back(q);
    }
}

}  // namespace ndr
