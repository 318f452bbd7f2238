// The Python module `refsplat` (docs/python.md): render a scene (a dict, a
// JSON text or a scene file) with an optional numpy volume to a numpy image,
// record and replay DrawLists, compare images. Errors are Python exceptions
// with the command line's messages (ValueError for bad values and keys,
// RuntimeError for files); the GIL is released while refsplat works.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <optional>
#include <string>

#include "io/drawlist_file.h"
#include "io/image_compare.h"
#include "io/image_io.h"
#include "io/scene_file.h"
#include "io/scene_volume.h"
#include "splat/frame.h"
#include "util/version.h"

namespace py = pybind11;
using namespace refsplat;

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

// The scene and the keys it was given with (to know what a volume's field
// is to be called).
struct SceneInput {
  Scene scene;
  py::dict keys;
};

SceneInput to_scene(const py::object& scene) {
  const py::module_ json = py::module_::import("json");
  SceneInput in;
  if (py::isinstance<py::dict>(scene)) {
    in.keys = scene.cast<py::dict>();
    const std::string text = json.attr("dumps")(scene).cast<std::string>();
    in.scene = parse_scene(text);
    return in;
  }
  if (!py::isinstance<py::str>(scene)) throw py::type_error("scene: expected a dict, a JSON text or a scene file's path");
  const std::string s = scene.cast<std::string>();
  std::error_code ec;
  if (s.find('{') == std::string::npos && std::filesystem::is_regular_file(s, ec)) {
    in.scene = read_scene_file(s);
    in.keys = json.attr("loads")(py::module_::import("pathlib").attr("Path")(s).attr("read_text")()).cast<py::dict>();
    return in;
  }
  if (s.find('{') == std::string::npos) throw std::runtime_error(s + ": no such scene file");
  in.scene = parse_scene(s);
  in.keys = json.attr("loads")(s).cast<py::dict>();
  return in;
}

// A numpy volume: (nz, ny, nx) scalars or (nz, ny, nx, 3) vectors on a grid
// of unit spacing from the origin, through the same steps as a file's data
// (data.vector_scale, data.vertical). The scalar is called as the scene's
// "scalar" says, else "data"; a vector as its "vector" says, else "vector",
// and the scalar defaults to its magnitude.
Volume to_volume(SceneInput& in, const FloatArray& a) {
  if (!in.scene.file.empty()) throw py::value_error("give the scene a data file or a volume, not both");
  if (a.ndim() != 3 && !(a.ndim() == 4 && a.shape(3) == 3))
    throw py::value_error("volume: expected an array of shape (nz, ny, nx) or (nz, ny, nx, 3)");
  const int nz = int(a.shape(0)), ny = int(a.shape(1)), nx = int(a.shape(2));
  TimeSeries series;
  series.grid = std::make_shared<const Grid>(Grid::regular({nx, ny, nz}));
  Volume v(series.grid);
  std::vector<float> data(a.data(), a.data() + a.size());
  if (a.ndim() == 3) {
    const std::string name = in.keys.contains("scalar") ? in.scene.scalar : "data";
    v.add_scalar(name, std::move(data));
    in.scene.scalar = name;
  } else {
    const std::string name = in.keys.contains("vector") ? in.scene.vector : "vector";
    v.add_vector(name, std::move(data));
    in.scene.vector = name;
    if (!in.keys.contains("scalar")) in.scene.scalar = name + "_magnitude";
  }
  series.steps.push_back(std::move(v));
  return scene_volume_of_step(in.scene, series, 0);
}

// Top-down H x W x 4 float32, as the image files are.
py::array_t<float> to_array(const Framebuffer& fb) {
  const int w = fb.width(), h = fb.height();
  py::array_t<float> out({h, w, 4});
  auto o = out.mutable_unchecked<3>();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Rgba c = fb.color(x, h - 1 - y);
      for (int k = 0; k < 4; ++k) o(y, x, k) = c[size_t(k)];
    }
  return out;
}

ImageF to_image(const py::object& image) {
  if (py::isinstance<py::str>(image)) return read_image(image.cast<std::string>());
  const FloatArray a = image.cast<FloatArray>();
  if (a.ndim() != 3 || (a.shape(2) != 3 && a.shape(2) != 4))
    throw py::value_error("image: expected a path or an array of shape (h, w, 3) or (h, w, 4)");
  ImageF im;
  im.height = int(a.shape(0));
  im.width = int(a.shape(1));
  const int ch = int(a.shape(2));
  im.rgba.resize(size_t(im.width) * size_t(im.height) * 4, 1.0f);
  auto v = a.unchecked<3>();
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      for (int k = 0; k < ch; ++k) im.rgba[(size_t(y) * size_t(im.width) + size_t(x)) * 4 + size_t(k)] = v(y, x, k);
  return im;
}

SceneRenderer make_renderer(const py::object& scene, const std::optional<FloatArray>& volume, int threads) {
  SceneInput in = to_scene(scene);
  if (threads != 0) in.scene.threads = threads;
  std::optional<Volume> v;
  if (volume) v.emplace(to_volume(in, *volume));
  py::gil_scoped_release release;
  return SceneRenderer(in.scene, v ? std::move(*v) : load_scene_volume(in.scene));
}

struct DiffResult {
  CompareResult fail, warn;
  double fail_threshold, warn_threshold;
  std::string verdict;  // "pass", "warn", "fail", "size"
};

}  // namespace

PYBIND11_MODULE(refsplat, m) {
  m.doc() = "refsplat: a deterministic software renderer for splat-based volume visualisation";
  m.attr("__version__") = REFSPLAT_VERSION;

  py::class_<DrawList>(m, "DrawList", "A recorded frame: state changes and primitives in window coordinates")
      .def_property_readonly("width", &DrawList::width)
      .def_property_readonly("height", &DrawList::height)
      .def_property_readonly("primitives", &DrawList::primitive_count)
      .def("save", [](const DrawList& dl, const std::string& path) { write_drawlist_file(dl, path); }, py::arg("path"),
           "Writes the DrawList as an .rsdl file (docs/drawlist-format.md).");

  m.def(
      "render",
      [](const py::object& scene, const std::optional<FloatArray>& volume, int threads, int frame) {
        const SceneRenderer r = make_renderer(scene, volume, threads);
        std::optional<Framebuffer> fb;
        {
          py::gil_scoped_release release;
          fb.emplace(r.render(frame, RasterOptions{}));
        }
        return to_array(*fb);
      },
      py::arg("scene"), py::arg("volume") = py::none(), py::arg("threads") = 0, py::arg("frame") = 0,
      "Renders a scene (dict, JSON text or scene file path), optionally with a numpy volume, to an (h, w, 4) float32 "
      "array, top row first.");
  m.def(
      "record",
      [](const py::object& scene, const std::optional<FloatArray>& volume, int threads, int frame) {
        const SceneRenderer r = make_renderer(scene, volume, threads);
        py::gil_scoped_release release;
        return r.draw_list(frame);
      },
      py::arg("scene"), py::arg("volume") = py::none(), py::arg("threads") = 0, py::arg("frame") = 0,
      "The DrawList a scene draws.");
  m.def(
      "replay",
      [](const py::object& what, int threads, const std::string& framebuffer) {
        if (framebuffer != "float" && framebuffer != "unorm8") throw py::value_error("framebuffer: expected \"float\" or \"unorm8\"");
        std::optional<DrawList> loaded;
        if (py::isinstance<py::str>(what)) loaded.emplace(read_drawlist_file(what.cast<std::string>()));
        const DrawList& dl = loaded ? *loaded : what.cast<const DrawList&>();
        std::optional<Framebuffer> fb;
        {
          py::gil_scoped_release release;
          fb.emplace(dl.width(), dl.height(), framebuffer == "float" ? ColorFormat::Float32 : ColorFormat::Unorm8);
          RasterOptions o;
          o.threads = threads;
          rasterize(dl, *fb, o);
        }
        return to_array(*fb);
      },
      py::arg("drawlist"), py::arg("threads") = 0, py::arg("framebuffer") = "float",
      "Renders a DrawList (or an .rsdl file) to an (h, w, 4) float32 array.");

  py::class_<DiffResult>(m, "DiffResult", "refsplat diff's statistics and verdict")
      .def_property_readonly("mean_error", [](const DiffResult& d) { return d.fail.mean_error; })
      .def_property_readonly("rms_error", [](const DiffResult& d) { return d.fail.rms_error; })
      .def_property_readonly("psnr", [](const DiffResult& d) { return d.fail.psnr; })
      .def_property_readonly("max_error", [](const DiffResult& d) { return d.fail.max_error; })
      .def_property_readonly("max_pixel", [](const DiffResult& d) { return py::make_tuple(d.fail.max_x, d.fail.max_y); })
      .def_property_readonly("max_channel", [](const DiffResult& d) { return std::string(1, "RGBA"[d.fail.max_channel]); })
      .def_property_readonly("pixels", [](const DiffResult& d) { return d.fail.pixels; })
      .def_property_readonly("pixels_over_fail", [](const DiffResult& d) { return d.fail.pixels_over; })
      .def_property_readonly("pixels_over_warn", [](const DiffResult& d) { return d.warn.pixels_over; })
      .def_readonly("verdict", &DiffResult::verdict)
      .def("__bool__", [](const DiffResult& d) { return d.verdict == "pass"; })
      .def("__repr__", [](const DiffResult& d) {
        return "<DiffResult " + d.verdict + ": max error " + std::to_string(d.fail.max_error) + ", " +
               std::to_string(d.fail.pixels_over) + " pixels over " + std::to_string(d.fail_threshold) + ">";
      });
  m.def(
      "diff",
      [](const py::object& a, const py::object& b, double fail, double warn, double failpercent, double warnpercent) {
        const ImageF ia = to_image(a), ib = to_image(b);
        py::gil_scoped_release release;
        DiffResult d;
        d.fail_threshold = fail;
        d.warn_threshold = warn;
        d.fail = compare_images(ia, ib, fail);
        if (d.fail.size_mismatch) {
          d.verdict = "size";
          return d;
        }
        d.warn = compare_images(ia, ib, warn);
        const double fail_pct = 100.0 * double(d.fail.pixels_over) / double(d.fail.pixels);
        const double warn_pct = 100.0 * double(d.warn.pixels_over) / double(d.warn.pixels);
        d.verdict = d.fail.pixels_over > 0 && fail_pct > failpercent   ? "fail"
                    : d.warn.pixels_over > 0 && warn_pct > warnpercent ? "warn"
                                                                       : "pass";
        return d;
      },
      py::arg("a"), py::arg("b"), py::arg("fail") = 1e-6, py::arg("warn") = 1e-6, py::arg("failpercent") = 0.0,
      py::arg("warnpercent") = 0.0,
      "Compares two images (paths or arrays) as `refsplat diff` does; the result's verdict is pass, warn, fail or size.");
}
