// One declaration per parameter, in the spirit of MOOSE's validParams(): each line
// binds a config key to the member of an options struct (or a plugin's settings) it
// fills, with its unit, range and doc; the default is the member's own initializer.
// The documented list (ParamList, what the config checker, `hdisim plugins` and the
// docs read), the reading from validated Params and the writing back of settings
// (summary.json, checkpoints) all come from the one table. Header-only: it adds
// nothing to the SDK library's ABI.
//
//   struct Options { double cutoff_m = 0.3e-9; int sweeps = 4; };
//   const ParamTable<Options>& table() {
//     static const ParamTable<Options> t = [] {
//       ParamTable<Options> t;
//       t.real("cutoff_m", &Options::cutoff_m, "m", "Spacing below which ...").positive();
//       t.integer("sweeps", &Options::sweeps, "Smoothing sweeps.").min(1);
//       return t;
//     }();
//     return t;
//   }
//   ParamList params() { return table().list(); }
//   Options from(const Params& p) { return table().read(p); }
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "hdisim/params.hpp"

namespace hdisim {

template <class T>
class ParamTable {
 public:
  using Builder = ParamList::Builder;

  // The defaults are those of `defaults`: T's initializers unless given (a struct
  // shared with plugins, whose own initializers are zeros).
  explicit ParamTable(T defaults = T{}) : defaults_(std::move(defaults)) {}

  Builder real(const std::string& key, double T::*member, std::string unit, std::string doc) {
    bind(key, [member](const Params& p, const std::string& k, T& t) { t.*member = p.real(k); },
         [member](const T& t) { return ParamValue(t.*member); });
    return list_.real(key, defaults_.*member, std::move(unit), std::move(doc));
  }
  // A key in other units than its member: the member holds the value times `factor`
  // (skew_deg read into a member in radians, factor pi/180).
  Builder real_scaled(const std::string& key, double T::*member, double factor, std::string unit, std::string doc) {
    bind(key, [member, factor](const Params& p, const std::string& k, T& t) { t.*member = p.real(k) * factor; },
         [member, factor](const T& t) { return ParamValue(t.*member / factor); });
    return list_.real(key, defaults_.*member / factor, std::move(unit), std::move(doc));
  }
  template <class I, std::enable_if_t<std::is_integral_v<I> && !std::is_same_v<I, bool>, int> = 0>
  Builder integer(const std::string& key, I T::*member, std::string doc) {
    bind(key, [member](const Params& p, const std::string& k, T& t) { t.*member = static_cast<I>(p.integer(k)); },
         [member](const T& t) { return ParamValue(static_cast<std::int64_t>(t.*member)); });
    return list_.integer(key, static_cast<std::int64_t>(defaults_.*member), std::move(doc));
  }
  Builder boolean(const std::string& key, bool T::*member, std::string doc) {
    bind(key, [member](const Params& p, const std::string& k, T& t) { t.*member = p.boolean(k); },
         [member](const T& t) { return ParamValue(t.*member); });
    return list_.boolean(key, defaults_.*member, std::move(doc));
  }
  Builder string(const std::string& key, std::string T::*member, std::string doc) {
    bind(key, [member](const Params& p, const std::string& k, T& t) { t.*member = p.string(k); },
         [member](const T& t) { return ParamValue(t.*member); });
    return list_.string(key, defaults_.*member, std::move(doc));
  }
  Builder reals(const std::string& key, std::vector<double> T::*member, std::string unit, std::string doc) {
    bind(key, [member](const Params& p, const std::string& k, T& t) { t.*member = p.reals(k); },
         [member](const T& t) { return ParamValue(t.*member); });
    return list_.reals(key, defaults_.*member, std::move(unit), std::move(doc));
  }

  // A key whose member holds its value converted (a list parsed into flags, a choice
  // read into an enum): a String parameter whose default is `write` of the member's
  // initializer. `read(text)` gives the member's value (throwing
  // std::invalid_argument naming the key for text it refuses), `write(value)` the text.
  template <class M, class Read, class Write>
  Builder string_as(const std::string& key, M T::*member, std::string doc, Read read, Write write) {
    bind(key, [member, read](const Params& p, const std::string& k, T& t) { t.*member = read(p.string(k)); },
         [member, write](const T& t) { return ParamValue(std::string(write(t.*member))); });
    return list_.string(key, std::string(write(defaults_.*member)), std::move(doc));
  }

  // The documented declarations, in declaration order.
  const ParamList& list() const { return list_; }

  // A T with every bound member read from `p` (validated against list()); members
  // the table does not bind keep their initializers.
  T read(const Params& p) const {
    T t{};
    for (const auto& f : fields_) f.read(p, f.key, t);
    return t;
  }

  // The value of `key` in `t`, as a config would write it; throws std::out_of_range
  // for a key the table does not declare.
  ParamValue value(const T& t, std::string_view key) const {
    for (const auto& f : fields_)
      if (f.key == key) return f.write(t);
    throw std::out_of_range("no parameter " + std::string(key));
  }
  // Every declared key's value in `t`, in declaration order.
  std::vector<std::pair<std::string, ParamValue>> values(const T& t) const {
    std::vector<std::pair<std::string, ParamValue>> out;
    for (const auto& f : fields_) out.emplace_back(f.key, f.write(t));
    return out;
  }

 private:
  struct Field {
    std::string key;
    std::function<void(const Params&, const std::string&, T&)> read;
    std::function<ParamValue(const T&)> write;
  };
  template <class R, class W>
  void bind(const std::string& key, R read, W write) {
    fields_.push_back({key, std::move(read), std::move(write)});
  }

  T defaults_;
  ParamList list_;
  std::vector<Field> fields_;
};

}  // namespace hdisim
