// Slip models given by an algebraic law of D alone, Qbar(D) and dQbar/dD (first and
// second order, Wu-Bogy, a polynomial in Kn): the field loop and the SlipModel around
// it, header-only, for built-in and third-party plugins alike.
//
//   struct MyLaw {  // a law: Qbar and dQbar/dD at one D, inlined into the loop
//     void operator()(double D, double& qbar, double& dqbar_dD) const noexcept;
//   };
//   class MySlip final : public hdisim::LawSlip<MyLaw> {
//    public:
//     explicit MySlip(const hdisim::Params&) : LawSlip(MyLaw{}, {0.0, 0.1, "why"}) {}
//   };
//   HDISIM_PLUGIN(hdisim::SlipModel, MySlip, hdisim::kind::slip, "my_slip", "1.0.0", "...")
//
// A law that is a constant of a literal type, valid at every Kn, needs no class at all:
//   inline constexpr MyLaw kMyLaw{...};
//   HDISIM_PLUGIN(hdisim::SlipModel, hdisim::FixedLawSlip<kMyLaw>, hdisim::kind::slip, "my_slip", ...)
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <stdexcept>
#include <utility>

#include "hdisim/params.hpp"
#include "hdisim/slip_model.hpp"

namespace hdisim::slip {

// Throws unless the output spans match D (dQdD may be empty).
inline void check_spans(std::span<const double> D, std::span<double> qbar, std::span<double> dqdD) {
  if (qbar.size() != D.size() || (!dqdD.empty() && dqdD.size() != D.size()))
    throw std::invalid_argument("flow_factor: Qbar and dQdD (unless empty) must have the size of D");
}

// Applies `law(D, qbar, dqbar)` over a field. The law is taken by value: a local copy
// cannot alias the output arrays, so its coefficients stay in registers.
template <class Law>
inline void apply_law(const Law law, std::span<const double> D, std::span<double> qbar,
                      std::span<double> dqdD) {
  check_spans(D, qbar, dqdD);
  const std::size_t n = D.size();
  if (dqdD.empty()) {
    for (std::size_t k = 0; k < n; ++k) {
      double unused;
      law(D[k], qbar[k], unused);
    }
  } else {
    for (std::size_t k = 0; k < n; ++k) law(D[k], qbar[k], dqdD[k]);
  }
}

}  // namespace hdisim::slip

namespace hdisim {

// A SlipModel of one law and no parameters; `range` is where the law holds (none: the
// SDK default, every Kn). The shear factors are the SDK's default.
template <class Law>
class LawSlip : public SlipModel {
 public:
  explicit LawSlip(Law law, std::optional<KnudsenRange> range = std::nullopt)
      : law_(law), range_(std::move(range)) {}
  static ParamList params() { return {}; }

  void flow_factor(std::span<const double> D, std::span<const double>, std::span<double> qbar,
                   std::span<double> dqdD) const override {
    slip::apply_law(law_, D, qbar, dqdD);
  }
  KnudsenRange knudsen_range() const override { return range_ ? *range_ : SlipModel::knudsen_range(); }

 private:
  Law law_;
  std::optional<KnudsenRange> range_;
};

// LawSlip of the law `law` (a constant), constructed as a plugin is: the class of a
// plugin whose law holds at every Kn.
template <auto law>
class FixedLawSlip final : public LawSlip<decltype(law)> {
 public:
  explicit FixedLawSlip(const Params&) : LawSlip<decltype(law)>(law) {}
};

}  // namespace hdisim
