// The _hdisim extension module: the framework's entry points for python/hdisim/.
#include "bindings.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "hdisim/config/reference.hpp"

namespace hdisim::python {

namespace {

py::object param_value(const ParamValue& v) {
  return std::visit([](const auto& x) -> py::object { return py::cast(x); }, v);
}

// Every plugin the registry found, with its declared parameters (`hdisim plugins`).
py::list plugin_list(const std::filesystem::path& builtin_dir, const std::vector<std::filesystem::path>& plugin_path) {
  const PluginRegistry registry = make_registry(builtin_dir, plugin_path);
  py::list out;
  for (const PluginRecord& r : registry.all()) {
    py::list params;
    for (const ParamSpec& p : r.params.specs()) {
      py::dict d;
      d["name"] = p.name;
      d["type"] = to_string(p.type);
      d["unit"] = p.unit;
      d["required"] = p.required();
      d["default"] = p.required() ? py::none() : param_value(*p.default_value);
      d["default_text"] = p.required() ? std::string() : value_text(*p.default_value);
      d["range"] = p.range_text();
      d["choices"] = p.choices;
      d["description"] = p.doc;
      params.append(d);
    }
    py::dict d;
    d["kind"] = r.kind;
    d["name"] = r.name;
    d["version"] = r.version;
    d["description"] = r.description;
    d["library"] = r.library;
    d["parameters"] = params;
    out.append(d);
  }
  return out;
}

}  // namespace

}  // namespace hdisim::python

PYBIND11_MODULE(_hdisim, m) {
  using namespace hdisim::python;
  m.doc() = "The hdisim framework's entry points (load_config, make_case, make_run, the solves); "
            "use the hdisim package, which documents them.";
  m.attr("__version__") = HDISIM_VERSION;
  bind_errors(m);
  bind_results(m);
  bind_case(m);
  m.def("plugins", &plugin_list, py::arg("builtin_plugin_dir"), py::arg("plugin_path"),
        "The plugins found in the built-in folder, $HDISIM_PLUGIN_PATH and `plugin_path`, with their parameters.");
}

