// Berkeley CML Air run files (Run.dat): reading them as CML Air's reader does, writing
// them, and the air, slip model and grid size CML runs with. Their translation into an
// hdisim config and back is the cml system's (hdisim/cml/cml_import.hpp,
// cml_exchange.hpp). The mapping rules are in docs/geometry.md; the physics behind
// them in docs/physics/.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "hdisim/geometry/cml_rail.hpp"

namespace hdisim {

// A refinement region of CML's grid control: metres from the leading edge (x) or the
// inner-diameter edge (y), and CML's "Amount".
struct CmlRefinement {
  double lower_m = 0, upper_m = 0, amount = 1;
};

// Every value CML Air's run-file reader (init.f90, READRUN) takes, under CML's names
// where they are short. Defaults: CML's when a record or section is absent, else the
// values of CML's femto sample for solver controls (what `write_cml_run` writes).
struct CmlRun {
  std::string source;
  // Solution control
  int istiff = 0, isolv = 1, ioldg = 0, iadpt = 1, isave = 1;
  // Initial attitude
  double hm_m = 10e-9, pitch_rad = 1e-4, roll_rad = 0;
  // Runs
  int sort = 0;
  std::vector<double> radii_m, skews_deg, rpms, altitudes_m;
  // Air (the file's values; use_standard_air may replace them)
  double p0_Pa = 101325.0, mean_free_path_m = 63.5e-9, viscosity_Pa_s = 1.806e-5;
  // Load
  double f0_kg = 0, xf0_m = 0, yf0_m = 0, psa_rad = 0, rsa_rad = 0;
  int usestiff = 0;
  double xfs_uN_m = 0, yfs_uN_m = 0, emax = 5e-4, skp_N_m_rad = 0, skr_N_m_rad = 0;
  // Grid
  int nx = 257, ny = 257, nsx = 1, nsy = 1, isymm = 0;
  double difmax_x = 60, decay_x = 20, difmax_y = 60, decay_y = 20;
  int ipmax_x = 0, iadaptmode_x = 1, ipmax_y = 0;
  std::vector<CmlRefinement> x_regions, y_regions;
  // Reynolds equation
  int ischeme = 2, imodel = 3, mgnest = 4;
  double akmax = 1e-8, beta = 6, gamma = 6, accommodation = 1;
  // Partial contact and intermolecular force
  int icmodel = 0;
  double asperity_sigma_m = 0, asperity_density_m2 = 0, imf_a_J = 1e-19, imf_b_J_m6 = 1e-76;
  double asperity_radius_m = 0, young_Pa = 0, yield_Pa = 0, potential_V = 0, friction = 0, poisson = 0;
  bool imf_from_icmodel = false;  // the legacy icmodel = 3 ("IMF on, no contact"), read as CML does
  bool has_imf_constants = true;  // false: an older record without ConstantA and ConstantB
  bool has_sbl_block = false;     // the modified solver's SBL_params block (ignored)
  // Sensitivities (only whether any is non-zero matters here)
  bool sensitivities = false;
  int iwscale = 1;
  // Additional parameters, read by name as CML does; CML's defaults when absent
  // (standard air on, intermolecular force off).
  int output_shear = 0, use_imf = 0, use_standard_air = 1, do_humidity = 0;
  double temperature_C = 25.0, humidity = 50;
  std::vector<std::string> unknown_parameters;  // names CML Air would ignore too
  std::string comments;

  // The line each field was read from (CML's name: "rpm", "radii", "nx", "f0", ...),
  // for messages about the values; 0 when the file did not give it.
  std::map<std::string, int> lines;
  int line(const std::string& field) const;
};

// Throws GeometryError naming the file, line and field for a malformed run file.
CmlRun read_cml_run(const std::filesystem::path& file);
CmlRun parse_cml_run(std::string_view text, const std::string& source_name);

// CML Air's run-file text for `run` (its comments in the Comments section); read back
// by parse_cml_run to the same values. Throws GeometryError for what the format cannot
// hold (a radius without its skew, an empty list of radii or rpms).
std::string write_cml_run(const CmlRun& run);

// The air CML Air runs with. use_standard_air = 0: the file's p0, vis, al.
// use_standard_air = 1 (CML's default), CML's standard air (cml-berkeley/cmlair
// mult.f90, setAlt; docs/physics/conventions.md): at T = 273.15 K + temperature and
// CML's first altitude a (the lowest; 0 when the file lists none),
//   p   = 101325 Pa (1 - 0.0065 a / 288.16)^5.256        (barometric, 6.5 K/km lapse)
//   mu  = 1.458e-6 T^1.5 / (T + 110.4) Pa s                (Sutherland)
//   lam = R* T / (sqrt(2) pi d^2 N_A p), R* = 8.31432 J/(mol K), d = 0.365 nm,
//         N_A = 6.02213e23 /mol                           (hard-sphere mean free path)
// At 25 C and sea level: 101325 Pa, 1.837234e-5 Pa s, 68.6348 nm. Throws GeometryError
// (at the temperature or altitude line) where these have no meaning (T <= 0 K, an
// altitude above the formula's 44 km).
// Newtons per kilogram of CML's loads (f0 in kg): CML divides every force by 9.81, not
// by the standard 9.80665 (cml-berkeley/cmlair mult.f90, setAlt: p0xl = p0 L^2 / 9.81;
// force.f90: the same 9.81 in the intermolecular, contact and shear forces), so its
// f0 balances f0 x 9.81 N. Its torques (uN m) are exact: both sides carry the 9.81.
inline constexpr double kCmlNewtonsPerKg = 9.81;

struct CmlAir {
  double pressure_Pa, viscosity_Pa_s, mean_free_path_m;
  double altitude_m = 0;  // the altitude the standard air is at
};
CmlAir cml_air(const CmlRun& run);

// CML's slip model number (imodel, iqpo in flow.f90) as an hdisim slip plugin name,
// and back; empty / -1 when there is no counterpart.
std::string cml_slip_model(int imodel);
int cml_imodel(const std::string& slip_model);

// CML Air's node count for a requested one (init.f90): 16k + 1, at least 33, at most 993.
int cml_grid_nodes(int requested);

}  // namespace hdisim
