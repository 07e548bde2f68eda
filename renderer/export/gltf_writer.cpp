#include <ndrender/export/gltf_writer.h>

// Debian's libtinygltf is a shared library: include the header only, never define
// TINYGLTF_IMPLEMENTATION here (it would duplicate every symbol).
#include <ndrender/core/ascii_lower.h>
#include <ndrender/core/atomic_file.h>
#include <ndrender/core/error.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <ostream>
#include <streambuf>
#include <string_view>
#include <vector>

namespace ndr {
namespace fs = std::filesystem;
namespace tg = tinygltf;

namespace {

// A string from the scene (a name, the source path) as it goes into the glTF JSON. The serializer
// escapes quotes, backslashes and control characters for JSON; printable() first makes it valid
// UTF-8 (nlohmann's dump throws on anything else, which would be an internal error) and keeps
// newlines and terminal escapes out of viewers' outlines. Not cut short.
std::string gltf_string(std::string_view text) {
  return printable(text, std::numeric_limits<std::size_t>::max());
}

// nlohmann::json → tinygltf::Value, for extras.
tg::Value to_value(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      tg::Value::Object o;
      for (const auto& [k, v] : j.items()) o[gltf_string(k)] = to_value(v);
      return tg::Value(std::move(o));
    }
    case nlohmann::json::value_t::array: {
      tg::Value::Array a;
      for (const auto& v : j) a.push_back(to_value(v));
      return tg::Value(std::move(a));
    }
    case nlohmann::json::value_t::string:
      return tg::Value(gltf_string(j.get<std::string>()));
    case nlohmann::json::value_t::boolean:
      return tg::Value(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned: {
      const auto i = j.get<long long>();
      // tinygltf's Value holds an int; larger integers survive as reals.
      if (i >= std::numeric_limits<int>::min() && i <= std::numeric_limits<int>::max()) {
        return tg::Value(static_cast<int>(i));
      }
      return tg::Value(static_cast<double>(i));
    }
    case nlohmann::json::value_t::number_float:
      return tg::Value(j.get<double>());
    default:
      return tg::Value();
  }
}

// A stream buffer onto an AtomicFile: 64 KiB at a time through AtomicFile::write(), which throws
// OutputError on any failed write. Writing through the descriptor, not a std::ofstream on the
// temporary's name, keeps the bytes in the file AtomicFile created (see core/atomic_file.h).
class AtomicFileBuffer : public std::streambuf {
 public:
  explicit AtomicFileBuffer(AtomicFile& file) : file_(file), buffer_(1 << 16) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }

 protected:
  int_type overflow(int_type c) override {
    sync_or_throw();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override {
    sync_or_throw();
    return 0;
  }

 private:
  void sync_or_throw() {
    file_.write(std::string_view(pbase(), static_cast<std::size_t>(pptr() - pbase())));
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  AtomicFile& file_;
  std::vector<char> buffer_;
};

class ModelBuilder {
 public:
  explicit ModelBuilder(tg::Model& m) : m_(m) { m_.buffers.resize(1); }

  // Appends a 4-byte aligned buffer view; target 0 = none (animation data).
  int view(const void* src, std::size_t bytes, int target) {
    auto& d = m_.buffers[0].data;
    while (d.size() % 4 != 0) d.push_back(0);
    tg::BufferView v;
    v.buffer = 0;
    v.byteOffset = d.size();
    v.byteLength = bytes;
    v.target = target;
    const auto* p = static_cast<const unsigned char*>(src);
    d.insert(d.end(), p, p + bytes);
    m_.bufferViews.push_back(v);
    return static_cast<int>(m_.bufferViews.size()) - 1;
  }

  int accessor(int view_index, int component, std::size_t count, int type,
               std::vector<double> min = {}, std::vector<double> max = {}) {
    tg::Accessor a;
    a.bufferView = view_index;
    a.componentType = component;
    a.count = count;
    a.type = type;
    a.minValues = std::move(min);
    a.maxValues = std::move(max);
    m_.accessors.push_back(a);
    return static_cast<int>(m_.accessors.size()) - 1;
  }

  // A float VEC3/VEC4 vertex attribute with its per-component bounds.
  template <int Rows>
  int attribute(const Eigen::Matrix<float, Rows, Eigen::Dynamic>& values, bool bounds) {
    std::vector<double> mn, mx;
    if (bounds) {
      mn.resize(Rows);
      mx.resize(Rows);
      for (int r = 0; r < Rows; ++r) {
        // An empty stream has no bounds; glTF forbids count 0 anyway, the caller skips it.
        mn[r] = values.cols() ? values.row(r).minCoeff() : 0.0;
        mx[r] = values.cols() ? values.row(r).maxCoeff() : 0.0;
      }
    }
    const int v = view(values.data(), sizeof(float) * values.size(), TINYGLTF_TARGET_ARRAY_BUFFER);
    return accessor(v, TINYGLTF_COMPONENT_TYPE_FLOAT, static_cast<std::size_t>(values.cols()),
                    Rows == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4, std::move(mn),
                    std::move(mx));
  }

  // The unlit material (colour = COLOR_0 × baseColorFactor, no lighting), opaque or blended, and
  // double-sided for triangles (faces and ribbons have no front): added on first use.
  int material(bool blend, bool double_sided) {
    int& index = materials_[blend][double_sided];
    if (index >= 0) return index;
    tg::Material mat;
    mat.name = std::string(blend ? "ndrender unlit (blend)" : "ndrender unlit") +
               (double_sided ? " double-sided" : "");
    mat.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
    mat.pbrMetallicRoughness.metallicFactor =
        0.0;  // the fallback for viewers without the extension
    mat.pbrMetallicRoughness.roughnessFactor = 1.0;
    mat.alphaMode = blend ? "BLEND" : "OPAQUE";
    mat.doubleSided = double_sided;
    mat.extensions["KHR_materials_unlit"] = tg::Value(tg::Value::Object());
    m_.materials.push_back(mat);
    index = static_cast<int>(m_.materials.size()) - 1;
    return index;
  }
  bool uses_materials() const { return !m_.materials.empty(); }

 private:
  tg::Model& m_;
  int materials_[2][2] = {{-1, -1}, {-1, -1}};  // [blend][double-sided]
};

void check_animation(const LineAnimation& a) {
  const std::size_t k = a.key_times.size();
  if (k == 0) throw InputError("glTF export: the animation has no key frames");
  if (a.key_frames.size() != k)
    throw InputError("glTF export: key_frames and key_times differ in length");
  for (std::size_t i = 1; i < k; ++i) {
    if (!(a.key_times[i] > a.key_times[i - 1])) {
      throw InputError("glTF export: key times must increase strictly");
    }
  }
  for (const auto& mesh : a.meshes) {
    for (const auto& s : mesh.positions) {
      if (s.keys.size() != k) {
        throw InputError("glTF export: mesh '" + printable(mesh.name) + "' has " +
                         std::to_string(s.keys.size()) + " position keys, expected " +
                         std::to_string(k));
      }
      for (const auto& key : s.keys) {
        if (key.cols() != s.keys[0].cols())
          throw InputError("glTF export: vertex count changes between keys");
        if (!key.allFinite())
          throw InputError("glTF export: mesh '" + printable(mesh.name) +
                           "' has a non-finite position");
      }
    }
    for (const auto& c : mesh.colors) {
      if (c.keys.size() != 1 && c.keys.size() != k) {
        throw InputError("glTF export: a colour stream must have 1 or " + std::to_string(k) +
                         " keys");
      }
    }
    for (const auto& p : mesh.primitives) {
      if (p.positions < 0 || p.positions >= static_cast<int>(mesh.positions.size()) ||
          p.colors < 0 || p.colors >= static_cast<int>(mesh.colors.size())) {
        throw InputError("glTF export: primitive '" + printable(p.name) +
                         "' refers to a missing stream");
      }
      const auto nv = mesh.positions[p.positions].keys[0].cols();
      if (mesh.colors[p.colors].keys[0].cols() != nv) {
        throw InputError("glTF export: primitive '" + printable(p.name) +
                         "' has colours for a different vertex count");
      }
      if (p.mode == LineMode::kLines && p.indices.size() % 2 != 0) {
        throw InputError("glTF export: primitive '" + printable(p.name) +
                         "' has an odd number of line indices");
      }
      if (p.mode == LineMode::kTriangles && p.indices.size() % 3 != 0) {
        throw InputError("glTF export: primitive '" + printable(p.name) +
                         "' has a number of triangle indices that is not a multiple of 3");
      }
      for (auto i : p.indices) {
        if (i >= nv)
          throw InputError("glTF export: primitive '" + printable(p.name) +
                           "' indexes past its vertices");
      }
    }
  }
}

bool has_translucency(const KeyedColors& c) {
  for (const auto& k : c.keys) {
    if (k.cols() && k.row(3).minCoeff() < 1.0f) return true;
  }
  return false;
}

// Whether some primitive draws position stream s (positions) or colour stream s: streams that
// none draws are left out of the file (the validator would report unused accessors).
bool stream_used(const LineMesh& mesh, std::size_t s, bool positions) {
  return std::any_of(mesh.primitives.begin(), mesh.primitives.end(), [&](const LinePrimitive& p) {
    return static_cast<std::size_t>(positions ? p.positions : p.colors) == s;
  });
}

}  // namespace

double gltf_peak_bytes(std::size_t binary_bytes, const std::filesystem::path& path) {
  const bool text = ascii_lower(path.extension().string()) == ".gltf";
  return static_cast<double>(binary_bytes) * (text ? kGltfPeakBytesPerByte : kGlbPeakBytesPerByte);
}

std::size_t gltf_buffer_bytes(const LineAnimation& a) {
  const std::size_t k = a.key_times.size();
  const std::size_t targets = k > 0 ? k - 1 : 0;
  std::size_t bytes = 0;
  for (const auto& mesh : a.meshes) {
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      const auto& s = mesh.positions[i];
      if (!s.keys.empty() && stream_used(mesh, i, true))
        bytes += 12 * static_cast<std::size_t>(s.keys[0].cols()) * (1 + targets);
    }
    for (std::size_t i = 0; i < mesh.colors.size(); ++i) {
      const auto& c = mesh.colors[i];
      if (!c.keys.empty() && stream_used(mesh, i, false))
        bytes += 16 * static_cast<std::size_t>(c.keys[0].cols()) * c.keys.size();
    }
    for (const auto& p : mesh.primitives) bytes += 4 * p.indices.size();
  }
  if (targets > 0) bytes += 4 * k + 4 * k * targets;  // times + weights
  return bytes;
}

namespace {

// A stream's accessors: its base (key 0), then one delta per morph target (none: static).
struct StreamAccessors {
  int base = -1;
  std::vector<int> deltas;
};

std::vector<StreamAccessors> position_accessors(ModelBuilder& b, const LineMesh& mesh,
                                                std::size_t nkeys) {
  std::vector<StreamAccessors> out(mesh.positions.size());
  for (std::size_t s = 0; s < mesh.positions.size(); ++s) {
    const auto& keys = mesh.positions[s].keys;
    if (keys[0].cols() == 0 || !stream_used(mesh, s, true)) continue;
    out[s].base = b.attribute<3>(keys[0], true);
    for (std::size_t j = 1; j < nkeys; ++j) {
      const Eigen::Matrix3Xf delta = keys[j] - keys[0];
      out[s].deltas.push_back(b.attribute<3>(delta, true));  // min/max required on targets too
    }
  }
  return out;
}

std::vector<StreamAccessors> colour_accessors(ModelBuilder& b, const LineMesh& mesh,
                                              std::size_t nkeys) {
  std::vector<StreamAccessors> out(mesh.colors.size());
  for (std::size_t s = 0; s < mesh.colors.size(); ++s) {
    const auto& keys = mesh.colors[s].keys;
    if (keys[0].cols() == 0 || !stream_used(mesh, s, false)) continue;
    // COLOR_0 must lie in [0, 1]; the clamp only guards against rounding in the caller's colours.
    const Eigen::Matrix4Xf base = keys[0].cwiseMax(0.0f).cwiseMin(1.0f);
    out[s].base = b.attribute<4>(base, false);
    if (keys.size() > 1) {
      for (std::size_t j = 1; j < nkeys; ++j) {
        const Eigen::Matrix4Xf delta = keys[j].cwiseMax(0.0f).cwiseMin(1.0f) - base;
        out[s].deltas.push_back(b.attribute<4>(delta, false));
      }
    }
  }
  return out;
}

// One primitive with its indices, material and morph targets; nullopt when it draws nothing
// (glTF forbids empty accessors).
std::optional<tg::Primitive> gltf_primitive(ModelBuilder& b, const LineMesh& mesh,
                                            const LinePrimitive& p,
                                            const std::vector<StreamAccessors>& pos,
                                            const std::vector<StreamAccessors>& col,
                                            std::size_t ntargets) {
  if (pos[p.positions].base < 0) return std::nullopt;
  if (p.mode != LineMode::kPoints && p.indices.empty()) return std::nullopt;
  tg::Primitive gp;
  gp.mode = p.mode == LineMode::kLines       ? TINYGLTF_MODE_LINE
            : p.mode == LineMode::kTriangles ? TINYGLTF_MODE_TRIANGLES
                                             : TINYGLTF_MODE_POINTS;
  gp.attributes["POSITION"] = pos[p.positions].base;
  gp.attributes["COLOR_0"] = col[p.colors].base;
  if (!p.indices.empty()) {
    const int v =
        b.view(p.indices.data(), 4 * p.indices.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    gp.indices =
        b.accessor(v, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, p.indices.size(), TINYGLTF_TYPE_SCALAR);
  }
  gp.material = b.material(has_translucency(mesh.colors[p.colors]), p.mode == LineMode::kTriangles);
  for (std::size_t j = 0; j < ntargets; ++j) {
    std::map<std::string, int> target{{"POSITION", pos[p.positions].deltas[j]}};
    if (!col[p.colors].deltas.empty()) target["COLOR_0"] = col[p.colors].deltas[j];
    gp.targets.push_back(std::move(target));
  }
  tg::Value::Object pextras;
  pextras["name"] = tg::Value(gltf_string(p.name));
  gp.extras = tg::Value(std::move(pextras));
  return gp;
}

// The rest pose (key 0: all weights 0) and the targets' names, which three.js and Blender use.
void set_morph_targets(tg::Mesh& gm, const LineAnimation& a) {
  const std::size_t nkeys = a.key_times.size();
  if (nkeys < 2) return;
  gm.weights.assign(nkeys - 1, 0.0);
  tg::Value::Array names;
  for (std::size_t j = 1; j < nkeys; ++j) {
    names.push_back(tg::Value("frame " + std::to_string(a.key_frames[j])));
  }
  tg::Value::Object mextras;
  mextras["targetNames"] = tg::Value(std::move(names));
  gm.extras = tg::Value(std::move(mextras));
}

// The weights track: one sampler and channel per node, key k holding the one-hot weights e_{k−1}.
void add_weights_animation(ModelBuilder& b, const LineAnimation& a, tg::Model& m) {
  const std::size_t nkeys = a.key_times.size();
  const std::size_t ntargets = nkeys - 1;
  std::vector<float> t(nkeys);
  for (std::size_t k = 0; k < nkeys; ++k) t[k] = static_cast<float>(a.key_times[k]);
  std::vector<float> w(nkeys * ntargets, 0.0f);  // key 0: the rest pose, all zeros
  for (std::size_t k = 1; k < nkeys; ++k) w[k * ntargets + (k - 1)] = 1.0f;
  const int input =
      b.accessor(b.view(t.data(), 4 * t.size(), 0), TINYGLTF_COMPONENT_TYPE_FLOAT, nkeys,
                 TINYGLTF_TYPE_SCALAR, {t.front()}, {t.back()});  // min/max required
  const int output = b.accessor(b.view(w.data(), 4 * w.size(), 0), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                w.size(), TINYGLTF_TYPE_SCALAR);  // count = keys × targets
  tg::Animation anim;
  anim.name = gltf_string(a.animation_name);
  for (std::size_t n = 0; n < m.nodes.size(); ++n) {
    if (m.nodes[n].mesh < 0) continue;  // the camera node has no weights
    tg::AnimationSampler s;
    s.input = input;
    s.output = output;
    s.interpolation = a.interpolation == KeyInterpolation::kLinear ? "LINEAR" : "STEP";
    anim.samplers.push_back(s);
    tg::AnimationChannel c;
    c.sampler = static_cast<int>(anim.samplers.size()) - 1;
    c.target_node = static_cast<int>(n);
    c.target_path = "weights";
    anim.channels.push_back(c);
  }
  m.animations.push_back(std::move(anim));
}

// One node and mesh for a LineMesh; false when it has nothing drawable (a node without a mesh
// would do nothing).
bool add_mesh_node(ModelBuilder& b, const LineAnimation& a, const LineMesh& mesh, tg::Model& m,
                   tg::Scene& scene) {
  const std::size_t nkeys = a.key_times.size();
  const std::vector<StreamAccessors> pos = position_accessors(b, mesh, nkeys);
  const std::vector<StreamAccessors> col = colour_accessors(b, mesh, nkeys);
  tg::Mesh gm;
  gm.name = gltf_string(mesh.name);
  for (const auto& p : mesh.primitives) {
    if (auto gp = gltf_primitive(b, mesh, p, pos, col, nkeys - 1))
      gm.primitives.push_back(std::move(*gp));
  }
  if (gm.primitives.empty()) return false;
  set_morph_targets(gm, a);
  m.meshes.push_back(std::move(gm));
  tg::Node node;
  node.name = gltf_string(mesh.name);
  node.mesh = static_cast<int>(m.meshes.size()) - 1;
  node.extras = to_value(mesh.extras);
  m.nodes.push_back(std::move(node));
  scene.nodes.push_back(static_cast<int>(m.nodes.size()) - 1);
  return true;
}

// The camera node (after the mesh nodes, so that node k is still mesh k).
void add_camera_node(const GltfCamera& c, tg::Model& m, tg::Scene& scene) {
  tg::Camera cam;
  cam.name = gltf_string(c.name);
  if (c.perspective) {
    cam.type = "perspective";
    cam.perspective.yfov = c.yfov;
    cam.perspective.aspectRatio = c.aspect;
    cam.perspective.znear = c.znear;
    cam.perspective.zfar = c.zfar;  // 0: tinygltf leaves it out (an infinite projection)
  } else {
    cam.type = "orthographic";
    cam.orthographic.xmag = c.xmag;
    cam.orthographic.ymag = c.ymag;
    cam.orthographic.znear = c.znear;
    cam.orthographic.zfar = c.zfar;
  }
  m.cameras.push_back(std::move(cam));
  tg::Node node;
  node.name = gltf_string(c.name);
  node.camera = static_cast<int>(m.cameras.size()) - 1;
  node.translation = {c.position.x(), c.position.y(), c.position.z()};
  if (c.rotation != Eigen::Vector4d(0, 0, 0, 1))
    node.rotation = {c.rotation[0], c.rotation[1], c.rotation[2], c.rotation[3]};
  m.nodes.push_back(std::move(node));
  scene.nodes.push_back(static_cast<int>(m.nodes.size()) - 1);
}

}  // namespace

void build_gltf_model(const LineAnimation& a, tg::Model& m) {
  check_animation(a);
  const std::size_t bytes = gltf_buffer_bytes(a);
  if (bytes > kMaxGltfBufferBytes) {
    throw InputError("glTF export: the scene needs " + std::to_string(bytes >> 20) +
                     " MiB of vertex and morph data, over the limit of " +
                     std::to_string(kMaxGltfBufferBytes >> 20) + " MiB");
  }
  m = tg::Model();
  m.asset.version = "2.0";
  m.asset.generator = "ndrender 0.1.0";
  ModelBuilder b(m);
  m.buffers[0].data.reserve(bytes + 64 * 1024);

  tg::Scene scene;
  scene.name = "ndrender";
  scene.extras = to_value(a.extras);
  for (const auto& mesh : a.meshes) add_mesh_node(b, a, mesh, m, scene);
  if (scene.nodes.empty()) throw InputError("glTF export: the scene has nothing to draw");
  if (a.camera) add_camera_node(*a.camera, m, scene);
  m.scenes.push_back(std::move(scene));
  m.defaultScene = 0;
  if (b.uses_materials()) m.extensionsUsed.push_back("KHR_materials_unlit");
  if (a.key_times.size() > 1) add_weights_animation(b, a, m);
}

void check_gltf_output_path(const fs::path& path) {
  const std::string ext = ascii_lower(path.extension().string());
  if (ext != ".glb" && ext != ".gltf") {
    throw InputError("-o " + path.string() +
                     ": the output must end in .glb (binary) or .gltf (JSON)");
  }
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw OutputError(path.string(), "is a folder, expected a .glb or .gltf file");
  // Throws OutputError for a missing or unwritable folder; the probe's temporary is removed.
  AtomicFile probe(path);
}

void write_gltf(const LineAnimation& animation, const fs::path& path) {
  check_gltf_output_path(path);
  const std::string ext = ascii_lower(path.extension().string());

  tg::Model model;
  build_gltf_model(animation, model);

  AtomicFile file(path);
  {
    AtomicFileBuffer buffer(file);
    std::ostream out(&buffer);
    out.exceptions(std::ios::badbit);  // a failed write rethrows the buffer's OutputError
    tg::TinyGLTF io;
    const bool binary = ext == ".glb";
    if (!io.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/!binary, /*writeBinary=*/binary) ||
        !out.flush()) {
      throw OutputError(path.string(), "tinygltf could not write the file");
    }
  }
  file.commit();
}

}  // namespace ndr
