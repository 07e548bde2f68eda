#include <ndrender/core/input_file.h>
#include <ndrender/geometry/mesh_file_limits.h>
#include <ndrender/geometry/off_reader.h>
#include <ndrender/geometry/token_lines.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

namespace ndr {
namespace {

constexpr int kMaxOffDim = 64;

// What a declared count is checked against before anything is allocated for it: the numbers it
// asks for, at one byte each (separators not even counted), must fit into the rest of the file.
// A vertex line holds n numbers; a face or edge line at least three ("2 a b").
constexpr unsigned long long vertex_line_bytes(int dim) { return static_cast<unsigned>(dim); }
constexpr unsigned long long kElementLineBytes = 3;

struct OffCounts {
  unsigned long long vertices = 0, faces = 0, edges = 0;
  std::vector<unsigned long long> higher;  // cells, 4-faces, …: ranks 3, 4, …
};

class OffParser {
 public:
  OffParser(std::string_view text, const std::string& file)
      : text_(text), file_(file), lines_(text) {}

  OffPolytope parse() {
    dim_ = header();
    const OffCounts counts = read_counts();
    read_vertices(counts.vertices);
    if (counts.faces > 0)
      read_faces(counts.faces, counts.vertices);
    else
      read_edge_list(counts.edges, counts.vertices);  // the extension (header comment)
    read_higher_elements(counts);
    expect_end(counts);
    return std::move(result_);
  }

 private:
  SourceLocation at(const TokenLine& row, std::size_t token) const {
    return SourceLocation{file_, row.line, row.column_of(token), {}};
  }
  [[noreturn]] void fail(const TokenLine& row, std::size_t token,
                         const std::string& message) const {
    throw InputError(at(row, token), message);
  }
  [[noreturn]] void fail_at_end(const std::string& what) const {
    const TextPosition end = text_position(text_, text_.size());
    throw InputError(
        SourceLocation{file_, end.line, end.column, {}},
        "the OFF file ends before " + what + "; expected more lines (check the counts line)");
  }
  const TokenLine& next_line(const std::string& what) {
    const TokenLine* row = lines_.next();
    if (!row) fail_at_end(what);
    return *row;
  }
  unsigned long long count_of(const TokenLine& row, std::size_t token,
                              const std::string& what) const {
    const auto c = parse_count(row.tokens[token].text);
    if (!c)
      fail(row, token,
           "'" + printable(row.tokens[token].text) + "' is not a count; expected the " + what +
               ", a whole number ≥ 0");
    return *c;
  }
  std::uint32_t index(const TokenLine& row, std::size_t token, unsigned long long limit,
                      const std::string& what = "vertex index") const {
    const auto c = parse_count(row.tokens[token].text);
    if (!c || *c >= limit)
      fail(row, token,
           what + " '" + printable(row.tokens[token].text) + "' is out of range; expected " +
               (limit == 0 ? "none (the file declares 0)" : "0 … " + std::to_string(limit - 1)));
    return static_cast<std::uint32_t>(*c);
  }

  int header();
  int noff_dimension(const TokenLine& header_row);
  int dimension(const TokenLine& row, std::size_t token) const;
  OffCounts read_counts();
  void check_counts_fit(const TokenLine& row, const OffCounts& counts) const;
  void read_vertices(unsigned long long count);
  void read_faces(unsigned long long count, unsigned long long vertices);
  void read_edge_list(unsigned long long count, unsigned long long vertices);
  bool add_edge(std::uint32_t a, std::uint32_t b);
  // `what` names the numbers before the colour, for a message ("vertex 3's coordinates"); it is
  // called only on an error, so that reading costs no string per element.
  template <class What>
  std::optional<OffColor> color_after(const TokenLine& row, std::size_t first, What&& what,
                                      bool map_index = false) const;
  static void store(std::vector<std::optional<OffColor>>& colors, std::size_t i,
                    const std::optional<OffColor>& color);
  static void finish_colors(std::vector<std::optional<OffColor>>& colors, std::size_t count);
  void read_higher_elements(const OffCounts& counts);
  void expect_end(const OffCounts& counts);

  std::string_view text_;
  std::string file_;
  TokenLineReader lines_;
  int dim_ = 3;
  bool colored_vertices_ = false;  // the "C" header
  OffPolytope result_;
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen_edges_;
};

int OffParser::header() {
  const TokenLine* row = lines_.next();
  if (!row)
    throw InputError(SourceLocation{file_, 1, 1, {}},
                     "the OFF file is empty; expected a header such as '4OFF'");
  const std::string_view word = row->tokens[0].text;
  const auto bad = [&] {
    fail(*row, 0,
         "the header is '" + printable(word) +
             "'; expected 'OFF', '<n>OFF' (e.g. '4OFF') or 'nOFF', each optionally after 'C' "
             "(COFF)");
  };
  if (word.size() < 3 || word.substr(word.size() - 3) != "OFF") bad();
  std::string_view prefix = word.substr(0, word.size() - 3);
  if (!prefix.empty() && prefix[0] == 'C') {  // Geomview's COFF: every vertex has a colour
    colored_vertices_ = true;
    prefix.remove_prefix(1);
  }
  if (prefix == "n") return noff_dimension(*row);  // Geomview's nOFF
  int dim = 3;
  if (!prefix.empty()) {
    const auto d = parse_count(prefix);
    if (!d) bad();
    if (*d < 1 || *d > kMaxOffDim)
      fail(*row, 0, "a " + printable(prefix) + "-D OFF file; expected 1 … 64 dimensions");
    dim = static_cast<int>(*d);
  }
  if (row->tokens.size() > 1)
    fail(*row, 1, "unexpected text after the header; expected the counts on the next line");
  return dim;
}

// nOFF: the dimension follows as its own token, on the same line or the next.
int OffParser::noff_dimension(const TokenLine& header_row) {
  if (header_row.tokens.size() > 1) {
    const int dim = dimension(header_row, 1);
    if (header_row.tokens.size() > 2) fail(header_row, 2, "unexpected text after the header");
    return dim;
  }
  const TokenLine& row = next_line("the dimension after nOFF");  // header_row is gone now
  const int dim = dimension(row, 0);
  if (row.tokens.size() > 1) fail(row, 1, "unexpected text after the dimension");
  return dim;
}

int OffParser::dimension(const TokenLine& row, std::size_t token) const {
  const auto d = parse_count(row.tokens[token].text);
  if (!d || *d < 1 || *d > kMaxOffDim) fail(row, token, "the nOFF dimension must be 1 … 64");
  return static_cast<int>(*d);
}

// "V F E" and, from 4-D on, one count per higher rank up to n − 1 (cells, 4-faces, …).
OffCounts OffParser::read_counts() {
  const TokenLine& row = next_line("the counts line (vertices, faces, edges)");
  const std::size_t max_counts = std::max(3, dim_);
  if (row.tokens.size() < 2)
    fail(row, 0,
         "the counts line has " + std::to_string(row.tokens.size()) +
             " number; expected at least the vertex and face counts");
  if (row.tokens.size() > max_counts)
    fail(row, max_counts,
         "the counts line has " + std::to_string(row.tokens.size()) +
             " numbers; expected at most " + std::to_string(max_counts) + " for a " +
             std::to_string(dim_) +
             "-D file (vertices, faces, edges, then one count per rank up to " +
             std::to_string(dim_ - 1) + ")");
  OffCounts counts;
  counts.vertices = count_of(row, 0, "vertex count");
  counts.faces = count_of(row, 1, "face count");
  if (row.tokens.size() > 2) counts.edges = count_of(row, 2, "edge count");
  for (std::size_t k = 3; k < row.tokens.size(); ++k)
    counts.higher.push_back(count_of(row, k, "count of " + std::to_string(k) + "-faces"));
  check_counts_fit(row, counts);
  return counts;
}

// The vertex and face lines (or the edge lines) must follow, so what their counts ask for must
// fit into the bytes after the counts line and into the scene limits. (The higher elements are
// optional: they are not drawn.)
void OffParser::check_counts_fit(const TokenLine& row, const OffCounts& counts) const {
  check_declared_vertices(counts.vertices, dim_, "vertices", at(row, 0));
  check_declared_edges(counts.faces, "faces", at(row, 1));
  check_declared_edges(counts.edges, "edges", at(row, 2));
  const unsigned long long room = lines_.bytes_left();
  const unsigned long long vertex_bytes = counts.vertices * vertex_line_bytes(dim_);
  if (vertex_bytes > room)
    fail(row, 0,
         "the file declares " + std::to_string(counts.vertices) + " vertices, but the " +
             std::to_string(room) + " bytes after the counts line hold at most " +
             std::to_string(room / vertex_line_bytes(dim_)) + " " + std::to_string(dim_) +
             "-D vertex lines; expected the number of vertex lines that follow");
  const bool edge_list = counts.faces == 0;
  const unsigned long long elements = edge_list ? counts.edges : counts.faces;
  const unsigned long long element_room = (room - vertex_bytes) / kElementLineBytes;
  if (elements > element_room)
    fail(row, edge_list ? 2 : 1,
         "the file declares " + std::to_string(elements) + (edge_list ? " edges" : " faces") +
             ", but the bytes after its vertices hold at most " + std::to_string(element_room) +
             "; expected the number of " + (edge_list ? "edge" : "face") + " lines that follow");
}

void OffParser::read_vertices(unsigned long long count) {
  result_.mesh.vertices.resize(dim_, static_cast<Eigen::Index>(count));
  for (unsigned long long v = 0; v < count; ++v) {
    const TokenLine& row =
        next_line("vertex " + std::to_string(v) + " of " + std::to_string(count));
    const auto name = [v] { return "vertex " + std::to_string(v); };
    if (row.tokens.size() < static_cast<std::size_t>(dim_))
      fail(row, row.tokens.size(),
           name() + " has " + std::to_string(row.tokens.size()) + " coordinates; expected " +
               std::to_string(dim_) + " (the file is " + std::to_string(dim_) + "-D)");
    for (int k = 0; k < dim_; ++k) {
      const auto x = parse_finite_double(row.tokens[k].text);
      if (!x)
        fail(row, k,
             "'" + printable(row.tokens[k].text) +
                 "' is not a finite number; expected a coordinate");
      result_.mesh.vertices(k, static_cast<Eigen::Index>(v)) = *x;
    }
    const std::optional<OffColor> color =
        color_after(row, dim_, [&] { return name() + "'s coordinates"; });
    if (colored_vertices_ && !color)
      fail(row, row.tokens.size(),
           name() + " has no colour; expected r g b [a] after its " + std::to_string(dim_) +
               " coordinates (the header's 'C': every vertex has a colour)");
    store(result_.vertex_colors, v, color);
  }
  finish_colors(result_.vertex_colors, count);
}

// The numbers after `first` on the line: none, or a colour r g b [a] (off_color.h); with
// `map_index`, also one number, a Geomview colour-map index, which is ignored.
template <class What>
std::optional<OffColor> OffParser::color_after(const TokenLine& row, std::size_t first, What&& what,
                                               bool map_index) const {
  const std::size_t extra = row.tokens.size() - first;
  if (extra == 0 || (extra == 1 && map_index)) return std::nullopt;
  if (extra != 3 && extra != 4)
    fail(row, extra > 4 ? first + 4 : first,
         std::to_string(extra) + (extra == 1 ? " number" : " numbers") + " after " + what() +
             "; expected 0, 3 or 4 colour components (r g b [a])" +
             (map_index ? ", or 1 colour-map index" : ""));
  return parse_off_color(row, first, extra, file_);
}

// The colour of element i, the elements being read in order: the list starts at the first colour
// (nullopt for the elements before it) and grows with the lines read, so that it never holds more
// than the file has listed. finish_colors() pads it to the element count at the end.
void OffParser::store(std::vector<std::optional<OffColor>>& colors, std::size_t i,
                      const std::optional<OffColor>& color) {
  if (colors.empty() && !color) return;
  colors.resize(i + 1);
  colors[i] = color;
}
void OffParser::finish_colors(std::vector<std::optional<OffColor>>& colors, std::size_t count) {
  if (!colors.empty()) colors.resize(count);
}

void OffParser::read_faces(unsigned long long count, unsigned long long vertices) {
  result_.mesh.faces.start.reserve(count + 1);
  for (unsigned long long f = 0; f < count; ++f) {
    const TokenLine& row = next_line("face " + std::to_string(f) + " of " + std::to_string(count));
    const unsigned long long k = count_of(row, 0, "number of vertices of the face");
    if (k < 2) fail(row, 0, "a face with " + std::to_string(k) + " vertices; expected at least 2");
    if (k > row.tokens.size() - 1)  // the line holds the face; no count beyond it is allocated
      fail(row, row.tokens.size(),
           "face " + std::to_string(f) + " lists " + std::to_string(row.tokens.size() - 1) +
               " vertex indices; expected " + std::to_string(k));
    std::vector<std::uint32_t> face;
    face.reserve(k);
    for (std::size_t i = 1; i <= k; ++i) face.push_back(index(row, i, vertices));
    store(result_.face_colors, f,
          color_after(
              row, k + 1,
              [&] { return "face " + std::to_string(f) + "'s " + std::to_string(k) + " indices"; },
              true));
    const std::size_t sides = face.size() == 2 ? 1 : face.size();  // a 2-gon is one edge
    for (std::size_t i = 0; i < sides; ++i) add_edge(face[i], face[(i + 1) % face.size()]);
    check_declared_edges(result_.mesh.edges.size(), "edges in its faces", at(row, 0));
    result_.mesh.faces.push_back(face);
  }
  finish_colors(result_.face_colors, count);
}

void OffParser::read_edge_list(unsigned long long count, unsigned long long vertices) {
  for (unsigned long long e = 0; e < count; ++e) {
    const TokenLine& row = next_line("edge " + std::to_string(e) + " of " + std::to_string(count));
    const unsigned long long k = count_of(row, 0, "edge's vertex count");
    if (k != 2 || row.tokens.size() < 3)
      fail(row, 0, "an edge line must read '2 a b'; expected two vertex indices after the 2");
    const std::uint32_t a = index(row, 1, vertices), b = index(row, 2, vertices);
    const std::optional<OffColor> color =
        color_after(row, 3, [&] { return "edge " + std::to_string(e) + "'s 2 indices"; });
    if (add_edge(a, b)) store(result_.edge_colors, result_.mesh.edges.size() - 1, color);
  }
  finish_colors(result_.edge_colors, result_.mesh.edges.size());  // per mesh.edges entry
}

bool OffParser::add_edge(std::uint32_t a, std::uint32_t b) {
  if (a == b) return false;  // a repeated index in a face is a degenerate side, not an edge
  if (!seen_edges_.insert(std::minmax(a, b)).second) return false;
  result_.mesh.edges.push_back({a, b});
  return true;
}

// Cells, 4-faces, …: each "k i₁ … i_k", indices into the rank below. The cells (rank 3) go into
// mesh.cells; the higher ranks are not drawn. A file may list fewer than it declares, but what it
// lists must be such lines. (What is stored is bounded by the file's size, which is limited.)
void OffParser::read_higher_elements(const OffCounts& counts) {
  unsigned long long below = counts.faces;
  for (std::size_t j = 0; j < counts.higher.size(); ++j) {
    const std::string rank = std::to_string(j + 3) + "-face";
    for (unsigned long long e = 0; e < counts.higher[j]; ++e) {
      const TokenLine* row = lines_.next();
      if (!row) return;
      const unsigned long long k = count_of(*row, 0, "number of elements of the " + rank);
      if (k < 1 || k > row->tokens.size() - 1)
        fail(*row, 0,
             "a " + rank + " of " + std::to_string(k) + " elements on a line of " +
                 std::to_string(row->tokens.size() - 1) + " indices; expected 'k i₁ … i_k'");
      std::vector<std::uint32_t> element;
      for (std::size_t i = 1; i <= k; ++i)
        element.push_back(index(*row, i, below, std::to_string(j + 2) + "-face index"));
      if (j == 0) result_.mesh.cells.push_back(element);
    }
    below = counts.higher[j];
  }
}

void OffParser::expect_end(const OffCounts& counts) {
  const TokenLine* row = lines_.next();
  if (!row) return;
  std::string declared =
      std::to_string(counts.vertices) + " vertices, " + std::to_string(counts.faces) + " faces";
  if (counts.faces == 0 && counts.edges > 0)
    declared += ", " + std::to_string(counts.edges) + " edges";
  fail(*row, 0,
       "unexpected '" + printable(row->tokens[0].text) + "' after the declared data (" + declared +
           (counts.higher.empty() ? "" : " and the higher elements") +
           "); expected the end of the file");
}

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
  const bool edge_list = mesh.faces.empty() && !mesh.edges.empty();
  const bool cells = !mesh.faces.empty() && !mesh.cells.empty() && mesh.vertices.rows() >= 4;
  out << mesh.vertices.rows() << "OFF\n# Vertices, Faces, Edges" << (cells ? ", Cells" : "") << "\n"
      << mesh.vertices.cols() << ' ' << mesh.faces.size() << ' ' << mesh.edges.size();
  if (cells) out << ' ' << mesh.cells.size();
  out << "\n";
  char buffer[32];
  for (Eigen::Index v = 0; v < mesh.vertices.cols(); ++v) {
    for (Eigen::Index k = 0; k < mesh.vertices.rows(); ++k) {
      std::snprintf(buffer, sizeof buffer, "%.17g", mesh.vertices(k, v));
      out << (k ? " " : "") << buffer;
    }
    out << '\n';
  }
  const auto polygons = [&](const PolygonList& list, const char* title) {
    if (!list.empty()) out << title;
    for (std::size_t f = 0; f < list.size(); ++f) {
      out << list[f].size();
      for (const std::uint32_t i : list[f]) out << ' ' << i;
      out << '\n';
    }
  };
  polygons(mesh.faces, "# Faces\n");
  if (cells) polygons(mesh.cells, "# Cells\n");
  if (edge_list) {
    out << "# Edges (ndrender's extension for a file without faces)\n";
    for (const Edge& e : mesh.edges) out << "2 " << e[0] << ' ' << e[1] << '\n';
  }
  return out.str();
}

}  // namespace ndr
