// The influence-coefficient contact model on an air-bearing grid: the rough-on-rough
// contact as a rigid surface against an elastic half-space of combined modulus E*,
// solved on a uniform contact patch (ElasticPatch), the gap brought to it by
// GapSampler and the force back to the grid's nodes by Transfer2D.
// docs/physics/contact.md.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "hdisim/contact_model.hpp"
#include "ic_contact/elastic_patch.hpp"
#include "ic_contact/gap_sampler.hpp"
#include "ic_contact/roughness.hpp"
#include "ic_contact/transfer.hpp"

namespace hdisim::ic {

// 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2.
double combined_modulus(double e1_Pa, double nu1, double e2_Pa, double nu2);

struct ModelOptions {
  double e_star_Pa = 0;
  double offset_m = 0;  // contact datum: the surfaces touch where h - offset - roughness < 0
  double roughness_rms_m = 0, roughness_correlation_m = 1e-6;
  std::uint64_t roughness_seed = 1;
  int roughness_modes = 256;
  SolveOptions solve;
  double cell_m = 0;             // patch cell side; 0: from the air-bearing grid
  double patch_gap_m = 1e-9;     // nodes closer than this (above the datum) are covered by a new patch
  double patch_margin = 0.25;    // a new patch extends this fraction of its extent beyond them
  std::size_t patch_max_cells = 256;  // per direction
  FftPlanning planning = FftPlanning::estimate;
  int fft_threads = 1;
  // The model's range (docs/physics/contact.md, "Validity"): an elastic pressure above
  // the hardness is a warning (the surfaces would yield); above max_pressure_over_hardness
  // times it, or an approach above max_approach_over_contact_size of the contact patch's size (the
  // square root of its real area)
  // (strains beyond linear elasticity), the answer is not valid.
  double hardness_Pa = 10e9;
  double max_pressure_over_hardness = 3;
  double max_approach_over_contact_size = 0.005;
};

// Where the contact cells lie. On a uniform grid they are the nodes themselves
// (cell (i, j) centred on node (i, j)); otherwise a patch of cells on the lattice
// x = x_front + k dx, y = y_front + l dy.
struct PatchLayout {
  bool on_nodes = false;
  double dx_m = 0, dy_m = 0;
  long ox = 0, oy = 0;          // first cell's lattice index (patch mode)
  std::size_t nx = 0, ny = 0;   // cells
  double cover_x0 = 0, cover_x1 = 0, cover_y0 = 0, cover_y1 = 0;  // region whose nodes the patch serves
  double x0_m = 0, y0_m = 0;    // lower-left corner of the first cell
  bool operator==(const PatchLayout&) const = default;
};

class InfluenceCoefficientContact : public ContactModel {
 public:
  explicit InfluenceCoefficientContact(const ModelOptions& options);
  ~InfluenceCoefficientContact() override;

  void bind(const SurfaceGrid& grid) override;
  ContactReport pressure(std::span<const double> gap_m, std::span<double> pressure_Pa,
                         std::span<double> dpressure_dgap) override;
  bool local() const override { return false; }
  void deformation(std::span<double> u_m) const override;
  std::vector<double> state() const override;
  void save_state(std::vector<double>& into) const override;
  void restore(std::span<const double> state) override;

  // Diagnostics (and tests): the current cells, their solver, how often a patch was laid out.
  const std::optional<PatchLayout>& layout() const { return layout_; }
  const ElasticPatch* elastic() const { return elastic_.get(); }
  int patch_builds() const { return builds_; }
  const RandomRoughness& roughness() const { return rough_; }

 private:
  void build_patch(std::span<const double> gap_m);
  void lay_out(const PatchLayout& layout, const ElasticPatch* previous, const PatchLayout* previous_layout);
  bool covered(std::size_t i, std::size_t j) const;
  void clear_fields(std::span<double> pressure_Pa);
  void check_range(ContactReport& r) const;

  ModelOptions o_;
  RandomRoughness rough_;
  double rough_margin_;  // 5 sigma: how far the roughness may reach above the mean plane
  SurfaceGrid grid_;
  bool uniform_ = false;
  double auto_dx_ = 0, auto_dy_ = 0;  // patch cell size, chosen at the first patch
  std::optional<PatchLayout> layout_;
  std::unique_ptr<ElasticPatch> elastic_;
  Transfer2D transfer_;  // cell forces to nodes
  GapSampler sampler_;   // nodal spacing to cells
  std::vector<double> rough_cells_, gap_cells_, force_cells_, node_force_;
  int builds_ = 0;
};

}  // namespace hdisim::ic
