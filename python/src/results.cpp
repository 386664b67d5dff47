// Result objects as Python values: the JSON the CLI writes, converted value by value
// (exact doubles, no text round trip), and fields as NumPy views of C++ storage.
#include "bindings.hpp"

#include <pybind11/stl.h>

namespace hdisim::python {

py::object to_python(const nlohmann::ordered_json& j) {
  switch (j.type()) {
    case nlohmann::ordered_json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = to_python(v);
      return d;
    }
    case nlohmann::ordered_json::value_t::array: {
      py::list l;
      for (const auto& v : j) l.append(to_python(v));
      return l;
    }
    case nlohmann::ordered_json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::ordered_json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::ordered_json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::ordered_json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::ordered_json::value_t::number_float: return py::float_(j.get<double>());
    default: return py::none();
  }
}

py::array_t<double> owning_array(std::vector<double>&& values) {
  auto* owned = new std::vector<double>(std::move(values));
  py::capsule free(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>({owned->size()}, {sizeof(double)}, owned->data(), free);
}

namespace {

// A read-only view of `values` shaped `shape`, kept alive by `owner`.
py::array view(const std::vector<double>& values, std::vector<py::ssize_t> shape, const py::object& owner) {
  std::vector<py::ssize_t> strides(shape.size(), sizeof(double));
  if (shape.size() == 2) strides[0] = shape[1] * py::ssize_t(sizeof(double));
  py::array a(py::dtype::of<double>(), shape, strides, values.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

}  // namespace

py::object field_object(FieldSet&& f) { return py::cast(std::move(f)); }

void bind_results(py::module_& m) {
  py::class_<FieldSet>(m, "Fields", R"doc(
The fields of a solved case on the slider's grid, as read-only NumPy arrays that
share the solver's memory (no copy; each keeps this object alive).

x_m (nx,) and y_m (ny,) are the node coordinates in m; every field is a (ny, nx)
array, row j at y_m[j], column i at x_m[i], named with its unit as in
<command>_fields.csv: p_Pa, p_gauge_Pa, h_m, depth_m, shear_x_Pa, shear_y_Pa, and
contact_Pa, adhesion_Pa, friction_x_Pa, friction_y_Pa when that physics is on.
fields["p_Pa"].ravel() is the CSV's p_Pa column (the CSV runs i fastest).
)doc")
      .def_property_readonly(
          "x_m", [](py::object self) { return view(self.cast<FieldSet&>().x_m, {py::ssize_t(self.cast<FieldSet&>().x_m.size())}, self); },
          "Node x coordinates (m), from the leading edge, shape (nx,).")
      .def_property_readonly(
          "y_m", [](py::object self) { return view(self.cast<FieldSet&>().y_m, {py::ssize_t(self.cast<FieldSet&>().y_m.size())}, self); },
          "Node y coordinates (m), shape (ny,).")
      .def(
          "names",
          [](const FieldSet& f) {
            std::vector<std::string> n;
            for (const auto& c : f.fields) n.push_back(c.name);
            return n;
          },
          "The field names, in the CSV's column order.")
      .def(
          "__getitem__",
          [](py::object self, const std::string& name) -> py::array {
            const FieldSet& f = self.cast<FieldSet&>();
            for (const auto& c : f.fields)
              if (c.name == name) return view(c.values, {py::ssize_t(f.y_m.size()), py::ssize_t(f.x_m.size())}, self);
            std::string known;
            for (const auto& c : f.fields) known += (known.empty() ? "" : ", ") + c.name;
            throw py::key_error("no field '" + name + "' (fields: " + known + ")");
          },
          py::arg("name"), "The field `name` as a (ny, nx) array.")
      .def(
          "__contains__",
          [](const FieldSet& f, const std::string& name) {
            for (const auto& c : f.fields)
              if (c.name == name) return true;
            return false;
          },
          py::arg("name"))
      .def("__len__", [](const FieldSet& f) { return f.fields.size(); })
      .def("__repr__", [](const FieldSet& f) {
        std::string n;
        for (const auto& c : f.fields) n += (n.empty() ? "" : ", ") + c.name;
        return "<hdisim.Fields " + std::to_string(f.x_m.size()) + " x " + std::to_string(f.y_m.size()) + ": " + n + ">";
      });
}

}  // namespace hdisim::python
