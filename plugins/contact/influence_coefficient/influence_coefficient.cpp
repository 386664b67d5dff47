// Elastic influence-coefficient contact, the seed paper's model (Johnson, Contact
// Mechanics, 1985): the rough surfaces reduced to a rigid surface against an elastic
// half-space of combined modulus E*, Love's (1929) rectangular-patch coefficients,
// the constrained conjugate gradient of Polonsky & Keer (1999) with DC-FFT
// convolutions (Liu, Wang & Liu, 2000). docs/physics/contact.md.
#include "hdisim/plugin.hpp"
#include "ic_contact/model.hpp"

namespace {

using hdisim::ic::InfluenceCoefficientContact;
using hdisim::ic::ModelOptions;

ModelOptions options(const hdisim::Params& p) {
  ModelOptions o;
  o.e_star_Pa = hdisim::ic::combined_modulus(p.real("youngs_slider_Pa"), p.real("poisson_slider"),
                                             p.real("youngs_disk_Pa"), p.real("poisson_disk"));
  o.offset_m = p.real("offset_m");
  o.roughness_rms_m = p.real("roughness_rms_m");
  o.roughness_correlation_m = p.real("roughness_correlation_m");
  o.roughness_seed = std::uint64_t(p.integer("roughness_seed"));
  o.roughness_modes = int(p.integer("roughness_modes"));
  o.solve.tolerance = p.real("tolerance");
  o.solve.max_iterations = int(p.integer("max_iterations"));
  o.cell_m = p.real("cell_m");
  o.patch_gap_m = p.real("patch_gap_m");
  o.patch_margin = p.real("patch_margin");
  o.patch_max_cells = std::size_t(p.integer("patch_max_cells"));
  o.planning = p.string("fft_planning") == "measure" ? hdisim::ic::FftPlanning::measure
                                                     : hdisim::ic::FftPlanning::estimate;
  o.fft_threads = int(p.integer("fft_threads"));
  o.hardness_Pa = p.real("hardness_Pa");
  o.max_pressure_over_hardness = p.real("max_pressure_over_hardness");
  o.max_approach_over_contact_size = p.real("max_approach_over_contact_size");
  return o;
}

class InfluenceCoefficient final : public InfluenceCoefficientContact {
 public:
  explicit InfluenceCoefficient(const hdisim::Params& p) : InfluenceCoefficientContact(options(p)) {}

  static hdisim::ParamList params() {
    hdisim::ParamList p;
    p.real("youngs_slider_Pa", 400e9, "Pa", "Young's modulus of the slider (Al2O3-TiC: 390-450 GPa)").positive();
    p.real("poisson_slider", 0.22, "1", "Poisson's ratio of the slider (Al2O3-TiC, 0.22-0.24)").range(0.0, 0.5);
    p.real("youngs_disk_Pa", 84e9, "Pa",
           "Young's modulus of the disk substrate (glass: 80-90 GPa; NiP-plated aluminium: 70-110 GPa)")
        .positive();
    p.real("poisson_disk", 0.22, "1", "Poisson's ratio of the disk substrate (glass, 0.21-0.24)").range(0.0, 0.5);
    p.real("offset_m", 0.0, "m",
           "Contact datum: the surfaces touch where the mean-plane spacing h minus roughness falls below it "
           "(e.g. the combined summit height above the mean planes)");
    p.real("roughness_rms_m", 0.0, "m",
           "RMS of a deterministic random combined roughness added to the gap (0: smooth surfaces)")
        .non_negative();
    p.real("roughness_correlation_m", 1e-6, "m",
           "Correlation length l of the roughness: autocorrelation sigma^2 exp(-r^2/l^2)")
        .positive();
    p.integer("roughness_seed", 1, "Seed of the roughness (same seed, same surface)").non_negative();
    p.integer("roughness_modes", 256, "Plane waves summed for the roughness").range(1, 1e5);
    p.real("tolerance", 1e-8, "1",
           "Convergence of the contact solver: the largest violation of the contact conditions over the "
           "largest interference (the answer is exact for a gap changed by at most this fraction)")
        .range(1e-14, 1e-2);
    p.integer("max_iterations", 500, "Iteration cap of the contact solver (reported as not converged)")
        .range(1, 1e6);
    p.real("cell_m", 0.0, "m",
           "Contact patch cell size on a non-uniform air-bearing grid (0: the finest grid spacing near the "
           "contact, coarsened to fit patch_max_cells)")
        .non_negative();
    p.real("patch_gap_m", 1e-9, "m",
           "A new patch covers the nodes whose spacing above the contact datum is below this")
        .non_negative();
    p.real("patch_margin", 0.25, "1", "A new patch extends this fraction of its extent beyond those nodes")
        .range(0.0, 10.0);
    p.integer("patch_max_cells", 256, "Largest patch, in cells per direction (the cell is coarsened to fit)")
        .range(4, 4096);
    p.string("fft_planning", "estimate",
             "FFTW planning: 'estimate' plans at once; 'measure' times transform algorithms when a patch is laid "
             "out (0.1-1 s each; transforms 3-7 % faster: worth it only for many solves on few patches)")
        .choices({"measure", "estimate"});
    p.integer("fft_threads", 1, "Threads for each FFT (FFTW's own; docs/performance.md, \"Contact\")").range(1, 64);
    p.real("hardness_Pa", 10e9, "Pa",
           "Indentation hardness of the softer surface: an elastic contact pressure above it is a warning (the "
           "surfaces would yield, which this model does not have). 10 GPa lies between a glass substrate (about "
           "6 GPa) and a DLC overcoat (about 20 GPa, which chang_etsion_bogy's default yield strength assumes)")
        .positive();
    p.real("max_pressure_over_hardness", 3.0, "1",
           "Validity bound: a contact pressure above this many times hardness_Pa stops a run and fails a pressure "
           "or steady solve (a fully plastic contact carries at most the hardness: the elastic answer is then "
           "that many times off)")
        .min(1.0);
    p.real("max_approach_over_contact_size", 0.005, "1",
           "Validity bound: an interference of the undeformed surfaces above this fraction of the contact patch's "
           "size (the square root of its real area) stops a run and fails a pressure or steady solve: a strain of "
           "about that much (0.5 %, near the yield strain of glass and DLC, hardness over modulus) is past linear "
           "elasticity")
        .positive();
    return p;
  }
};

}  // namespace

HDISIM_PLUGIN(hdisim::ContactModel, InfluenceCoefficient, hdisim::kind::contact, "influence_coefficient", "1.0.0",
              "Elastic half-space contact: Love influence coefficients, Polonsky-Keer CCG with DC-FFT (seed model)")
