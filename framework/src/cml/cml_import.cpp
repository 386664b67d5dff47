// The CML Air case as an hdisim config: the text of the config and where each of its
// values came from (`hdisim import cml`; the mapping rules are in docs/geometry.md).
#include "hdisim/cml/cml_import.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "hdisim/geometry/geometry_error.hpp"
#include "hdisim/text.hpp"

namespace hdisim {

namespace {

// A TOML float for a config a person reads: 15 significant digits drop the noise of
// unit conversions (0.0003 - 0.00035 = -5.000000000000002e-05) and stay well inside
// any tolerance that matters; always with a '.' or an exponent.
std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  std::string s(buf);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string comment_block(const std::string& text) {
  std::string out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    // TOML comments must be UTF-8 without control characters; CML files are often
    // Latin-1 (fuzzing found configs that hdisim could not read back).
    for (char& c : line)
      if (const auto u = static_cast<unsigned char>(c); u >= 0x7f || (u < 0x20 && u != '\t')) c = '?';
    out += "#   " + line + "\n";
  }
  return out;
}

// CML's refinement regions as hdisim bands in the slider frame; CML's "Amount" is
// taken as the density factor (its manual's exact meaning is not available here).
struct Bands {
  std::vector<double> m, factor;
  int line = 0;  // of the first imported region
};
Bands bands(const CmlRun& run, bool y, double lo, double hi, double shift, std::vector<std::string>& warnings) {
  const auto& regions = y ? run.y_regions : run.x_regions;
  const char* axis = y ? "y" : "x";
  Bands out;
  for (std::size_t k = 0; k < regions.size(); ++k) {
    const auto& r = regions[k];
    const double a = std::max(lo, r.lower_m + shift), b = std::min(hi, r.upper_m + shift);
    std::ostringstream where;
    where << run.source << ":" << run.line(std::string(axis) + " region " + std::to_string(k + 1)) << ": CML "
          << axis << " refinement region " << k + 1 << " [" << r.lower_m << ", " << r.upper_m << "] m, amount "
          << r.amount;
    if (!(a < b)) {
      warnings.push_back(where.str() + " lies outside the slider; not imported");
      continue;
    }
    if (!(r.amount > 1)) {
      warnings.push_back(where.str() + " does not refine (amount <= 1); not imported");
      continue;
    }
    if (out.line == 0) out.line = run.line(std::string(axis) + " region " + std::to_string(k + 1));
    out.m.push_back(a);
    out.m.push_back(b);
    out.factor.push_back(r.amount);
  }
  return out;
}

std::string array(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + num(v[k]);
  return s + "]";
}

// Writes the config section by section and remembers where each value came from.
class Writer {
 public:
  explicit Writer(CmlImport& out) : out_(out) {}
  void section(const std::string& name) { out_.sections.push_back({name, {}}); }
  void comment(const std::string& text) {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out_.sections.back().lines.push_back("# " + l);
  }
  void key(const std::string& key, const std::string& value, const std::string& file, int line,
           const std::string& field, const std::string& note = {}) {
    out_.sections.back().lines.push_back(key + " = " + value + (note.empty() ? "" : "  # " + note));
    out_.keys.push_back({out_.sections.back().name, key, file, line, field});
  }
  void real(const std::string& k, double v, const CmlRun& run, const std::string& field,
            const std::string& note = {}) {
    key(k, num(v), run.source, run.line(field), field, note);
  }

 private:
  CmlImport& out_;
};

// CML's user-defined slip law (imodel 8), Qbar = 1 + beta Kn + gamma Kn^2, when its
// coefficients are those of a plugin.
std::string user_slip_model(double beta, double gamma) {
  const struct {
    double b, g;
    const char* name;
  } known[] = {{0, 0, "continuum"}, {6, 0, "first_order"}, {6, 6, "second_order"}, {4, 0, "wu_bogy_first"},
               {4, 3, "wu_bogy_second"}};
  for (const auto& k : known)
    if (beta == k.b && gamma == k.g) return k.name;
  return {};
}

// The import, one config section after another; each step writes its section and
// the warnings about what it could not carry over.
struct Importer {
  const CmlRun& run;
  const CmlRailFile& rail;
  const std::string& abs_in_config;
  CmlImport& out;
  Writer w{out};
  std::vector<std::string>& warn = out.warnings;
  const CmlAir std_air = cml_air(run);  // the air CML runs with
  const double g = kCmlNewtonsPerKg;  // CML gives the load in kg
  const double L = rail.length_m, W = rail.width_m;

  std::string at(const std::string& field) const {
    return run.source + ":" + std::to_string(run.line(field)) + ": " + field + ": ";
  }

  // the comment lines above the first section: the files and CML's comments
  void header() {
    std::ostringstream head;
    head << "# hdisim run config imported from the CML Air files\n"
         << "#   run:  " << run.source << "\n#   rail: " << rail.source << "\n"
         << "# by `hdisim import cml`. Mapping rules: docs/geometry.md.\n";
    if (!run.comments.empty()) head << "# CML comments:\n" << comment_block(run.comments);
    out.header = head.str();
  }

  // [air]: the file's air, or CML's standard air that replaces it
  void air() {
    w.section("air");
    if (run.use_standard_air) {
      std::ostringstream c;
      c << "use_standard_air = 1: CML's standard air at " << run.temperature_C << " C, altitude " << num(std_air.altitude_m)
        << " m (mult.f90, setAlt) replaces the file's values (p0 = " << num(run.p0_Pa)
        << ", al = " << num(run.mean_free_path_m) << ", vis = " << num(run.viscosity_Pa_s) << ")";
      w.comment(c.str());
      for (const auto& [k, v] : {std::pair<const char*, double>{"pressure_Pa", std_air.pressure_Pa},
                                 {"viscosity_Pa_s", std_air.viscosity_Pa_s},
                                 {"mean_free_path_m", std_air.mean_free_path_m}})
        w.key(k, num(v), run.source, run.line("use_standard_air"), "use_standard_air");
    } else {
      w.real("pressure_Pa", std_air.pressure_Pa, run, "p0");
      w.real("viscosity_Pa_s", std_air.viscosity_Pa_s, run, "vis");
      w.real("mean_free_path_m", std_air.mean_free_path_m, run, "al");
    }
    if (run.do_humidity) warn.push_back(at("do_humidity") + "do_humidity = 1: humidity is not modelled by hdisim; ignored");
  }

  // [slider]: the rail file's size, and the rail file as the ABS
  void slider() {
    w.section("slider");
    for (const auto& [k, v] : {std::pair<const char*, double>{"length_m", L}, {"width_m", W},
                               {"thickness_m", rail.thickness_m}})
      w.key(k, num(v), rail.source, 3, "L W T");
    w.key("abs", text::toml_quoted(abs_in_config), rail.source, 0, "the rail file");
  }

  // [disk]: the first radius, skew and rpm; the altitudes CML would not run
  void disk() {
    w.section("disk");
    w.real("rpm", run.rpms.front(), run, "RPMs");
    w.real("radius_m", run.radii_m.front(), run, "radii");
    w.real("skew_deg", run.skews_deg.front(), run, "skews");
    if (run.radii_m.size() > 1 || run.rpms.size() > 1) {
      std::ostringstream m;
      m << at("radii") << "the run file lists " << run.radii_m.size() << " radii and " << run.rpms.size()
        << " rpms; only the first of each (r = " << run.radii_m.front() << " m, skew " << run.skews_deg.front()
        << " deg, " << run.rpms.front() << " rpm) is imported";
      warn.push_back(m.str());
      w.comment("only the first of the run file's radii/skews/rpms; the others were:");
      for (std::size_t k = 1; k < run.radii_m.size(); ++k)
        w.comment("  radius_m = " + num(run.radii_m[k]) + ", skew_deg = " + num(run.skews_deg[k]));
      for (std::size_t k = 1; k < run.rpms.size(); ++k) w.comment("  rpm = " + num(run.rpms[k]));
    }
    // CML runs its first altitude after sorting them; with the file's own air it ignores
    // them all (init.f90, CheckAlts).
    const bool other_altitudes = run.use_standard_air ? run.altitudes_m.size() > 1
                                                      : std::any_of(run.altitudes_m.begin(), run.altitudes_m.end(),
                                                                    [](double a) { return a != 0; });
    if (other_altitudes)
      warn.push_back(at("altitudes") +
                     (run.use_standard_air
                          ? "the run file lists " + std::to_string(run.altitudes_m.size()) +
                                " altitudes; only CML's first (the lowest, " + num(std_air.altitude_m) +
                                " m) is imported, in the standard air's pressure"
                          : std::string("CML Air ignores altitudes with use_standard_air = 0 (init.f90, CheckAlts); "
                                        "so does the import")));
  }

  // [grid]: CML's node counts as CML rounds them, its refinement regions as bands
  void grid() {
    w.section("grid");
    for (const auto& [k, n] : {std::pair<const char*, int>{"nx", run.nx}, {"ny", run.ny}}) {
      const int cml = cml_grid_nodes(n);
      w.key(k, std::to_string(cml), run.source, run.line(k), k,
            cml == n ? "" : "CML Air runs " + std::string(k) + " = " + std::to_string(n) + " as " + std::to_string(cml));
      if (cml != n)
        warn.push_back(at(k) + k + " = " + std::to_string(n) + ": CML Air rounds its grid to 16k + 1 nodes, at least 33, "
                       "and runs " + std::to_string(cml) + "; imported as " + std::to_string(cml));
    }
    const Bands bx = bands(run, false, 0.0, L, 0.0, warn), by = bands(run, true, -0.5 * W, 0.5 * W, -0.5 * W, warn);
    if (!bx.m.empty()) {
      w.key("refine_x_m", array(bx.m), run.source, bx.line, "Mesh Refinement in X Direction");
      w.key("refine_x_factor", array(bx.factor), run.source, bx.line, "Mesh Refinement in X Direction");
    }
    if (!by.m.empty()) {
      w.comment("CML's y regions are measured from the ID edge; here from the centre line (y - W/2)");
      w.key("refine_y_m", array(by.m), run.source, by.line, "Mesh Refinement in Y Direction");
      w.key("refine_y_factor", array(by.factor), run.source, by.line, "Mesh Refinement in Y Direction");
    }
    if (run.nsx > 1 || run.nsy > 1)
      warn.push_back(at("nsx") + "CML's grid sections (nsx, nsy > 1) are not imported; hdisim places its own "
                     "non-uniform grid");
  }

  // [attitude]: CML's initial attitude
  void attitude() {
    w.section("attitude");
    w.comment("CML's initial attitude");
    w.real("fh_m", run.hm_m, run, "hm");
    w.real("pitch_rad", run.pitch_rad, run, "pitch");
    w.real("roll_rad", run.roll_rad, run, "roll");
  }

  // [slip] and [shear]: the slip model of imodel, CML's air-shear rule
  void slip() {
    std::string slip = cml_slip_model(run.imodel);
    if (run.imodel == 8) slip = user_slip_model(run.beta, run.gamma);
    w.section("slip");
    if (slip.empty()) {
      warn.push_back(at("imodel") + "CML slip model imodel = " + std::to_string(run.imodel) +
                     (run.imodel == 8 ? " (beta = " + num(run.beta) + ", gamma = " + num(run.gamma) + ")" : "") +
                     " has no hdisim plugin; fukui_kaneko written instead, check [slip]");
      w.comment("CML imodel = " + std::to_string(run.imodel) + " has no hdisim plugin: check this choice");
      slip = "fukui_kaneko";
    } else {
      w.comment("CML imodel = " + std::to_string(run.imodel));
    }
    w.key("model", text::toml_quoted(slip), run.source, run.line("imodel"), "imodel");
    if (run.accommodation != 1)
      warn.push_back(at("accommodation") + "accommodation coefficient " + num(run.accommodation) +
                     " is not imported: hdisim's slip models assume full accommodation");

    w.section("shear");
    w.comment("CML Air's air shear uses the ambient mean free path, mu U / (h + 2 lambda_a) (force.f90)");
    w.key("mean_free_path", text::toml_quoted("ambient"), run.source, 0, "CML Air's shear rule");
  }

  // [suspension]: the linear suspension's load, offsets, torques and stiffnesses
  void suspension() {
    w.section("suspension");
    w.key("model", text::toml_quoted("linear"), run.source, 0, "Load Parameters");
    w.real("preload_N", run.f0_kg * g, run, "f0", "f0 = " + num(run.f0_kg) + " kg x 9.81 N/kg, CML's");
    w.real("load_x_offset_m", run.xf0_m, run, "xf0");
    w.real("load_y_offset_m", run.yf0_m, run, "yf0");
    w.real("pitch_torque_N_m", run.xfs_uN_m * 1e-6, run, "xfs", "xfs = " + num(run.xfs_uN_m) + " uN m");
    w.real("roll_torque_N_m", run.yfs_uN_m * 1e-6, run, "yfs", "yfs = " + num(run.yfs_uN_m) + " uN m");
    w.key("use_static_angles", run.usestiff ? "true" : "false", run.source, run.line("usestiff"), "usestiff");
    w.real("pitch_static_rad", run.psa_rad, run, "psa");
    w.real("roll_static_rad", run.rsa_rad, run, "rsa");
    w.real("pitch_stiffness_N_m_rad", run.skp_N_m_rad, run, "skp");
    w.real("roll_stiffness_N_m_rad", run.skr_N_m_rad, run, "skr");
  }

  // [adhesion], [contact], [friction]: the intermolecular force and asperity contact
  void surface() {
    // Contact: CML's getrcf computes nothing when any of these is zero.
    const bool gw = run.icmodel == 1, ceb = run.icmodel == 2;
    bool contact = gw || ceb;
    if (run.icmodel != 0 && !contact)
      warn.push_back(at("icmodel") + "CML contact model icmodel = " + std::to_string(run.icmodel) +
                     " is unknown (1 = Greenwood-Williamson, 2 = Chang-Etsion-Bogy); no contact imported");
    if (contact && (run.young_Pa == 0 || run.asperity_sigma_m == 0 || run.asperity_density_m2 == 0 ||
                    run.asperity_radius_m == 0)) {
      warn.push_back(at("icmodel") + "icmodel = " + std::to_string(run.icmodel) +
                     " with a zero eyoung, stdasp, dnsasp or rdsasp: CML Air computes no contact then; none imported");
      contact = false;
    }
    if (run.use_imf && !run.has_imf_constants)
      warn.push_back(at("icmodel") + "the intermolecular force is on but this older Partial Contact record gives no "
                     "ConstantA and ConstantB (CML Air then runs with its uninitialised, in practice zero, constants); "
                     "no [adhesion] imported");
    if (run.use_imf && run.has_imf_constants) {
      w.section("adhesion");
      w.comment(run.imf_from_icmodel ? "CML icmodel = 3 (the old switch): intermolecular force on, no contact"
                                     : "CML use_imf = 1: the intermolecular force p = -A/(6 pi h^3) + B/(45 pi h^9)");
      w.key("model", text::toml_quoted("lennard_jones"), run.source, run.line(run.imf_from_icmodel ? "icmodel" : "use_imf"),
            run.imf_from_icmodel ? "icmodel" : "use_imf");
      w.real("hamaker_A_J", run.imf_a_J, run, "ConstantA");
      // CML's ProcessParameter: with a contact model on, the repulsive term is dropped
      // (contact carries the repulsion).
      if (run.icmodel != 0)
        w.key("repulsion_B_J_m6", num(0.0), run.source, run.line("ConstantB"), "ConstantB",
              "CML sets ConstantB = " + num(run.imf_b_J_m6) + " to 0 when icmodel != 0");
      else
        w.real("repulsion_B_J_m6", run.imf_b_J_m6, run, "ConstantB");
      out.plugins["adhesion"] = "lennard_jones";
    }
    if (contact) {
      const std::string model = gw ? "greenwood_williamson" : "chang_etsion_bogy";
      w.section("contact");
      w.comment("CML icmodel = " + std::to_string(run.icmodel) + (gw ? " (Greenwood-Williamson)" : " (Chang-Etsion-Bogy)") +
                "; CML's eyoung enters the asperity law as the composite modulus");
      w.key("model", text::toml_quoted(model), run.source, run.line("icmodel"), "icmodel");
      w.real("asperity_height_std_m", run.asperity_sigma_m, run, "stdasp");
      w.real("asperity_density_m2", run.asperity_density_m2, run, "dnsasp");
      w.real("asperity_radius_m", run.asperity_radius_m, run, "rdsasp");
      w.real("youngs_modulus_Pa", run.young_Pa, run, "eyoung");
      w.real("poisson_ratio", run.poisson, run, "pratio");
      if (ceb) w.real("yield_strength_Pa", run.yield_Pa, run, "yldstr");
      out.plugins["contact"] = model;
      w.section("friction");
      w.comment("CML frcoe: Coulomb friction on the asperity contact pressure");
      w.key("model", text::toml_quoted("coulomb"), run.source, run.line("frcoe"), "frcoe");
      w.real("friction_coefficient", run.friction, run, "frcoe");
      out.plugins["friction"] = "coulomb";
    }
  }

  // what CML's file holds that the config cannot: warnings only
  void ignored() {
    if (run.potential_V != 0)
      warn.push_back(at("elecpot") + "electrostatic potential elecpot = " + num(run.potential_V) +
                     " V is not imported (no electrostatic force in hdisim)");
    if (run.sensitivities) warn.push_back(run.source + ": CML sensitivity increments are not imported");
    for (const auto& n : run.unknown_parameters)
      warn.push_back(at(n) + "unknown additional parameter '" + n + "' (CML Air ignores it too)");
  }
};

}  // namespace

const CmlImportedKey* CmlImport::find(const std::string& dotted) const {
  for (const auto& k : keys)
    if (k.section + "." + k.key == dotted) return &k;
  return nullptr;
}

std::string CmlImport::toml_without(const std::vector<std::string>& kinds) const {
  std::string s = header;
  for (const auto& sec : sections) {
    if (std::find(kinds.begin(), kinds.end(), sec.name) != kinds.end()) continue;
    s += "\n[" + sec.name + "]\n";
    for (const auto& l : sec.lines) s += l + "\n";
  }
  return s;
}

CmlImport cml_to_config(const CmlRun& run, const CmlRailFile& rail, const std::string& abs_in_config,
                        const std::string& output_dir) {
  CmlImport out;
  Importer imp{run, rail, abs_in_config, out};
  imp.header();
  imp.air();
  imp.slider();
  imp.disk();
  imp.grid();
  imp.attitude();
  imp.slip();
  imp.suspension();
  imp.surface();
  imp.ignored();
  Writer& w = imp.w;
  if (!output_dir.empty()) {
    w.section("output");
    w.key("dir", text::toml_quoted(output_dir), run.source, 0, "");
  }
  out.toml = out.toml_without({});
  return out;
}

}  // namespace hdisim
