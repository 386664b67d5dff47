// A loaded config (hdisim.load) and the solves that build their case from it:
// pressure, steady and modes, each as the CLI's command computes it.
#include "bindings.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/modes/modes_run.hpp"
#include "hdisim/results/case_solutions.hpp"
#include "hdisim/sections/run_schema.hpp"
#include "hdisim/text.hpp"

namespace hdisim::python {

namespace {

// One value in TOML syntax.
std::string toml_value(const py::handle& v, const std::string& key) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
  // repr is the shortest text that reads back as the same double ("1e-08", "inf").
  if (py::isinstance<py::float_>(v)) return py::repr(v).cast<std::string>();
  if (py::isinstance<py::str>(v)) return text::toml_quoted(v.cast<std::string>());
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    std::string out = "[";
    for (const auto& item : v) out += (out.size() > 1 ? ", " : "") + toml_value(item, key);
    return out + "]";
  }
  // A NumPy scalar (np.float64(1e-9), np.int64(65)): its Python number.
  if (py::hasattr(v, "item")) return toml_value(v.attr("item")(), key);
  throw py::type_error("set[" + key + "]: expected a number, bool, str or list, got " +
                       py::str(v.get_type().attr("__name__")).cast<std::string>());
}

// A solve's fields, moved out of the case that computed them.
FieldSet fields_of(const SliderCase& c, const BearingSolution& s) {
  return {c.grid().x_m, c.grid().y_m, case_fields(c, s)};
}

}  // namespace

std::vector<std::string> overrides_of(const py::dict& set) {
  std::vector<std::string> out;
  for (const auto& [k, v] : set) {
    const std::string key = py::str(k);
    out.push_back(key + "=" + toml_value(v, key));
  }
  return out;
}

PluginRegistry make_registry(const std::filesystem::path& builtin_dir, const std::vector<std::filesystem::path>& extra) {
  PluginRegistry registry = PluginRegistry::with_defaults(builtin_dir);
  for (const auto& dir : extra) registry.scan(dir);
  return registry;
}

Case::Case(std::filesystem::path file, std::vector<std::string> overrides, std::vector<std::filesystem::path> plugin_path,
           const std::filesystem::path& builtin_dir)
    : file_(std::move(file)), overrides_(std::move(overrides)),
      registry_(std::make_shared<PluginRegistry>(make_registry(builtin_dir, plugin_path))),
      mutex_(std::make_shared<std::mutex>()) {
  config();  // a config error is raised by load(), not by the first solve
}

RunConfig Case::config(const std::vector<std::string>& extra) const {
  std::vector<std::string> all = overrides_;
  all.insert(all.end(), extra.begin(), extra.end());
  const std::lock_guard<std::mutex> lock(*mutex_);
  return load_config(run_schema(), file_, all, *registry_);
}

SliderCase Case::make_case(const RunConfig& config, CaseUse use) const {
  const std::lock_guard<std::mutex> lock(*mutex_);
  return hdisim::make_case(config, *registry_, use);
}

DynamicRun Case::make_run(const RunConfig& config, const std::filesystem::path& dir, bool resume) const {
  const std::lock_guard<std::mutex> lock(*mutex_);
  return hdisim::make_run(config, *registry_, dir, resume);
}

void bind_case(py::module_& m) {
  py::class_<Case> c(m, "_Case", "A loaded config and its plugins (hdisim.Case is its Python face).");
  c.def(py::init([](const std::filesystem::path& file, const py::dict& set,
                     const std::vector<std::filesystem::path>& plugin_path, const std::filesystem::path& builtin_dir) {
          std::vector<std::string> overrides = overrides_of(set);
          py::gil_scoped_release release;
          return std::make_unique<Case>(file, std::move(overrides), plugin_path, builtin_dir);
        }),
        py::arg("file"), py::arg("set"), py::arg("plugin_path"), py::arg("builtin_plugin_dir"))
      .def_property_readonly("file", &Case::file)
      .def_property_readonly("overrides", &Case::overrides)
      .def(
          "pressure",
          [](const Case& self, const py::dict& set) {
            const std::vector<std::string> extra = overrides_of(set);
            PressureSolve solved;
            FieldSet fields;
            {
              py::gil_scoped_release release;
              const RunConfig config = self.config(extra);
              SliderCase sc = self.make_case(config);
              solved = solve_pressure(sc);
              fields = fields_of(sc, solved.bearing);
            }
            return py::make_tuple(to_python(solved.json.value()), field_object(std::move(fields)));
          },
          py::arg("set"), "pressure.json's fields (a dict) and the Fields at [attitude] with `set` applied.")
      .def(
          "steady",
          [](const Case& self, const py::dict& set) {
            const std::vector<std::string> extra = overrides_of(set);
            io::Json json;
            FieldSet fields;
            {
              py::gil_scoped_release release;
              const RunConfig config = self.config(extra);
              SliderCase sc = self.make_case(config);
              const SteadyResult r = solve_case_steady(sc, config);
              json = steady_result_json(r, sc, config, self.registry());
              fields = fields_of(sc, r.bearing);
            }
            return py::make_tuple(to_python(json.value()), field_object(std::move(fields)));
          },
          py::arg("set"), "steady.json's fields (a dict) and the Fields at the flying attitude.")
      .def(
          "modes",
          [](const Case& self, const py::dict& set) {
            const std::vector<std::string> extra = overrides_of(set);
            io::Json json;
            {
              py::gil_scoped_release release;
              const RunConfig config = self.config(extra);
              SliderCase sc = self.make_case(config, CaseUse::dynamic);
              const ModesRun r = run_modes(sc, config);
              json = modes_json(r, sc);
            }
            return to_python(json.value());
          },
          py::arg("set"), "modes.json's fields (a dict).");
  bind_run(c);
}

}  // namespace hdisim::python
