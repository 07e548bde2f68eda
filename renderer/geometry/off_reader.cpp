#include "geometry/off_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <set>
#include <sstream>
#include <utility>

#include "core/input_file.h"
#include "geometry/token_lines.h"

namespace ndr {
namespace {

// Above this many vertices an OFF file is beyond anything the renderer accepts; stop before
// allocating for it.
constexpr unsigned long long kMaxOffVertices = 1ull << 26;
constexpr int kMaxOffDim = 64;

class OffParser {
 public:
  OffParser(const std::string& text, const std::string& file)
      : file_(file), lines_(split_token_lines(text)) {}

  OffPolytope parse() {
    const int dim = header();
    const TokenLine& counts = next_line("the counts line (vertices, faces, edges)");
    if (counts.tokens.size() < 2)
      fail(counts, 0,
           "the counts line has " + std::to_string(counts.tokens.size()) +
               " number; expected at least the vertex and face counts");
    const unsigned long long v_count = count(counts, 0, "vertex count");
    const unsigned long long f_count = count(counts, 1, "face count");
    const unsigned long long e_count =
        counts.tokens.size() > 2 ? count(counts, 2, "edge count") : 0;
    if (v_count > kMaxOffVertices)
      fail(counts, 0,
           "the file declares " + std::to_string(v_count) + " vertices; expected at most " +
               std::to_string(kMaxOffVertices));

    OffPolytope result;
    result.mesh.vertices.resize(dim, static_cast<Eigen::Index>(v_count));
    for (unsigned long long v = 0; v < v_count; ++v) {
      const TokenLine& row =
          next_line("vertex " + std::to_string(v) + " of " + std::to_string(v_count));
      if (row.tokens.size() != static_cast<std::size_t>(dim))
        fail(row, std::min<std::size_t>(row.tokens.size(), dim),
             "vertex " + std::to_string(v) + " has " + std::to_string(row.tokens.size()) +
                 " coordinates; expected " + std::to_string(dim) + " (the file is " +
                 std::to_string(dim) + "-D)");
      for (int k = 0; k < dim; ++k) {
        const auto x = parse_finite_double(row.tokens[k].text);
        if (!x)
          fail(row, k,
               "'" + std::string(row.tokens[k].text) +
                   "' is not a finite number; expected a coordinate");
        result.mesh.vertices(k, static_cast<Eigen::Index>(v)) = *x;
      }
    }

    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    const auto add_edge = [&](std::uint32_t a, std::uint32_t b) {
      if (a == b) return;  // a repeated index in a face is a degenerate side, not an edge
      const auto key = std::minmax(a, b);
      if (seen.insert(key).second) result.mesh.edges.push_back({a, b});
    };
    for (unsigned long long f = 0; f < f_count; ++f) {
      const TokenLine& row =
          next_line("face " + std::to_string(f) + " of " + std::to_string(f_count));
      const unsigned long long k = count(row, 0, "number of vertices of the face");
      if (k < 2)
        fail(row, 0, "a face with " + std::to_string(k) + " vertices; expected at least 2");
      if (row.tokens.size() < k + 1)
        fail(row, row.tokens.size(),
             "face " + std::to_string(f) + " lists " + std::to_string(row.tokens.size() - 1) +
                 " vertex indices; expected " + std::to_string(k));
      std::vector<std::uint32_t> face;
      for (unsigned long long i = 1; i <= k; ++i) face.push_back(index(row, i, v_count));
      for (std::size_t i = 0; i < face.size(); ++i) {
        if (face.size() == 2 && i == 1) break;  // a 2-gon is one edge, not two
        add_edge(face[i], face[(i + 1) % face.size()]);
      }
      result.faces.push_back(std::move(face));
    }
    if (f_count == 0)  // the edge-list extension (header comment)
      for (unsigned long long e = 0; e < e_count; ++e) {
        const TokenLine& row =
            next_line("edge " + std::to_string(e) + " of " + std::to_string(e_count));
        const unsigned long long k = count(row, 0, "edge's vertex count");
        if (k != 2 || row.tokens.size() < 3)
          fail(row, 0, "an edge line must read '2 a b'; expected two vertex indices after the 2");
        add_edge(index(row, 1, v_count), index(row, 2, v_count));
      }
    return result;
  }

 private:
  [[noreturn]] void fail(const TokenLine& row, std::size_t token,
                         const std::string& message) const {
    const int column = token < row.tokens.size() ? row.tokens[token].column
                       : row.tokens.empty()      ? 1
                                                 : row.tokens.back().column +
                                                  static_cast<int>(row.tokens.back().text.size());
    throw InputError(SourceLocation{file_, row.line, column, {}}, message);
  }
  [[noreturn]] void fail_at_end(const std::string& what) const {
    const int line = lines_.empty() ? 1 : lines_.back().line;
    throw InputError(
        SourceLocation{file_, line, 0, {}},
        "the OFF file ends before " + what + "; expected more lines (check the counts line)");
  }
  const TokenLine& next_line(const std::string& what) {
    if (next_ >= lines_.size()) fail_at_end(what);
    return lines_[next_++];
  }
  unsigned long long count(const TokenLine& row, std::size_t token, const std::string& what) const {
    const auto c = parse_count(row.tokens[token].text);
    if (!c)
      fail(row, token,
           "'" + std::string(row.tokens[token].text) + "' is not a count; expected the " + what +
               ", a whole number ≥ 0");
    return *c;
  }
  std::uint32_t index(const TokenLine& row, std::size_t token, unsigned long long v_count) const {
    const auto c = parse_count(row.tokens[token].text);
    if (!c || *c >= v_count)
      fail(row, token,
           "vertex index '" + std::string(row.tokens[token].text) +
               "' is out of range; expected 0 … " + std::to_string(v_count == 0 ? 0 : v_count - 1));
    return static_cast<std::uint32_t>(*c);
  }

  int header() {
    if (lines_.empty())
      throw InputError(SourceLocation{file_, 1, 1, {}},
                       "the OFF file is empty; expected a header such as '4OFF'");
    const TokenLine& row = lines_[next_++];
    const std::string_view word = row.tokens[0].text;
    const auto bad = [&] {
      fail(row, 0,
           "the header is '" + std::string(word) +
               "'; expected 'OFF', '<n>OFF' (e.g. '4OFF') or 'nOFF'");
    };
    if (word.size() < 3 || word.substr(word.size() - 3) != "OFF") bad();
    const std::string_view prefix = word.substr(0, word.size() - 3);
    int dim = 3;
    if (prefix == "n") {
      // Geomview's nOFF: the dimension follows as its own token (on the same or the next line).
      std::string_view dim_token;
      const TokenLine* where = &row;
      std::size_t index = 1;
      if (row.tokens.size() > 1) {
        dim_token = row.tokens[1].text;
      } else {
        where = &next_line("the dimension after nOFF");
        dim_token = where->tokens[0].text;
        index = 0;
      }
      const auto d = parse_count(dim_token);
      if (!d || *d < 1 || *d > kMaxOffDim) fail(*where, index, "the nOFF dimension must be 1 … 64");
      dim = static_cast<int>(*d);
      if (index == 1 && row.tokens.size() > 2) fail(row, 2, "unexpected text after the header");
      if (index == 0 && where->tokens.size() > 1)
        fail(*where, 1, "unexpected text after the dimension");
      return dim;
    }
    if (!prefix.empty()) {
      const auto d = parse_count(prefix);
      if (!d) bad();
      if (*d < 1 || *d > kMaxOffDim)
        fail(row, 0, "a " + std::string(prefix) + "-D OFF file; expected 1 … 64 dimensions");
      dim = static_cast<int>(*d);
    }
    if (row.tokens.size() > 1)
      fail(row, 1, "unexpected text after the header; expected the counts on the next line");
    return dim;
  }

  std::string file_;
  std::vector<TokenLine> lines_;
  std::size_t next_ = 0;
};

}  // namespace

OffPolytope parse_off(const std::string& text, const std::string& file) {
  return OffParser(text, file).parse();
}

OffPolytope read_off(const std::filesystem::path& path, const SourceLocation& where) {
  return parse_off(read_input_file(path, "OFF file", where, kMaxMeshFileBytes), path.string());
}

std::string format_off(const OffPolytope& polytope) {
  const WireMesh& mesh = polytope.mesh;
  std::ostringstream out;
  const bool edge_list = polytope.faces.empty() && !mesh.edges.empty();
  out << mesh.vertices.rows() << "OFF\n# Vertices, Faces, Edges\n"
      << mesh.vertices.cols() << ' ' << polytope.faces.size() << ' ' << mesh.edges.size() << "\n";
  char buffer[32];
  for (Eigen::Index v = 0; v < mesh.vertices.cols(); ++v) {
    for (Eigen::Index k = 0; k < mesh.vertices.rows(); ++k) {
      std::snprintf(buffer, sizeof buffer, "%.17g", mesh.vertices(k, v));
      out << (k ? " " : "") << buffer;
    }
    out << '\n';
  }
  if (!polytope.faces.empty()) out << "# Faces\n";
  for (const auto& face : polytope.faces) {
    out << face.size();
    for (const std::uint32_t i : face) out << ' ' << i;
    out << '\n';
  }
  if (edge_list) {
    out << "# Edges (ndrender's extension for a file without faces)\n";
    for (const Edge& e : mesh.edges) out << "2 " << e[0] << ' ' << e[1] << '\n';
  }
  return out.str();
}

}  // namespace ndr
