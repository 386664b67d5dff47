// Fukui-Kaneko slip: Qbar = 6 Q_p(D)/D with Q_p the Poiseuille flow rate of the
// linearized Boltzmann equation (BGK model, diffuse walls; Fukui & Kaneko, J. Tribol.
// 110:253-262, 1988), from a table of the exact solution built at construction
// (slip_common/fk_table.hpp), or from the 1990 fits for comparison with older codes.
#include <string>

#include "hdisim/plugin.hpp"
#include "hdisim/slip_model.hpp"
#include "slip_common/fk_table.hpp"
#include "slip_common/laws.hpp"

namespace {

using hdisim::slip::FkTable;

// The 1990 fits as a law on D. Below D = 0.01, outside their fitted range, the
// lowest-range polynomial turns over (its -6.94e-5/D^2 term makes Q_p negative below
// D ~ 0.003); there the exact table continues them, scaled to meet the fit at 0.01.
struct Fit1990Law {
  static constexpr double kFitMin = 0.01;
  const FkTable* table;
  double scale;  // fit / exact at kFitMin

  explicit Fit1990Law(const FkTable& t) : table(&t) {
    double qp, dqp;
    hdisim::slip::fk_fit1990(kFitMin, qp, dqp);
    scale = qp / t.qp(kFitMin);
  }
  void operator()(double D, double& qbar, double& dqbar_dD) const noexcept {
    if (D >= kFitMin) {
      double qp, dqp;
      hdisim::slip::fk_fit1990(D, qp, dqp);
      qbar = 6 * qp / D;
      dqbar_dD = 6 * (dqp - qp / D) / D;
    } else {
      table->eval(D, qbar, dqbar_dD);
      qbar *= scale;
      dqbar_dD *= scale;
    }
  }
};

class FukuiKanekoSlip final : public hdisim::SlipModel {
 public:
  explicit FukuiKanekoSlip(const hdisim::Params& p)
      : fit1990_(p.string("table") == "fit1990"), fit_law_(table_) {}
  // fit_law_ points into table_.
  FukuiKanekoSlip(const FukuiKanekoSlip&) = delete;
  FukuiKanekoSlip& operator=(const FukuiKanekoSlip&) = delete;

  static hdisim::ParamList params() {
    hdisim::ParamList p;
    p.string("table", "exact",
             "Source of the Poiseuille flow rate Q_p(D): 'exact' interpolates a table of the "
             "exact linearized-Boltzmann solution (relative error < 1e-10); 'fit1990' uses the "
             "1990 three-range polynomial fits (within 0.83% of exact for D >= 0.01, jumping "
             "0.26% at D = 0.15 and 0.14% at D = 5; below D = 0.01 the exact table, scaled to "
             "meet them)")
        .choices({"exact", "fit1990"});
    return p;
  }

  void flow_factor(std::span<const double> D, std::span<const double>, std::span<double> qbar,
                   std::span<double> dqdD) const override {
    if (fit1990_)
      hdisim::slip::apply_law(fit_law_, D, qbar, dqdD);
    else {
      hdisim::slip::check_spans(D, qbar, dqdD);
      table_.eval_field(D, qbar, dqdD);
    }
  }

  // The exact solution holds for every Kn; the 1990 fits were made for D >= 0.01.
  hdisim::KnudsenRange knudsen_range() const override {
    if (!fit1990_) return {};
    return {0.0, hdisim::slip::kHalfSqrtPi / Fit1990Law::kFitMin,
            "the 1990 fits (table = \"fit1990\") were made for D >= 0.01, Kn <= 88.6"};
  }

 private:
  FkTable table_;
  bool fit1990_;
  Fit1990Law fit_law_;
};

}  // namespace

HDISIM_PLUGIN(hdisim::SlipModel, FukuiKanekoSlip, hdisim::kind::slip, "fukui_kaneko", "1.0.0",
              "Fukui-Kaneko linearized-Boltzmann slip (1988): Qbar = 6 Qp(D)/D, exact table or 1990 fits")
