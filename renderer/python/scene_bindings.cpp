// ndrender.Scene: a built scene (scene/scene.h) and the FrameRenderer that draws its frames.
//
// Threads: a Scene is immutable once made (resized() returns a new one). Its FrameRenderer (the
// projection chain, the framing over the whole animation, the trail paths) is built once, on the
// first render, under std::call_once, and is itself immutable (frame_renderer.h). Every render
// call owns its workspace and framebuffer and releases the GIL while it draws, so any number of
// Python threads may render frames of one Scene at once; the pictures do not depend on threads.
#include "scene_bindings.h"

#include <ndrender/core/error.h>
#include <ndrender/core/parallel_for.h>
#include <ndrender/encode/gif_preview.h>
#include <ndrender/encode/image_writer.h>
#include <ndrender/encode/video_encoder.h>
#include <ndrender/encode/video_format.h>
#include <ndrender/export/gltf_exporter.h>
#include <ndrender/export/html_exporter.h>
#include <ndrender/geometry/point_table.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/output/frame_selection.h>
#include <ndrender/output/output_policy.h>
#include <ndrender/raster/framebuffer.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/render/render_animation.h>
#include <ndrender/render/render_video.h>
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_limits.h>
#include <ndrender/scene/scene_loader.h>
#include <ndrender/scene/scene_parser.h>
#include <ndrender/scene/scene_pose.h>
#include <ndrender/scene/scene_summary.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <exception>
#include <filesystem>
#include <future>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "dict_scene.h"
#include "numpy_arrays.h"
#include "python_errors.h"

namespace ndr::python {

namespace py = pybind11;
namespace fs = std::filesystem;

namespace {

// An n × m matrix as an (n, m) numpy array of its own.
py::array_t<double> matrix_array(const Eigen::MatrixXd& m) {
  py::array_t<double> out({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto view = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) view(i, j) = m(i, j);
  return out;
}

// Held by unique_ptr (the once_flag makes it neither copyable nor movable). A scene made from
// JSON text (from_json, from_dict) keeps that text: the render manifest hashes it in place of a
// scene file (output/render_manifest.h).
class PythonScene {
 public:
  explicit PythonScene(Scene scene, std::optional<SceneText> text = std::nullopt)
      : scene_(std::make_shared<const Scene>(std::move(scene))), text_(std::move(text)) {}

  const Scene& scene() const { return *scene_; }
  const std::optional<SceneText>& text() const { return text_; }

  // Built on first use; thread-safe (call with the GIL released: it may take a while).
  const FrameRenderer& renderer() const {
    std::call_once(renderer_once_,
                   [this] { renderer_ = std::make_unique<const FrameRenderer>(*scene_); });
    return *renderer_;
  }

 private:
  std::shared_ptr<const Scene> scene_;
  std::optional<SceneText> text_;
  mutable std::once_flag renderer_once_;
  mutable std::unique_ptr<const FrameRenderer> renderer_;
};

// A scene from JSON text; without a "name" it is called "scene" (the default output folder).
std::unique_ptr<PythonScene> scene_from_json(const std::string& text, const std::string& file,
                                             const std::string& directory) {
  const SceneDescription description = parse_scene(text, file, directory);
  Scene scene = build_scene(description);
  if (!description.name) scene.name = "scene";
  return std::make_unique<PythonScene>(std::move(scene), SceneText{text, directory});
}

std::string frame_range_text(int frame_count) {
  return "expected a frame 0 … " + std::to_string(frame_count - 1) + " of this " +
         std::to_string(frame_count) + "-frame animation";
}

int checked_frame(long long frame, int frame_count, const char* what) {
  if (frame < 0 || frame >= frame_count) {
    throw InputError(std::string(what) + ": " + std::to_string(frame) + " is not a frame; " +
                     frame_range_text(frame_count));
  }
  return static_cast<int>(frame);
}

// An int (a Python int or anything with __index__, as numpy's integers) or a TypeError naming
// the parameter.
long long int_argument(const py::handle& value, const char* parameter, const char* expected) {
  if (!PyFloat_Check(value.ptr()) && PyIndex_Check(value.ptr())) {
    if (PyObject* index = PyNumber_Index(value.ptr())) {
      int overflow = 0;
      const long long n = PyLong_AsLongLongAndOverflow(index, &overflow);
      Py_DECREF(index);
      if (overflow != 0)
        return overflow > 0 ? std::numeric_limits<long long>::max()
                            : std::numeric_limits<long long>::min();
      return n;
    }
    PyErr_Clear();  // an __index__ that refuses (a numpy array of several values)
  }
  throw py::type_error(std::string(parameter) + ": " + shown(value) + " is a " + type_name(value) +
                       "; expected " + expected);
}

constexpr const char* kFramesExpected = "None, an int, \"A-B\" or an iterable of ints";

// frames: None (all), an int, "A-B" (as --frames), or an iterable of ints (sorted, each once).
std::vector<int> frames_of(const py::object& frames, int frame_count) {
  if (frames.is_none()) return select_frames(frame_count, std::nullopt, std::nullopt);
  if (py::isinstance<py::str>(frames)) {
    const FrameRange range = parse_frame_range(frames.cast<std::string>(), frame_count, "frames");
    return select_frames(frame_count, range, std::nullopt);
  }
  if (!py::hasattr(frames, "__iter__")) {
    return {checked_frame(int_argument(frames, "frames", kFramesExpected), frame_count, "frames")};
  }
  std::vector<int> out;
  for (const py::handle f : py::iter(frames)) {
    out.push_back(
        checked_frame(int_argument(f, "frames", "ints in the list"), frame_count, "frames"));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  if (out.empty()) throw InputError("frames: the list is empty; expected at least one frame");
  return out;
}

int threads_of(int threads) {
  if (threads < 0) {
    throw InputError("threads: " + std::to_string(threads) +
                     " is negative; expected 0 (every core) or a count");
  }
  return threads > 0 ? threads : hardware_threads();
}

enum class PixelType { kLinearFloat, kSrgb8 };

PixelType pixel_type_of(const py::object& dtype) {
  if (dtype.is_none()) return PixelType::kLinearFloat;
  const py::dtype d = py::dtype::from_args(dtype);
  if (d.equal(py::dtype::of<float>())) return PixelType::kLinearFloat;
  if (d.equal(py::dtype::of<std::uint8_t>())) return PixelType::kSrgb8;
  throw py::type_error("dtype: " + py::str(static_cast<const py::handle&>(d)).cast<std::string>() +
                       "; expected numpy.float32 (linear, premultiplied) or numpy.uint8 (sRGB)");
}

// The framebuffer's pixels into `out` (height × width × 4): float32 as they are, or uint8 as the
// PNG writer quantises them (encode/image_writer.h), with alpha 255 where the scene is opaque.
void copy_pixels(const Framebuffer& fb, PixelType type, bool alpha, void* out) {
  const std::size_t row_values = std::size_t(fb.width()) * 4;
  if (type == PixelType::kLinearFloat) {
    auto* dst = static_cast<float*>(out);
    for (int y = 0; y < fb.height(); ++y) {
      std::memcpy(dst + y * row_values, fb.row(y), row_values * sizeof(float));
    }
    return;
  }
  auto* dst = static_cast<std::uint8_t*>(out);
  std::vector<std::uint8_t> rgb(std::size_t(fb.width()) * 3);
  for (int y = 0; y < fb.height(); ++y) {
    std::uint8_t* row = dst + y * row_values;
    if (alpha) {
      quantise_srgb8_row(fb.row(y), fb.width(), true, row);
      continue;
    }
    // An opaque scene: the PNG writer writes RGB, so quantise as it does and add alpha 255.
    quantise_srgb8_row(fb.row(y), fb.width(), false, rgb.data());
    for (int x = 0; x < fb.width(); ++x) {
      std::memcpy(row + 4 * x, rgb.data() + 3 * x, 3);
      row[4 * x + 3] = 255;
    }
  }
}

// Runs work() on its own thread with the GIL released, checking for Python signals (Ctrl-C, a
// notebook's interrupt) every 50 ms: on one, *cancel is set, work() is awaited (it finishes what
// is in flight) and the KeyboardInterrupt is raised.
template <class T, class Work>
T run_interruptible(std::atomic<bool>* cancel, Work work) {
  std::future<T> result;
  {
    py::gil_scoped_release release;
    result = std::async(std::launch::async, std::move(work));
  }
  for (;;) {
    bool ready;
    {
      py::gil_scoped_release release;
      ready = result.wait_for(std::chrono::milliseconds(50)) == std::future_status::ready;
    }
    if (ready) return result.get();
    if (PyErr_CheckSignals() != 0) {
      cancel->store(true);
      {
        py::gil_scoped_release release;
        result.wait();
      }
      try {
        result.get();
      } catch (...) {
        // The interrupt is what the user asked about; the render's own error is secondary.
      }
      throw py::error_already_set();
    }
  }
}

py::object render_frame(const PythonScene& self, long long frame_number, const py::object& dtype,
                        int threads, bool depth) {
  const Scene& scene = self.scene();
  const int frame = as_scene_error(
      [&] { return checked_frame(frame_number, scene.animation.frame_count, "frame"); });
  const PixelType type = pixel_type_of(dtype);
  const int tile_threads = threads_of(threads);
  as_scene_error([&] { return frames_in_flight_that_fit(scene, depth); });  // refuses too large
  const std::vector<py::ssize_t> shape{scene.image.height, scene.image.width, 4};
  py::array image = type == PixelType::kLinearFloat ? py::array(py::array_t<float>(shape))
                                                    : py::array(py::array_t<std::uint8_t>(shape));
  std::optional<py::array_t<float>> depth_plane;
  if (depth) depth_plane.emplace(std::vector<py::ssize_t>{scene.image.height, scene.image.width});
  void* pixels = image.mutable_data();
  float* depth_out = depth_plane ? depth_plane->mutable_data() : nullptr;
  const bool alpha = scene.image.background_alpha < 1.0f;
  // A long frame stops at Ctrl-C (a notebook's interrupt) between its tiles.
  std::atomic<bool> cancel{false};
  run_interruptible<int>(&cancel, [&] {
    return as_scene_error([&] {
      const FrameRenderer& renderer = self.renderer();
      FrameWorkspace workspace;
      Framebuffer framebuffer;
      if (!renderer.render(frame, workspace, framebuffer, depth, tile_threads, &cancel)) return 0;
      copy_pixels(framebuffer, type, alpha, pixels);
      if (depth_out) {
        for (int y = 0; y < framebuffer.height(); ++y) {
          std::memcpy(depth_out + std::size_t(y) * framebuffer.width(), framebuffer.depth_row(y),
                      std::size_t(framebuffer.width()) * sizeof(float));
        }
      }
      return 0;
    });
  });
  if (depth_plane) return py::make_tuple(image, *depth_plane);
  return image;
}

// Frame `frame`'s projected vertices of every object, in scene order: (xy, depth) with xy the
// (N, 2) pixel coordinates (x right, y down; pixel (r, c) covers [c, c + 1) × [r, r + 1)) and
// depth the (N,) depth of the projection chain (larger: farther), NaN for a vertex behind
// an eye of the camera.
py::list project_frame(const PythonScene& self, long long frame_number, int threads) {
  const Scene& scene = self.scene();
  const int frame = as_scene_error(
      [&] { return checked_frame(frame_number, scene.animation.frame_count, "frame"); });
  const int project_threads = threads_of(threads);
  std::vector<py::array_t<double>> xy, depth;
  for (const SceneObject& object : scene.objects) {
    const auto n = static_cast<py::ssize_t>(object.mesh.vertices.cols());
    xy.emplace_back(std::vector<py::ssize_t>{n, 2});
    depth.emplace_back(std::vector<py::ssize_t>{n});
  }
  std::vector<double*> xy_out, depth_out;
  for (std::size_t o = 0; o < xy.size(); ++o) {
    xy_out.push_back(xy[o].mutable_data());
    depth_out.push_back(depth[o].mutable_data());
  }
  {
    py::gil_scoped_release release;
    as_scene_error([&] {
      FrameWorkspace workspace;
      self.renderer().project(frame, workspace, FrameRenderer::DrawOrder::kAny, project_threads);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      for (std::size_t o = 0; o < xy_out.size(); ++o) {
        const auto vertices = workspace.list.geometry.vertices(static_cast<int>(o));
        for (std::size_t i = 0; i < vertices.size(); ++i) {
          const PixelVertex& v = vertices[i];
          xy_out[o][2 * i] = v.visible ? v.point.x : nan;
          xy_out[o][2 * i + 1] = v.visible ? v.point.y : nan;
          depth_out[o][i] = v.visible ? v.point.depth : nan;
        }
      }
      return 0;
    });
  }
  py::list out;
  for (std::size_t o = 0; o < xy.size(); ++o) out.append(py::make_tuple(xy[o], depth[o]));
  return out;
}

// Each warning of the output policy as a Python warning (UserWarning), as the CLI prints it
// after "ndrender: warning: ".
void warn(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) {
    if (PyErr_WarnEx(PyExc_UserWarning, printable(w, std::string::npos).c_str(), 1) != 0) {
      throw py::error_already_set();  // warnings turned into errors
    }
  }
}

std::vector<fs::path> render_to(const PythonScene& self, const fs::path& dir,
                                const py::object& frames, const std::string& format, int bits,
                                int threads, bool resume, bool clean) {
  const Scene& scene = self.scene();
  RenderOptions options;
  as_scene_error([&] {
    options.format = parse_image_format(format);
    options.frames = frames_of(frames, scene.animation.frame_count);
    return 0;
  });
  if (bits != 8 && bits != 16) {
    throw InputError("bits: " + std::to_string(bits) + "; expected 8 or 16");
  }
  options.bits = bits;
  options.threads = threads_of(threads);
  as_scene_error([&] { return plan_render_threads(scene, options); });  // refuses too large
  // The CLI's output policy (output/output_policy.h): its errors are the CLI's, not the scene's.
  OutputRequest request;
  request.folder = dir;
  request.format = options.format;
  request.bits = options.bits;
  request.frames = coverage_of(options.frames, scene.animation.frame_count);
  request.resume = resume;
  request.clean = clean;
  request.scene_text = self.text();
  ClaimedOutput claimed;
  {
    py::gil_scoped_release release;
    claimed = claim_output_folder(scene, request);
  }
  warn(claimed.warnings);
  options.output_dir = claimed.dir;
  options.resume = claimed.resume;
  std::atomic<bool> cancel{false};
  options.cancel = &cancel;
  run_interruptible<int>(&cancel, [&] {
    as_scene_error([&] { return render_animation(scene, options); });
    return 0;
  });
  std::vector<fs::path> files;
  for (int frame : options.frames) files.push_back(frame_file(scene, options, frame));
  return files;
}

// `ndrender render SCENE --video path [--quality Q]`: the same render_video(), frames streamed to
// ffmpeg with no frame files.
fs::path to_video(const PythonScene& self, const fs::path& path, const py::object& quality,
                  int threads) {
  const Scene& scene = self.scene();
  VideoOutput video;
  video.file = path;
  RenderOptions options;
  as_scene_error([&] {
    video.settings.format = parse_video_format(path);
    if (!quality.is_none()) {
      const long long q = int_argument(quality, "quality", "an int (the CRF) or None");
      if (q < std::numeric_limits<int>::min() || q > std::numeric_limits<int>::max())
        throw InputError("quality: " + std::to_string(q) + " is out of range; expected a CRF");
      video.settings.quality = static_cast<int>(q);
    }
    check_video_settings(video.settings);
    options.frames = frames_of(py::none(), scene.animation.frame_count);
    return 0;
  });
  video.ffmpeg = require_ffmpeg("to_video");
  options.threads = threads_of(threads);
  options.write_files = false;
  as_scene_error([&] { return plan_render_threads(scene, options); });  // refuses too large
  std::atomic<bool> cancel{false};
  options.cancel = &cancel;
  run_interruptible<int>(&cancel, [&] {
    as_scene_error([&] { return render_video(scene, options, video); });
    return 0;
  });
  return path;
}

// frames: None, "A-B" or range(A, B + 1), as one range of consecutive frames.
std::optional<FrameRange> frame_range_of(const py::object& frames, int frame_count) {
  if (frames.is_none()) return std::nullopt;
  const std::vector<int> selected = frames_of(frames, frame_count);
  const FrameRange range{selected.front(), selected.back()};
  if (static_cast<int>(selected.size()) != range.last - range.first + 1) {
    throw InputError(
        "frames: not one range of consecutive frames; expected \"A-B\", "
        "range(A, B + 1) or None");
  }
  return range;
}

std::string to_html(const PythonScene& self, const py::object& frames) {
  const Scene& scene = self.scene();
  ViewerOptions options;
  as_scene_error([&] {
    options.frames = frame_range_of(frames, scene.animation.frame_count);
    return 0;
  });
  py::gil_scoped_release release;
  return as_scene_error([&] { return viewer_html(scene, options); });
}

void export_gltf_file(const PythonScene& self, const fs::path& path, const py::object& frames,
                      int max_keys, bool step) {
  const Scene& scene = self.scene();
  GltfExportOptions options;
  options.max_keys = max_keys;
  options.interpolation = step ? KeyInterpolation::kStep : KeyInterpolation::kLinear;
  as_scene_error([&] {
    options.frames = frame_range_of(frames, scene.animation.frame_count);
    if (max_keys < 2 || max_keys > kMaxGltfMaxKeys) {
      throw InputError("max_keys: " + std::to_string(max_keys) + "; expected 2 … " +
                       std::to_string(kMaxGltfMaxKeys));
    }
    return 0;
  });
  py::gil_scoped_release release;
  as_scene_error([&] {
    export_gltf(scene, path, options);
    return 0;
  });
}

// A scene from a dict of the scene file's form. The dict goes through json.dumps (numpy arrays and
// numbers become lists and numbers), except the point sets' and meshes' arrays, which go to the
// builder as they are; an error names the key path in the dict ("<dict>:
// /objects/0/style/edge_width: ..."), not a place in that text.
std::unique_ptr<PythonScene> scene_from_dict(const py::object& d, const fs::path& directory) {
  if (!py::isinstance<py::dict>(d)) {
    throw py::type_error("d: " + shown(d) + " is a " + type_name(d) +
                         "; expected a dict of the scene file's form");
  }
  DictScene dict = as_scene_error([&] { return dict_scene(d.cast<py::dict>()); });
  py::gil_scoped_release release;
  try {
    return as_scene_error([&] {
      SceneDescription description = parse_scene(dict.text, "<dict>", directory.string());
      dict.attach_arrays(description);
      Scene scene = build_scene(description);
      if (!description.name) scene.name = "scene";
      return std::make_unique<PythonScene>(std::move(scene),
                                           SceneText{std::move(dict.text), directory.string()});
    });
  } catch (const SceneInputError& e) {
    if (e.where().json_path.empty() || e.where().file != "<dict>") throw;
    SourceLocation at;
    at.file = "<dict>";
    at.json_path = e.where().json_path;
    throw SceneInputError(e.relocated(at));
  }
}

std::unique_ptr<PythonScene> resized(const PythonScene& self, int width, int height) {
  Scene scene = self.scene();
  as_scene_error([&] {
    check_image_size(width, height, "width/height");
    return 0;
  });
  scene.image.width = width;
  scene.image.height = height;
  return std::make_unique<PythonScene>(std::move(scene), self.text());
}

// `object` if the scene has it; IndexError otherwise.
std::size_t checked_object(const PythonScene& s, std::size_t object) {
  if (object >= s.scene().objects.size())
    throw py::index_error("object " + std::to_string(object) + " of a scene with " +
                          std::to_string(s.scene().objects.size()) + " objects");
  return object;
}

const char* const kSceneDoc = R"(A built ndrender scene (the format: scenes/README.md).

Scene.load(path) and Scene.from_dict(d) raise SceneError, with .file, .line, .column, .pointer
and .message, for any problem of the scene. A Scene is immutable (resized() returns a new one);
any number of threads may render frames of one Scene at once: every render releases the GIL.)";

}  // namespace

void bind_scenes(py::module_& m) {
  py::class_<PythonScene>(m, "Scene", kSceneDoc)
      .def_static(
          "load",
          [](const fs::path& path) {
            py::gil_scoped_release release;
            return std::make_unique<PythonScene>(as_scene_error([&] { return load_scene(path); }));
          },
          py::arg("path"),
          "Reads, checks and builds a scene file (JSON with comments), as `ndrender check` does; "
          "relative file names in it are relative to its folder.")
      .def_static(
          "from_json",
          [](const std::string& text, const std::string& file, const fs::path& directory) {
            py::gil_scoped_release release;
            return as_scene_error([&] { return scene_from_json(text, file, directory.string()); });
          },
          py::arg("text"), py::arg("file") = "<json>", py::arg("directory") = ".",
          "A scene from JSON text; `file` names it in errors, `directory` is where its relative "
          "file names point. Without a \"name\" the scene is called \"scene\".")
      .def_static("from_dict", &scene_from_dict, py::arg("d"), py::arg("directory") = ".",
                  "A scene from a dict of the scene file's form (numpy arrays allowed as values). "
                  "Errors name \"<dict>\" and the key path, e.g. \"<dict>: "
                  "/objects/0/style/edge_width: ...\" (SceneError's .pointer). Without a \"name\" "
                  "the scene is called \"scene\".")
      .def_property_readonly("name", [](const PythonScene& s) { return s.scene().name; })
      .def_property_readonly("source", [](const PythonScene& s) { return s.scene().source_path; })
      .def_property_readonly(
          "dim", [](const PythonScene& s) { return s.scene().dim; }, "n")
      .def_property_readonly("frame_count",
                             [](const PythonScene& s) { return s.scene().animation.frame_count; })
      .def_property_readonly("fps", [](const PythonScene& s) { return s.scene().animation.fps; })
      .def_property_readonly("width", [](const PythonScene& s) { return s.scene().image.width; })
      .def_property_readonly("height", [](const PythonScene& s) { return s.scene().image.height; })
      .def_property_readonly(
          "objects",
          [](const PythonScene& s) {
            std::vector<std::string> names;
            for (const SceneObject& o : s.scene().objects) names.push_back(o.name);
            return names;
          },
          "The objects' names, in scene order.")
      .def_property_readonly(
          "summary", [](const PythonScene& s) { return summarize_scene(s.scene()); },
          "What `ndrender check` prints: n, frames, image, objects and the estimated cost.")
      .def(
          "pose",
          [](const PythonScene& s, double frame, std::size_t object) {
            const Pose p = object_pose(s.scene(), checked_object(s, object), frame);
            py::array_t<double> t(static_cast<py::ssize_t>(p.translation.size()));
            std::copy(p.translation.data(), p.translation.data() + p.translation.size(),
                      t.mutable_data());
            return py::make_tuple(matrix_array(p.rotation), t);
          },
          py::arg("frame"), py::arg("object") = 0,
          "(R, t) of object `object` at `frame` (any real frame): world = R @ p + t, R an (n, n) "
          "rotation, t an (n,) vector; what `ndrender check` reports and every renderer uses.")
      .def(
          "projection_frame",
          [](const PythonScene& s, double frame, std::size_t object) {
            return matrix_array(
                object_projection_frame(s.scene(), checked_object(s, object), frame));
          },
          py::arg("frame"), py::arg("object") = 0,
          "The (n, d) frame F of object `object` at `frame`: the first d rows of the view rotation "
          "(camera Rᵀ @ object R), transposed, d = 2 for an orthographic camera, else 3; an "
          "orthographic picture of a point p is F.T @ p, up to translation and scale.")
      .def("resized", &resized, py::arg("width"), py::arg("height"),
           "The same scene at another image size (as `ndrender render --width W --height H`).")
      .def("render", &render_frame, py::arg("frame"), py::arg("dtype") = py::none(),
           py::arg("threads") = 0, py::arg("depth") = false,
           R"(Frame `frame` as an (height, width, 4) numpy array.

A new array each call: the frame is drawn into a framebuffer of its own and copied out (float32)
or quantised out (uint8), so the array is the caller's to keep or change.
dtype=numpy.float32 (the default): linear light, premultiplied RGBA, the framebuffer's values.
dtype=numpy.uint8: sRGB with straight alpha, quantised as the PNG writer does (alpha 255 when the
scene's background is opaque), so it equals the PNG `ndrender render` writes.
threads: how many threads draw the frame's tiles (0: every core); the picture is the same for any
count. depth=True also returns the (height, width) float32 depth plane (+inf where nothing was
drawn), the EXR's Z channel: (image, depth). The GIL is released while drawing; Ctrl-C (a notebook's
interrupt) stops the frame between its tiles and raises KeyboardInterrupt.)")
      .def("project", &project_frame, py::arg("frame"), py::arg("threads") = 0,
           R"(Frame `frame`'s projected vertices, for overlays and hit tests: one (xy, depth)
pair for each object, in scene order (as `objects`).

xy: (N, 2) float64 pixel coordinates of the object's N vertices in the rendered image (x to the
right, y down; pixel (row r, column c) covers [c, c + 1) × [r, r + 1), so the vertex is in pixel
floor(xy); matplotlib's imshow centres pixels on integers: plot xy - 0.5 on it); depth:
(N,) float64, the projection chain's depth (larger: farther). NaN for a vertex behind an eye of
the camera. The positions are those render(frame) draws. threads: 0 for every core.)")
      .def("render_to", &render_to, py::arg("dir"), py::arg("frames") = py::none(),
           py::arg("format") = "png", py::arg("bits") = 8, py::arg("threads") = 0,
           py::arg("resume") = false, py::arg("clean") = false,
           R"(Renders frames into files dir/frame_0000.png ..., as `ndrender render SCENE -o dir`.

frames: None (all), an int, "A-B" (as --frames) or an iterable of frame numbers. format: "png" or
"exr"; bits: 8 or 16 (PNG). threads: 0 for every core. The folder follows the CLI's rules: its
manifest dir/ndrender.json says which render it holds; resume=True skips complete frames, and
raises InputError (as --resume exits 2) when the manifest is another scene's, size's or format's;
clean=True first removes an earlier render's frames and manifest (as --clean); frame files
outside the animation are a UserWarning.
Returns the files' paths. Frames are written atomically; the GIL is released, and Ctrl-C (or a
notebook's interrupt) finishes the frames in flight and raises KeyboardInterrupt.)")
      .def("to_video", &to_video, py::arg("path"), py::arg("quality") = py::none(),
           py::arg("threads") = 0,
           R"(Renders the whole animation into a video, as `ndrender render SCENE --video path`.

The format is the extension's: .mp4 (H.264, yuv420p, BT.709), .webm (VP9), .mov (ProRes 4444, with
alpha when the background is transparent) or .gif (one palette). quality: the CRF (mp4 0-51,
webm 0-63; None for the format's default). Frames go straight to Debian's ffmpeg (an
ndrender.Error names the package when it is missing); no frame file is written, and the video is
renamed into place only once ffmpeg has finished. Returns the path. The GIL is released.)")
      .def("export_gltf", &export_gltf_file, py::arg("path"), py::arg("frames") = py::none(),
           py::arg("max_keys") = kDefaultGltfMaxKeys, py::arg("step") = false,
           "Writes the animation as glTF (.glb or .gltf), as `ndrender export gltf`: frames is "
           "None, \"A-B\" or range(A, B + 1); at most max_keys keyed frames; step=True holds each "
           "key instead of cross-fading.")
      .def(
          "to_html", &to_html, py::arg("frames") = py::none(),
          R"(The HTML viewer of `ndrender export html`, as one self-contained string: the page draws
the frames with WebGL2 in the browser, plays them, and turns the scene in n-D with the mouse.
frames: None (all), "A-B" or range(A, B + 1). Jupyter shows it through _repr_html_ (an iframe).)")
      .def("__repr__", [](const PythonScene& s) {
        const Scene& scene = s.scene();
        return "<ndrender.Scene '" + printable(scene.name) + "': " + std::to_string(scene.dim) +
               "-D, " + std::to_string(scene.objects.size()) + " objects, " +
               std::to_string(scene.animation.frame_count) + " frames, " +
               std::to_string(scene.image.width) + "x" + std::to_string(scene.image.height) + ">";
      });

  m.def(
      "write_gif",
      [](const std::vector<fs::path>& frames, const fs::path& target, double fps, int max_size) {
        if (frames.empty()) throw InputError("frames: no frame files; expected at least one");
        if (!(fps > 0)) throw InputError("fps: not positive; expected frames per second > 0");
        if (max_size < 1) throw InputError("max_size: below 1; expected a size in pixels");
        py::gil_scoped_release release;
        return write_gif_preview(frames, target, fps, max_size);
      },
      py::arg("frames"), py::arg("target"), py::arg("fps"), py::arg("max_size") = 640,
      "An animated GIF from frame files (PNG or EXR), as `ndrender render --gif` writes it: "
      "scaled down in linear light to fit max_size × max_size, looping forever; above 50 fps "
      "every k-th frame, k = ceil(fps / 50). Returns the frame rate it plays at, fps / k.");
}

}  // namespace ndr::python
