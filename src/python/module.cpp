// The Python module `gyrophase`: the library's scene-to-result pipeline for notebooks and
// scripts. Results are plain Python objects (dicts, lists, numbers, strings) with numpy arrays
// for the series; the units are those of the CLI's JSON (README). Errors: an InputError (bad
// input, with the CLI's message) is a ValueError; anything else a RuntimeError.
//
//   import gyrophase
//   s = gyrophase.Scene.from_toml("scene.toml")          # a path, or TOML text
//   s2 = s.with_values({"suspension.filter.T4": 0.021})  # the dotted keys of --set
//   gyrophase.spinup(s2)["speeds"]                         # [{omega, stability, ...}]
//   d = gyrophase.simulate(s2, t_end=10.0, dt=0.1)         # {"t": array, "L": array, ...}
//   img = gyrophase.figure(s2, "portrait", dpi=100)        # (H, W, 4) uint8 RGBA

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "dynamics/simulation.h"
#include "io/png.h"
#include "io/scene_file.h"
#include "io/toml_literal.h"
#include "model/error.h"
#include "pipeline/figure_request.h"
#include "pipeline/scene_drift.h"
#include "pipeline/scene_energy.h"
#include "pipeline/scene_figures.h"
#include "pipeline/scene_problem.h"
#include "pipeline/scene_suspension.h"
#include "portrait/orbit_family.h"
#include "regress/pixel_hash.h"
#include "render/renderer.h"
#include "sweep/sweep_axis.h"

namespace py = pybind11;

namespace gyrophase::python {
namespace {

// A scene: its text, name in messages and --set overrides, parsed once.
class PyScene {
 public:
  PyScene(std::string text, std::string source, std::vector<std::string> overrides)
      : text_(std::move(text)),
        source_(std::move(source)),
        overrides_(std::move(overrides)),
        scene_(ParseScene(text_, source_, overrides_)) {}

  // A path of an existing file, else TOML text.
  static PyScene FromToml(const std::string& path_or_text) {
    std::error_code ec;
    if (path_or_text.find('\n') == std::string::npos &&
        std::filesystem::is_regular_file(path_or_text, ec)) {
      const SceneText t = ReadSceneText(path_or_text);
      return PyScene(t.text, t.source, {});
    }
    return PyScene(path_or_text, "<text>", {});
  }
  static PyScene Default() { return PyScene(std::string(DefaultSceneText()), "default", {}); }

  // The same scene with KEY=VALUE overrides (as --set), the values Python numbers, strings,
  // booleans or sequences of numbers.
  PyScene WithValues(const py::dict& values) const {
    std::vector<std::string> overrides = overrides_;
    for (const auto& [key, value] : values)
      overrides.push_back(py::cast<std::string>(key) + "=" + TomlValue(value));
    return PyScene(text_, source_, overrides);
  }

  const Scene& scene() const { return scene_; }

 private:
  static std::string TomlValue(const py::handle& v) {
    if (py::isinstance<py::bool_>(v)) return py::cast<bool>(v) ? "true" : "false";
    if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v))
      return sweep::ShortestDecimal(py::cast<double>(v));
    if (py::isinstance<py::str>(v)) return io::TomlString(py::cast<std::string>(v));
    if (py::isinstance<py::sequence>(v)) {
      std::string out = "[";
      bool first = true;
      for (const auto& e : py::reinterpret_borrow<py::sequence>(v)) {
        out += (first ? "" : ", ") + TomlValue(e);
        first = false;
      }
      return out + "]";
    }
    throw InputError("with_values: " + py::cast<std::string>(py::str(v)) +
                     ": allowed: a number, a string, a boolean or a sequence of them");
  }

  std::string text_, source_;
  std::vector<std::string> overrides_;
  Scene scene_;
};

py::array_t<double> Vectors(const std::vector<Eigen::Vector3d>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto m = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) m(static_cast<py::ssize_t>(i), k) = points[i][k];
  return out;
}

py::dict SpinUp(const PyScene& s) {
  const SpinUpAnalysis a = SpinUpOfScene(s.scene());
  py::list speeds;
  std::vector<double> omegas;
  for (const StationarySpeed& v : a.speeds) {
    py::dict d;
    d["omega"] = v.omega;
    d["stability"] = std::string(ToString(v.stability));
    d["multiplicity"] = v.multiplicity;
    d["slope"] = v.slope;
    d["interval"] = py::make_tuple(v.lower, v.upper);
    speeds.append(d);
    omegas.push_back(v.omega);
  }
  py::dict closed_loop;
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    py::dict d;
    d["verdict"] = std::string(ToString(a.closed_loop[static_cast<std::size_t>(i)].verdict));
    d["margin"] = a.closed_loop[static_cast<std::size_t>(i)].margin;
    closed_loop[axes[i]] = d;
  }
  py::dict out;
  out["speeds"] = speeds;
  out["omega"] = py::array_t<double>(static_cast<py::ssize_t>(omegas.size()), omegas.data());
  out["closed_loop"] = closed_loop;
  out["isotropic"] = a.isotropic;
  out["torque_vanishes"] = a.torque_vanishes;
  return out;
}

py::dict OrbitDict(const Orbit& o) {
  py::dict d;
  d["U"] = o.U;
  d["class"] = std::string(ToString(o.orbit_class));
  d["family"] = o.family;
  d["period"] = o.period;
  d["mean_h"] = o.mean_h;
  d["mean_sigma_rate"] = o.mean_sigma_rate;
  d["points"] = Vectors(o.points);
  return d;
}

py::dict PortraitOf(const PyScene& s, int orbits) {
  PortraitOptions options;
  options.orbits_per_family = orbits;
  const Portrait p = PortraitOfScene(s.scene(), options);
  std::vector<Eigen::Vector3d> n;
  std::vector<double> U;
  py::list types;
  for (const Equilibrium& e : p.equilibria.equilibria) {
    n.push_back(e.n);
    U.push_back(e.U);
    types.append(std::string(ToString(e.type)));
  }
  py::dict equilibria;
  equilibria["n"] = Vectors(n);
  equilibria["U"] = py::array_t<double>(static_cast<py::ssize_t>(U.size()), U.data());
  equilibria["type"] = types;
  py::list orbit_list;
  for (const Orbit& o : p.orbits) orbit_list.append(OrbitDict(o));
  py::dict out;
  out["equilibria"] = equilibria;
  out["orbits"] = orbit_list;
  out["L"] = p.energy.L;
  return out;
}

py::dict OrbitOf(const PyScene& s, const std::array<double, 3>& start) {
  const Portrait p = PortraitOfScene(s.scene(), [] {
    PortraitOptions o;
    o.orbits_per_family = 0;
    return o;
  }());
  return OrbitDict(OrbitThrough(p.energy, p.equilibria, p.reeb_graph,
                                Eigen::Vector3d(start[0], start[1], start[2])));
}

py::dict Simulate(const PyScene& s, double t_end, std::optional<double> dt, double rtol,
                  const std::string& method) {
  SimulationOptions options;
  if (const auto m = ParseIntegrationMethod(method))
    options.method = *m;
  else
    throw py::value_error("simulate: method = '" + method +
                          "'; allowed: 'adams', 'bdf' or 'verner98'");
  const SceneProblem problem = MakeSceneProblem(s.scene());
  options.t_end = t_end;
  options.dt = dt;
  options.rtol = rtol;
  options.atol = rtol;
  std::vector<double> t, L, omega, rho, sigma, nx, ny, nz, h, U2;
  Simulate(problem.equations, problem.initial, options, [&](const TrajectorySample& r) {
    t.push_back(r.t);
    L.push_back(r.observed.L);
    omega.push_back(r.observed.omega);
    rho.push_back(r.observed.rho);
    sigma.push_back(r.observed.sigma);
    nx.push_back(r.state.n.x());
    ny.push_back(r.state.n.y());
    nz.push_back(r.state.n.z());
    h.push_back(r.observed.h);
    U2.push_back(r.observed.U2);
  });
  py::dict out;
  const auto column = [&](const char* name, const std::vector<double>& v) {
    out[name] = py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
  };
  column("t", t);
  column("L", L);
  column("omega", omega);
  column("rho", rho);
  column("sigma", sigma);
  column("nx", nx);
  column("ny", ny);
  column("nz", nz);
  column("h", h);
  column("U2", U2);
  return out;
}

py::dict Drift(const PyScene& s, std::optional<std::array<double, 3>> start) {
  std::optional<Eigen::Vector3d> from;
  if (start) from = Eigen::Vector3d((*start)[0], (*start)[1], (*start)[2]);
  const SceneDrift d = DriftOfScene(s.scene(), from);
  py::dict out;
  out["start_kind"] = std::string(ToString(d.drift.start));
  out["period"] = d.drift.period ? py::cast(*d.drift.period) : py::none();
  out["mean_sigma_rate"] =
      d.drift.mean_sigma_rate ? py::cast(*d.drift.mean_sigma_rate) : py::none();
  out["periodic_amplitude"] = d.drift.PeriodicAmplitude();
  return out;
}

render::Renderer& SharedRenderer() {
  static const std::unique_ptr<render::RenderContext> context =
      render::MakeContext(render::Backend::kAuto);
  static render::Renderer renderer(*context);
  return renderer;
}

py::array_t<std::uint8_t> FigureOf(const PyScene& s, const std::string& kind,
                                   const std::optional<std::string>& path, const py::kwargs& kw) {
  const auto command = ParseFigureCommand(kind);
  if (!command || *command == FigureCommand::kDemo)
    throw InputError("figure kind '" + kind + "': allowed: portrait, spinup, animate");
  std::vector<RequestOption> options;
  for (const auto& [key, value] : kw) {
    std::string name = py::cast<std::string>(key);
    for (char& c : name)
      if (c == '_') c = '-';
    const std::string text = py::isinstance<py::bool_>(value)
                                 ? (py::cast<bool>(value) ? "true" : "false")
                                 : py::cast<std::string>(py::str(value));
    options.push_back({name, text});
  }
  const FigureRequest request = ParseFigureRequest(*command, options, {"figure()", false});
  render::Renderer& renderer = SharedRenderer();
  const figure::Figure f = SceneFigure(s.scene(), request, renderer.fonts(), {"figure()", false});
  const figure::Image image = renderer.Render(f, RenderOptionsOf(request));
  if (path) io::WritePng(*path, image, {});
  py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(image.height),
                                 static_cast<py::ssize_t>(image.width), py::ssize_t{4}});
  std::memcpy(out.mutable_data(), image.rgba.data(), image.rgba.size());
  return out;
}

std::string PixelHashOf(const py::array_t<std::uint8_t, py::array::c_style>& rgba) {
  if (rgba.ndim() != 3 || rgba.shape(2) != 4)
    throw InputError("pixel_hash: allowed: an (H, W, 4) uint8 RGBA array");
  figure::Image image;
  image.height = static_cast<int>(rgba.shape(0));
  image.width = static_cast<int>(rgba.shape(1));
  image.rgba.assign(rgba.data(), rgba.data() + rgba.size());
  return regress::PixelHash(image);
}

}  // namespace
}  // namespace gyrophase::python

PYBIND11_MODULE(gyrophase, m) {
  using namespace gyrophase::python;
  m.doc() =
      "gyrophase: angular motion of an unbalanced rotor in a non-contact gyroscope "
      "suspension (Linkov & Urman 1985)";
  m.attr("__version__") = GYROPHASE_VERSION;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const gyrophase::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  py::class_<PyScene>(m, "Scene")
      .def_static("from_toml", &PyScene::FromToml, py::arg("path_or_text"),
                  "A scene from a TOML file (a path) or TOML text")
      .def_static("default", &PyScene::Default, "The built-in default scene")
      .def("with_values", &PyScene::WithValues, py::arg("values"),
           "The scene with {dotted.key: value} set over it, as --set KEY=VALUE")
      .def_property_readonly("name", [](const PyScene& s) { return s.scene().name; })
      .def_property_readonly("sha256", [](const PyScene& s) { return s.scene().sha256; })
      .def_property_readonly("overrides", [](const PyScene& s) { return s.scene().overrides; });
  m.def("spinup", &SpinUp, py::arg("scene"),
        "The spin-up analysis: stationary speeds (rad/s), their stability, the closed loop");
  m.def("portrait", &PortraitOf, py::arg("scene"), py::arg("orbits") = 4,
        "The phase portrait: equilibria (n as an (k, 3) array, U in J, type) and orbits");
  m.def("orbit", &OrbitOf, py::arg("scene"), py::arg("start"),
        "The closed orbit through start (x, y, z): period (s), mean sigma rate, points (m, 3)");
  m.def("simulate", &Simulate, py::arg("scene"), py::arg("t_end"), py::arg("dt") = py::none(),
        py::arg("rtol") = 1e-10, py::arg("method") = "adams",
        "The averaged equations from the scene's state (method 'adams', 'bdf' or 'verner98', as "
        "gyrophase simulate --method): columns t (s), L (N m s), omega (rad/s), "
        "rho, sigma (rad), nx, ny, nz, h, U2 (J) as numpy arrays (pandas.DataFrame(result))");
  m.def("drift", &Drift, py::arg("scene"), py::arg("start") = py::none(),
        "The long-run sigma drift along the orbit of start (default [spin] n)");
  m.def("figure", &FigureOf, py::arg("scene"), py::arg("kind") = "portrait",
        py::arg("path") = py::none(),
        "A figure (portrait, spinup, animate) as an (H, W, 4) uint8 RGBA array; figure options "
        "as keywords (dpi=100, style='color', no_legend=True); path: also write it as PNG");
  m.def("pixel_hash", &PixelHashOf, py::arg("rgba"),
        "The pixel hash of an RGBA array, as `gyrophase hash` prints it for a PNG");
}
