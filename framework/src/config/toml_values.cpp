#include "hdisim/config/toml_values.hpp"

#include <sstream>

namespace hdisim::config_detail {

std::optional<ParamValue> to_param_value(const toml::node& node, ParamType type) {
  switch (type) {
    case ParamType::Real:
      if (auto d = node.as_floating_point()) return ParamValue(d->get());
      if (auto i = node.as_integer()) return ParamValue(static_cast<double>(i->get()));
      return std::nullopt;
    case ParamType::Integer:
      if (auto i = node.as_integer()) return ParamValue(i->get());
      return std::nullopt;
    case ParamType::Bool:
      if (auto b = node.as_boolean()) return ParamValue(b->get());
      return std::nullopt;
    case ParamType::String:
      if (auto s = node.as_string()) return ParamValue(s->get());
      return std::nullopt;
    case ParamType::RealArray: {
      auto a = node.as_array();
      if (!a) return std::nullopt;
      std::vector<double> out;
      for (const auto& e : *a) {
        if (auto d = e.as_floating_point()) out.push_back(d->get());
        else if (auto i = e.as_integer()) out.push_back(static_cast<double>(i->get()));
        else return std::nullopt;
      }
      return ParamValue(std::move(out));
    }
  }
  return std::nullopt;
}

std::string describe(const toml::node& node) {
  std::ostringstream os;
  switch (node.type()) {
    case toml::node_type::string: os << "string \"" << node.as_string()->get() << "\""; break;
    case toml::node_type::integer: os << "integer " << node.as_integer()->get(); break;
    case toml::node_type::floating_point: os << "real " << node.as_floating_point()->get(); break;
    case toml::node_type::boolean: os << "boolean " << (node.as_boolean()->get() ? "true" : "false"); break;
    case toml::node_type::array: os << "array " << *node.as_array(); break;
    case toml::node_type::table: os << "table"; break;
    case toml::node_type::date: os << "date " << *node.as_date(); break;
    case toml::node_type::time: os << "time " << *node.as_time(); break;
    case toml::node_type::date_time: os << "date-time " << *node.as_date_time(); break;
    case toml::node_type::none: os << "nothing"; break;
  }
  return os.str();
}

std::string with_article(ParamType type) {
  const std::string name = to_string(type);
  const bool vowel = !name.empty() && std::string("aeiou").find(name[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + name;
}

}  // namespace hdisim::config_detail
