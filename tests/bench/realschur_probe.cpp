// The baseline of interp_vs_realschur.sh: a whole process that reads an n×n matrix in the CLI's
// matrix text format (numbers separated by white space, one row per line) and computes Eigen's
// RealSchur of it with the Schur vectors, nothing else; it prints one entry of T so that the
// work is not optimised away. The script compiles it with -O2 -march=native.
#include <Eigen/Dense>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: realschur_probe MATRIX.txt\n");
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<double> values;
  long rows = 0;
  const char* p = text.data();
  const char* const end = p + text.size();
  while (p < end) {
    if (*p == '\n') ++rows;
    if (*p == ' ' || *p == '\n' || *p == '\t' || *p == '\r') {
      ++p;
      continue;
    }
    double v = 0;
    const auto [next, ec] = std::from_chars(p, end, v);
    if (ec != std::errc()) return 3;
    values.push_back(v);
    p = next;
  }
  const long n = rows;
  if (n <= 0 || long(values.size()) != n * n) return 3;
  const Eigen::MatrixXd r =
      Eigen::Map<Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(values.data(), n, n);
  const Eigen::RealSchur<Eigen::MatrixXd> schur(r, /*computeU=*/true);
  std::printf("%.17g\n", schur.matrixT()(0, 0) + schur.matrixU()(0, 0));
  return 0;
}
