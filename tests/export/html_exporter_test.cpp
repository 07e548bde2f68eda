// Tests of the HTML viewer's page as the C++ side writes it: base64, the filled template, and the
// data block (zlib, the JSON length, the aligned binary section) holding the scene's own numbers.
// What the page draws is checked in a real browser by the ViewerBrowser.* tests (tests/viewer).
#include <gtest/gtest.h>
#include <ndrender/export/base64.h>
#include <ndrender/export/html_exporter.h>
#include <ndrender/projection/framing.h>
#include <ndrender/scene/scene_loader.h>
#include <zlib.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ndr {
namespace {

std::vector<std::uint8_t> bytes(const std::string& s) { return {s.begin(), s.end()}; }

std::vector<std::uint8_t> base64_decode(const std::string& text) {
  static const std::string kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<std::uint8_t> out;
  std::uint32_t bits = 0;
  int count = 0;
  for (const char c : text) {
    const auto at = kAlphabet.find(c);
    if (at == std::string::npos) continue;  // '=' and whitespace
    bits = (bits << 6) | static_cast<std::uint32_t>(at);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out.push_back(static_cast<std::uint8_t>((bits >> count) & 255));
    }
  }
  return out;
}

TEST(Base64, Rfc4648Vectors) {
  EXPECT_EQ(base64_encode(bytes("")), "");
  EXPECT_EQ(base64_encode(bytes("f")), "Zg==");
  EXPECT_EQ(base64_encode(bytes("fo")), "Zm8=");
  EXPECT_EQ(base64_encode(bytes("foo")), "Zm9v");
  EXPECT_EQ(base64_encode(bytes("foob")), "Zm9vYg==");
  EXPECT_EQ(base64_encode(bytes("fooba")), "Zm9vYmE=");
  EXPECT_EQ(base64_encode(bytes("foobar")), "Zm9vYmFy");
}

struct PageData {
  nlohmann::ordered_json json;
  std::vector<std::uint8_t> binary;
  template <class T>
  std::vector<T> array(const nlohmann::ordered_json& ref) const {
    std::vector<T> out(ref.at("n").get<std::size_t>());
    std::memcpy(out.data(), binary.data() + ref.at("at").get<std::size_t>(),
                out.size() * sizeof(T));
    return out;
  }
};

PageData page_data(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"ndr-data\">";
  const std::size_t a = page.find(open);
  const std::size_t b = page.find("</script>", a);
  EXPECT_NE(a, std::string::npos);
  const std::vector<std::uint8_t> packed = base64_decode(page.substr(a + open.size(), b - a));
  std::vector<std::uint8_t> block(64 << 20);
  uLongf size = block.size();
  EXPECT_EQ(uncompress(block.data(), &size, packed.data(), packed.size()), Z_OK);
  block.resize(size);
  std::uint32_t length = 0;
  std::memcpy(&length, block.data(), 4);
  const std::size_t start = (4 + length + 7) / 8 * 8;
  PageData d;
  d.json = nlohmann::ordered_json::parse(block.begin() + 4, block.begin() + 4 + length);
  d.binary.assign(block.begin() + static_cast<std::ptrdiff_t>(start), block.end());
  return d;
}

TEST(HtmlExporter, FillsTheTemplateAndHoldsTheScene) {
  const Scene scene = load_scene(NDRENDER_SOURCE_DIR "/scenes/paper_fig1.json");
  const std::string page = viewer_html(scene);
  EXPECT_EQ(page.find("@NDR_"), std::string::npos);
  EXPECT_NE(page.find("<title>paper_fig1 · ndrender</title>"), std::string::npos);
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);  // nothing fetched
  const PageData d = page_data(page);
  EXPECT_EQ(d.json["dim"], 4);
  EXPECT_EQ(d.json["frames"]["last"], scene.animation.frame_count - 1);
  const SceneObject& o = scene.objects[0];
  const auto& object = d.json["objects"][0];
  const std::vector<float> v = d.array<float>(object["vertices"]["f32"]);
  ASSERT_EQ(v.size(), static_cast<std::size_t>(o.mesh.vertices.size()));
  for (Eigen::Index j = 0; j < o.mesh.vertices.cols(); ++j)
    for (Eigen::Index i = 0; i < 4; ++i)
      EXPECT_EQ(v[j * 4 + i], static_cast<float>(o.mesh.vertices(i, j)));
  // Key 1's rotation, row-major float64: the renderer's own bits.
  const std::vector<double> r = d.array<double>(object["motion"]["keys"][1]["R"]);
  const Eigen::MatrixXd& key = o.motion.keys()[1].pose.rotation;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(r[i * 4 + j], key(i, j));
  const Framing framing = fit_framing(scene, ProjectionChain(scene.camera, scene.dim));
  EXPECT_EQ(d.json["camera"]["framing"]["scale"].get<double>(), framing.scale);
}

TEST(HtmlExporter, SceneTextCannotBreakOutOfThePage) {
  Scene scene = load_scene(NDRENDER_SOURCE_DIR "/scenes/paper_fig1.json");
  scene.name = "a</title><script>x()</script>";
  scene.objects[0].name = "</script><b>";
  const std::string page = viewer_html(scene);
  EXPECT_EQ(page.find("<script>x()"), std::string::npos);
  EXPECT_EQ(page.find("</script><b>"), std::string::npos);
  EXPECT_EQ(page_data(page).json["objects"][0]["name"], "</script><b>");
}

TEST(HtmlExporter, FrameSelectionAndQuantisedPoints) {
  Scene scene = load_scene(NDRENDER_SOURCE_DIR "/scenes/paper_fig1.json");
  ViewerOptions options;
  options.frames = FrameRange{10, 20};
  const PageData d = page_data(viewer_html(scene, options));
  EXPECT_EQ(d.json["frames"]["first"], 10);
  EXPECT_EQ(d.json["frames"]["last"], 20);
  // A point set above the quantisation threshold goes in 16 bits per coordinate, within a step.
  SceneObject& o = scene.objects[0];
  const Eigen::Index count = 20000;
  o.mesh.vertices = Eigen::MatrixXd::Random(4, count);
  o.mesh.edges.clear();
  o.mesh.faces = {};
  o.trails.clear();
  const PageData q = page_data(viewer_html(scene));
  const auto& points = q.json["objects"][0]["vertices"];
  const std::vector<std::uint16_t> u = q.array<std::uint16_t>(points["u16"]);
  ASSERT_EQ(u.size(), static_cast<std::size_t>(4 * count));
  for (Eigen::Index j = 0; j < count; j += 997) {
    for (int i = 0; i < 4; ++i) {
      const double x =
          points["low"][i].get<double>() + u[j * 4 + i] * points["step"][i].get<double>();
      EXPECT_NEAR(x, o.mesh.vertices(i, j), 0.51 * points["step"][i].get<double>());
    }
  }
}

}  // namespace
}  // namespace ndr
