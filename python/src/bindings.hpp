// The pieces of the _hdisim extension module (python/hdisim/ is its Python face), one
// file per concern: errors, results (JSON and fields as Python objects), the case,
// the dynamic run, the module and its plugin list.
#pragma once

#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "hdisim/config/run_config.hpp"
#include "hdisim/dynamics/dynamic_run.hpp"
#include "hdisim/plugin/registry.hpp"
#include "hdisim/results/case_output.hpp"

namespace hdisim::python {

namespace py = pybind11;

// errors.cpp: hdisim.ConfigError, RunFailure and PluginError, and the translation of
// the framework's exceptions into them.
void bind_errors(py::module_& m);

// results.cpp
// A result object's JSON as Python values: dicts in the JSON's key order, exact doubles.
py::object to_python(const nlohmann::ordered_json& j);
// A column of numbers as a NumPy array that owns it (moved, not copied).
py::array_t<double> owning_array(std::vector<double>&& values);
// The fields of a solved case, kept in C++ and shown as NumPy views (_Fields).
struct FieldSet {
  std::vector<double> x_m, y_m;
  std::vector<CaseField> fields;
};
py::object field_object(FieldSet&& f);
void bind_results(py::module_& m);

// case.cpp: a loaded config and its plugin registry. Every solve builds its own
// SliderCase (make_case), so a Case may be solved any number of times, also from
// several threads at once.
class Case {
 public:
  Case(std::filesystem::path file, std::vector<std::string> overrides, std::vector<std::filesystem::path> plugin_path,
       const std::filesystem::path& builtin_dir);
  // The config with `extra` overrides after the case's own: the one place the binding
  // calls load_config.
  RunConfig config(const std::vector<std::string>& extra = {}) const;
  const PluginRegistry& registry() const { return *registry_; }
  const std::filesystem::path& file() const { return file_; }
  const std::vector<std::string>& overrides() const { return overrides_; }
  // A solve's own case and run, built under the registry's lock (load_config adds
  // [plugins] search_path to the registry, so it is not read while that happens).
  SliderCase make_case(const RunConfig& config, CaseUse use = CaseUse::steady) const;
  DynamicRun make_run(const RunConfig& config, const std::filesystem::path& dir, bool resume) const;

 private:
  std::filesystem::path file_;
  std::vector<std::string> overrides_;
  std::shared_ptr<PluginRegistry> registry_;
  std::shared_ptr<std::mutex> mutex_;
};
// "section.key=value" strings from a {dotted key: Python value} dict, values in TOML
// syntax (numbers exactly as Python's repr, true/false, quoted strings, arrays).
std::vector<std::string> overrides_of(const py::dict& set);
PluginRegistry make_registry(const std::filesystem::path& builtin_dir, const std::vector<std::filesystem::path>& extra);
void bind_case(py::module_& m);

// run.cpp: Case.run.
void bind_run(py::class_<Case>& c);

}  // namespace hdisim::python
