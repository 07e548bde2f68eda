#pragma once
// The matrix text format of the CLI (`ndrender interp rotation`): one matrix row per line,
// numbers separated by white space; blank lines and lines whose first non-blank character is '#'
// are ignored. Output uses the same format with the shortest text that reads back as the same
// double, so that every entry survives the round trip exactly.

#include <Eigen/Dense>
#include <string>

namespace ndr {

// Parses the format. `source` names the input in errors ("file:line:col: …"). Throws InputError
// for an unparsable number, rows of different lengths, or no rows at all. Does not check the
// shape or the values otherwise (NaN and Inf parse; see check_rotation).
Eigen::MatrixXd parse_matrix_text(const std::string& text, const std::string& source);

// Reads (core/input_file.h: a regular file of at most kMaxMatrixFileBytes) and parses a file.
// Throws InputError if it cannot be read.
Eigen::MatrixXd read_matrix_file(const std::string& path);

// One line per row, entries in their shortest round-trip form (std::to_chars: "0.1", "1e-16",
// "-0.7071067811865476") separated by one space, each line ending in '\n'.
std::string format_matrix(const Eigen::MatrixXd& m);

}  // namespace ndr
