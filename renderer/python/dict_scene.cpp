#include "dict_scene.h"

#include <ndrender/core/error.h>
#include <pybind11/numpy.h>

#include <cstring>
#include <optional>

#include "python_errors.h"

namespace ndr::python {

namespace py = pybind11;

namespace {

std::string dict_pointer(std::size_t object, const std::string& key) {
  return "/objects/" + std::to_string(object) + "/shape/" + key;
}

[[noreturn]] void dict_error(std::size_t object, const std::string& key, const std::string& what) {
  SourceLocation at;
  at.file = "<dict>";
  at.json_path = dict_pointer(object, key);
  throw SceneInputError(InputError(at, what));
}

// X as dim × N doubles: one copy of the array (a C-ordered (N, n) array of float64 is an n × N
// column-major matrix, so the copy is a memcpy).
Eigen::MatrixXd point_matrix(const py::object& points, std::size_t object, py::object& digest) {
  const py::module_ np = py::module_::import("numpy");
  py::array array;
  try {
    array = np.attr("ascontiguousarray")(points, py::arg("dtype") = np.attr("float64"));
  } catch (const py::error_already_set&) {
    throw py::type_error("d: " + dict_pointer(object, "points") + ": " + shown(points) + " is a " +
                         type_name(points) + "; expected an (N, n) array of numbers");
  }
  if (array.ndim() != 2 || array.shape(0) < 1) {
    dict_error(object, "points",
               "the points are an array of shape " +
                   py::str(array.attr("shape")).cast<std::string>() +
                   "; expected (N, n): one row a point, N ≥ 1");
  }
  digest.attr("update")(array.attr("data"));
  Eigen::MatrixXd m(array.shape(1), array.shape(0));
  std::memcpy(m.data(), array.data(), std::size_t(m.size()) * sizeof(double));
  return m;
}

SourceLocation dict_location(std::size_t object, const std::string& key) {
  SourceLocation at;
  at.file = "<dict>";
  at.json_path = dict_pointer(object, key);
  return at;
}

// An (M, width) array of integers (width 0: any) as M·width int64s; nullopt when `values` is not
// a numpy array of integers with two axes (a list of lists: read as JSON instead).
std::optional<std::vector<std::int64_t>> index_array(const py::handle& values, std::size_t object,
                                                     const std::string& key, int width,
                                                     int& columns, py::object& digest) {
  if (!py::isinstance<py::array>(values)) return std::nullopt;
  const py::array array = py::reinterpret_borrow<py::array>(values);
  const char kind = array.dtype().kind();
  if (kind != 'i' && kind != 'u') {
    throw py::type_error("d: " + dict_pointer(object, key) + ": an array of dtype " +
                         py::str(array.dtype()).cast<std::string>() +
                         "; expected integers (vertex indices)");
  }
  if (array.ndim() != 2 || (width > 0 && array.shape(1) != width) ||
      (width == 0 && array.shape(1) < 3)) {
    dict_error(object, key,
               "the indices are an array of shape " +
                   py::str(array.attr("shape")).cast<std::string>() + "; expected (M, " +
                   (width > 0 ? std::to_string(width) : std::string("k ≥ 3")) + ")");
  }
  const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast> ints(array);
  digest.attr("update")(ints.attr("data"));
  columns = static_cast<int>(array.shape(1));
  return std::vector<std::int64_t>(ints.data(), ints.data() + ints.size());
}

// The mesh's arrays, when its vertices are a numpy array; the keys they came from are removed
// from `shape`.
std::shared_ptr<MeshArrays> mesh_arrays(py::dict& shape, std::size_t object, py::object& digest) {
  auto a = std::make_shared<MeshArrays>();
  const py::module_ np = py::module_::import("numpy");
  const py::array vertices = np.attr("ascontiguousarray")(shape["vertices"]);
  const char kind = vertices.dtype().kind();
  if ((kind != 'i' && kind != 'u' && kind != 'f') || vertices.ndim() != 2) {
    dict_error(object, "vertices",
               "the vertices are an array of shape " +
                   py::str(vertices.attr("shape")).cast<std::string>() + " and dtype " +
                   py::str(vertices.dtype()).cast<std::string>() +
                   "; expected (N, n) numbers: one row a vertex");
  }
  const py::array_t<double, py::array::c_style | py::array::forcecast> v(vertices);
  digest.attr("update")(v.attr("data"));
  a->vertices.resize(v.shape(1), v.shape(0));
  std::memcpy(a->vertices.data(), v.data(), std::size_t(a->vertices.size()) * sizeof(double));
  a->vertices_where = dict_location(object, "vertices");
  PyDict_DelItemString(shape.ptr(), "vertices");
  int columns = 0;
  if (shape.contains("edges")) {
    a->edges = index_array(shape["edges"], object, "edges", 2, columns, digest);
    a->edges_where = dict_location(object, "edges");
    if (a->edges) PyDict_DelItemString(shape.ptr(), "edges");
  }
  if (shape.contains("faces")) {
    a->faces = index_array(shape["faces"], object, "faces", 0, a->face_size, digest);
    a->faces_where = dict_location(object, "faces");
    if (a->faces) PyDict_DelItemString(shape.ptr(), "faces");
  }
  return a;
}

PointTableColumn data_column(const std::string& name, const py::handle& values, std::size_t object,
                             py::object& digest) {
  const py::module_ np = py::module_::import("numpy");
  const py::array array = np.attr("asarray")(values);
  const std::string key = "data/" + name;
  if (array.ndim() != 1) {
    dict_error(object, key,
               "column \"" + printable(name, 40) + "\" is an array of shape " +
                   py::str(array.attr("shape")).cast<std::string>() +
                   "; expected one value a point, shape (N,)");
  }
  PointTableColumn c;
  c.name = name;
  const char kind = array.dtype().kind();
  if (kind == 'b' || kind == 'i' || kind == 'u' || kind == 'f') {
    const py::array_t<double, py::array::c_style | py::array::forcecast> numbers(array);
    digest.attr("update")(numbers.attr("data"));
    c.numbers.assign(numbers.data(), numbers.data() + numbers.size());
  } else {
    for (const py::handle v : array.attr("tolist")()) {
      if (!py::isinstance<py::str>(v)) {
        throw py::type_error("d: " + dict_pointer(object, key) + ": " + shown(v) + " is a " +
                             type_name(v) + "; expected numbers or strings");
      }
      c.texts.push_back(v.cast<std::string>());
      digest.attr("update")(py::bytes(c.texts.back() + '\0'));
    }
  }
  return c;
}

// d with each point set's and mesh's arrays taken out (into `out`, `meshes`), so json.dumps sees
// none of them.
py::dict without_arrays(const py::dict& d, std::vector<DictScene::Points>& out,
                        std::vector<DictScene::Mesh>& meshes, py::object& digest) {
  py::dict copy = d.attr("copy")();  // copies: the caller's dicts stay as they are
  if (!copy.contains("objects") || !py::isinstance<py::list>(copy["objects"])) return copy;
  py::list objects;
  std::size_t i = 0;
  for (const py::handle o : copy["objects"].cast<py::list>()) {
    py::object object = py::reinterpret_borrow<py::object>(o);
    if (py::isinstance<py::dict>(o) && o.contains("shape") &&
        py::isinstance<py::dict>(o["shape"]) && o["shape"].contains("points")) {
      py::dict shape = o["shape"].attr("copy")();
      auto table = std::make_shared<PointTable>();
      table->points = point_matrix(shape["points"], i, digest);
      if (shape.contains("data")) {
        if (!py::isinstance<py::dict>(shape["data"])) {
          throw py::type_error("d: " + dict_pointer(i, "data") + ": expected a dict of columns");
        }
        for (const auto& [name, values] : shape["data"].cast<py::dict>()) {
          table->columns.push_back(data_column(py::str(name), values, i, digest));
        }
        PyDict_DelItemString(shape.ptr(), "data");
      }
      PyDict_DelItemString(shape.ptr(), "points");
      py::dict object_copy = o.attr("copy")();
      object_copy["shape"] = shape;
      object = object_copy;
      out.push_back({i, std::move(table)});
    } else if (py::isinstance<py::dict>(o) && o.contains("shape") &&
               py::isinstance<py::dict>(o["shape"]) && o["shape"].contains("vertices") &&
               py::isinstance<py::array>(o["shape"]["vertices"])) {
      py::dict shape = o["shape"].attr("copy")();
      std::shared_ptr<MeshArrays> arrays = mesh_arrays(shape, i, digest);
      py::dict object_copy = o.attr("copy")();
      object_copy["shape"] = shape;
      object = object_copy;
      meshes.push_back({i, std::move(arrays)});
    }
    objects.append(object);
    ++i;
  }
  copy["objects"] = objects;
  return copy;
}

}  // namespace

DictScene dict_scene(const py::dict& d) {
  const py::cpp_function plain([](const py::object& o) -> py::object {
    if (py::hasattr(o, "tolist")) return o.attr("tolist")();
    throw py::type_error("d: " + shown(o) + " is a " + type_name(o) +
                         ", which is not JSON; expected dicts, lists, strings, numbers, bools, "
                         "None or numpy arrays");
  });
  DictScene out;
  py::object digest = py::module_::import("hashlib").attr("sha256")();
  const py::dict rest = without_arrays(d, out.points, out.meshes, digest);
  out.text = py::module_::import("json")
                 .attr("dumps")(rest, py::arg("indent") = 2, py::arg("allow_nan") = false,
                                py::arg("default") = plain)
                 .cast<std::string>();
  if (!out.points.empty() || !out.meshes.empty()) {
    out.text += "\n// the point sets' and meshes' arrays: sha256 " +
                digest.attr("hexdigest")().cast<std::string>();
  }
  return out;
}

void DictScene::attach_arrays(SceneDescription& description) const {
  for (const Points& p : points) {
    if (p.object < description.objects.size())
      description.objects[p.object].shape.point_table = p.table;
  }
  for (const Mesh& m : meshes) {
    if (m.object < description.objects.size())
      description.objects[m.object].shape.mesh_arrays = m.arrays;
  }
}

}  // namespace ndr::python
