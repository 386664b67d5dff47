// The hint of a steady solve that ends in "no equilibrium": which of the operating
// inputs the config sets ([disk] speed, radius and skew, [air], the suspension's
// static load) change the imbalance most at the attitude it stopped at, each set back
// to its default in turn (one Reynolds solve each). A skew of 45 degrees that moves
// the slider out of the range where the ABS can balance the load is named so.
#pragma once

#include <string>

#include "hdisim/config/run_config.hpp"
#include "hdisim/core/attitude.hpp"
#include "hdisim/plugin/registry.hpp"
#include "hdisim/steady/steady_solver.hpp"

namespace hdisim {

// "" when no input the config sets changes the imbalance by a tenth or more.
std::string equilibrium_hint(const RunConfig& config, const PluginRegistry& registry, const Attitude& at,
                             const std::array<double, 3>& scaled_errors, const SteadyOptions& options);

}  // namespace hdisim
