// The framework's errors as Python exceptions with the fields a program needs: a
// ConfigError's file, line, column and key, a RunFailure's cause and diagnostics.
#include "bindings.hpp"

#include "hdisim/config/loader.hpp"
#include "hdisim/results/result_dir.hpp"

namespace hdisim::python {

namespace {

// Classes made once at import; the module holds a reference to each.
PyObject* g_config_error = nullptr;
PyObject* g_run_failure = nullptr;
PyObject* g_plugin_error = nullptr;

PyObject* new_class(const char* name, const char* doc) {
  PyObject* cls = PyErr_NewExceptionWithDoc(name, doc, PyExc_Exception, nullptr);
  if (!cls) throw py::error_already_set();
  return cls;
}

// Raises `cls(message)` with `attributes` set on the instance.
void raise(PyObject* cls, const std::string& message, const py::dict& attributes) {
  py::object e = py::reinterpret_borrow<py::object>(cls)(message);
  e.attr("message") = message;
  for (const auto& [k, v] : attributes) e.attr(k) = v;
  PyErr_SetObject(cls, e.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  g_config_error = new_class("hdisim.ConfigError",
                             "A config that does not load: str(e) and e.message are the text the CLI prints "
                             "(\"file:line:col: error: ...\"); e.file, e.line, e.column (0 when the value came from "
                             "`set=`, not from the file) and e.key (dotted, \"grid.nx\").");
  g_run_failure = new_class("hdisim.RunFailure",
                            "A solve the framework diagnosed as failed, as the CLI's <command>_failure.json says: "
                            "e.message, e.cause (\"steady_not_converged\", \"physically_invalid\", \"diverged\") and "
                            "e.diagnostics (a dict: the figures that explain it).");
  g_plugin_error = new_class("hdisim.PluginError",
                             "A plugin that cannot be loaded or created (unknown name, ABI mismatch, bad parameter): "
                             "e.message names the file or the valid names.");
  m.add_object("ConfigError", py::handle(g_config_error));
  m.add_object("RunFailure", py::handle(g_run_failure));
  m.add_object("PluginError", py::handle(g_plugin_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      py::dict a;
      a["file"] = e.file();
      a["line"] = e.line();
      a["column"] = e.column();
      a["key"] = e.key();
      raise(g_config_error, e.what(), a);
    } catch (const RunFailure& e) {
      py::dict a;
      a["cause"] = e.cause();
      a["diagnostics"] = to_python(e.diagnostics().value());
      raise(g_run_failure, e.what(), a);
    } catch (const PluginError& e) {
      raise(g_plugin_error, e.what(), py::dict());
    }
  });
}

}  // namespace hdisim::python
