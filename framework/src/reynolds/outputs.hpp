// Fields and integrated loads of a converged pressure field (docs/physics/shear.md).
#pragma once

#include <array>
#include <span>
#include <vector>

#include "discretisation.hpp"
#include "hdisim/core/grid.hpp"
#include "hdisim/reynolds/bearing.hpp"

namespace hdisim::reynolds {

// dp/dc at node k of a grid line as weights of (p[k-1], p[k], p[k+1]).
struct DerivativeWeights {
  double m, o, p;
};

struct OutputWork {
  OutputWork(const Grid& grid, const DiskMotion& disk);
  BigVector<double> u_m_s, v_m_s;  // disk velocity per node
  std::vector<DerivativeWeights> dx, dy;  // per grid column i and row j (built once)
  BigVector<double> D, couette, poiseuille;
  BigVector<double> p_Pa;  // scratch of shear_loads
};

// Fills every field and load of `out` (resizing its vectors only on first use); the
// shear factors at the local or the ambient mean free path per `shear`.
// Throws ConvergenceError when a shear factor comes back non-finite.
void fill_outputs(const Level& lv, const Grid& grid, const AirProperties& air, const SlipModel& slip,
                  std::span<const double> P, double spacing_floor_m, const ShearOptions& shear,
                  OutputWork& w, BearingSolution& out);

// The air shear's (fx_N, fy_N, mz_N_m) for non-dimensional nodal pressures P at the
// level's current spacing, as fill_outputs integrates them.
std::array<double, 3> shear_loads(const Level& lv, const Grid& grid, const AirProperties& air, const SlipModel& slip,
                                  std::span<const double> P, double spacing_floor_m, const ShearOptions& shear,
                                  OutputWork& w);
// Their exact derivative with each nodal P (N and N m per unit P), at the level's
// current spacing: the film response's shear rows.
void shear_gradient(const Level& lv, const Grid& grid, const AirProperties& air, const SlipModel& slip,
                    std::span<const double> P, double spacing_floor_m, const ShearOptions& shear, OutputWork& w,
                    std::array<std::vector<double>, 3>& g);

}  // namespace hdisim::reynolds
