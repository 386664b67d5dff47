// A validated config as a CML Air case (`hdisim export cml`): what CML's run and rail
// files can express, and a refusal at the config's line of what they cannot.
#include <algorithm>
#include <array>

#include <toml++/toml.h>

#include "hdisim/adhesion_model.hpp"
#include "hdisim/cml/cml_exchange.hpp"
#include "hdisim/config/reference.hpp"
#include "hdisim/contact_model.hpp"
#include "hdisim/core/slider.hpp"
#include "hdisim/disk_profile.hpp"
#include "hdisim/friction_law.hpp"
#include "hdisim/geometry/abs_geometry.hpp"
#include "hdisim/geometry/geometry_error.hpp"
#include "hdisim/geometry/load.hpp"
#include "hdisim/plugin.hpp"
#include "hdisim/reynolds/shear_options.hpp"
#include "hdisim/slip_model.hpp"
#include "hdisim/suspension_model.hpp"

namespace hdisim {

namespace fs = std::filesystem;

namespace {

// Errors about the exported config, at the line of the key when the file has it.
class Refuse {
 public:
  explicit Refuse(const fs::path& config) : path_(config) {
    try {
      if (!path_.empty() && fs::exists(path_)) doc_ = toml::parse_file(path_.string());
    } catch (const std::exception&) {
    }
  }
  [[noreturn]] void operator()(const std::string& section, const std::string& key, const std::string& msg) const {
    int line = 0;
    if (const toml::node* n = doc_[section][key].node()) line = int(n->source().begin.line);
    throw std::runtime_error((path_.empty() ? std::string("config") : path_.string()) +
                             (line ? ":" + std::to_string(line) : std::string()) + ": [" + section + "] " + key +
                             ": CML Air's files cannot express this: " + msg);
  }

 private:
  fs::path path_;
  toml::table doc_;
};

// Every parameter of a chosen plugin that has no CML counterpart must be at its
// declared default.
void only_mapped(const PluginChoice& c, const std::vector<std::string>& mapped, const PluginRegistry& registry,
                 const Refuse& refuse) {
  const PluginRecord* rec = registry.find(c.kind, c.name);
  if (!rec) return;
  for (const auto& spec : rec->params.specs()) {
    if (std::find(mapped.begin(), mapped.end(), spec.name) != mapped.end()) continue;
    const auto it = c.params.values().find(spec.name);
    if (it == c.params.values().end() || (spec.default_value && it->second == *spec.default_value)) continue;
    refuse(c.kind, spec.name,
           "the CML run file has no place for this parameter of \"" + c.name + "\": expected its default " +
               (spec.default_value ? value_text(*spec.default_value) : std::string("(none)")) + ", got " +
               value_text(it->second));
  }
}

// [air], [disk], [attitude]: the config's air as is (use_standard_air = 0), one radius,
// skew and rpm at sea level, the initial attitude.
void export_operating_point(const RunConfig& config, CmlRun& r) {
  const Params& air = config.section("air");
  r.p0_Pa = air.real("pressure_Pa");
  r.mean_free_path_m = air.real("mean_free_path_m");
  r.viscosity_Pa_s = air.real("viscosity_Pa_s");
  r.use_standard_air = 0;  // the config's air, as is

  const Params& disk = config.section("disk");
  r.radii_m = {disk.real("radius_m")};
  r.skews_deg = {disk.real("skew_deg")};
  r.rpms = {disk.real("rpm")};
  r.altitudes_m = {0.0};

  const Params& att = config.section("attitude");
  r.hm_m = att.real("fh_m");
  r.pitch_rad = att.real("pitch_rad");
  r.roll_rad = att.real("roll_rad");
}

// [grid]: the node counts (with a note where CML rounds them) and the refinement bands.
void export_grid(const RunConfig& config, const SliderSpec& slider, CmlExport& e) {
  CmlRun& r = e.run;
  const Params& grid = config.section("grid");
  r.nx = int(grid.integer("nx"));
  r.ny = int(grid.integer("ny"));
  for (const auto& [key, n] : {std::pair<const char*, int>{"nx", r.nx}, {"ny", r.ny}})
    if (cml_grid_nodes(n) != n)
      e.notes.push_back(std::string("[grid] ") + key + " = " + std::to_string(n) +
                        ": CML Air rounds it to 16k + 1 nodes (at least 33) and runs " +
                        std::to_string(cml_grid_nodes(n)));
  for (const bool y : {false, true}) {
    const auto& m = grid.reals(y ? "refine_y_m" : "refine_x_m");
    const auto& f = grid.reals(y ? "refine_y_factor" : "refine_x_factor");
    const double shift = y ? 0.5 * slider.width_m : 0.0;  // CML measures y from the ID edge
    for (std::size_t k = 0; k + 1 < m.size() && k / 2 < f.size(); k += 2)
      (y ? r.y_regions : r.x_regions).push_back({m[k] + shift, m[k + 1] + shift, f[k / 2]});
  }
}

// Slip: CML's imodel; [shear] with a note where CML's rule differs.
void export_slip(const RunConfig& config, const PluginRegistry& registry, const Refuse& refuse, CmlExport& e) {
  CmlRun& r = e.run;
  const PluginChoice* slip = config.plugin(kind::slip);
  if (!slip) refuse("slip", "model", "CML Air always has a slip model; expected one, got none");
  r.imodel = cml_imodel(slip->name);
  if (r.imodel < 0)
    refuse("slip", "model",
           "CML Air has no such slip model: expected one of continuum, first_order, second_order, fukui_kaneko, "
           "wu_bogy_first, wu_bogy_second (CML imodel 0, 1, 2, 3, 11, 22), got \"" + slip->name +
               "\"; choose one of them (e.g. --set slip.model=fukui_kaneko)");
  if (slip->name == "fukui_kaneko" && slip->params.has("table") && slip->params.string("table") != "exact")
    refuse("slip", "table",
           "CML Air interpolates a table of the exact Fukui-Kaneko solution: expected \"exact\", got \"" +
               slip->params.string("table") + "\"");
  only_mapped(*slip, {"table"}, registry, refuse);

  if (ShearOptions::from(config.section("shear")).mean_free_path == ShearOptions::MeanFreePath::Local)
    e.notes.push_back("[shear] mean_free_path = \"local\": CML Air evaluates the air shear with the ambient mean free "
                      "path, so its shear force and yaw moment will differ (--set shear.mean_free_path=ambient "
                      "compares like with like)");
}

// Suspension: CML's static load. Its springs and dampers serve hdisim's dynamic
// runs only; CML Air's steady solve has no use for them.
void export_suspension(const RunConfig& config, const Refuse& refuse, CmlRun& r) {
  const PluginChoice* susp = config.plugin(kind::suspension);
  if (!susp || susp->name != "linear")
    refuse("suspension", "model",
           "CML's load parameters are those of the \"linear\" suspension: expected \"linear\", got " +
               (susp ? "\"" + susp->name + "\"" : std::string("none")));
  const Params& s = susp->params;
  r.f0_kg = s.real("preload_N") / kCmlNewtonsPerKg;
  r.xf0_m = s.real("load_x_offset_m");
  r.yf0_m = s.real("load_y_offset_m");
  r.xfs_uN_m = s.real("pitch_torque_N_m") * 1e6;
  r.yfs_uN_m = s.real("roll_torque_N_m") * 1e6;
  r.usestiff = s.boolean("use_static_angles") ? 1 : 0;
  r.psa_rad = s.real("pitch_static_rad");
  r.rsa_rad = s.real("roll_static_rad");
  r.skp_N_m_rad = s.real("pitch_stiffness_N_m_rad");
  r.skr_N_m_rad = s.real("roll_stiffness_N_m_rad");
}

// Contact, friction, intermolecular force: CML's Partial Contact section; no disk profile.
void export_surface(const RunConfig& config, const PluginRegistry& registry, const Refuse& refuse, CmlRun& r) {
  const PluginChoice* contact = config.plugin(kind::contact);
  r.icmodel = 0;
  if (contact) {
    if (contact->name != "greenwood_williamson" && contact->name != "chang_etsion_bogy")
      refuse("contact", "model",
             "CML Air's contact models are Greenwood-Williamson (icmodel 1) and Chang-Etsion-Bogy (icmodel 2): "
             "expected \"greenwood_williamson\" or \"chang_etsion_bogy\", got \"" + contact->name + "\"");
    const bool ceb = contact->name == "chang_etsion_bogy";
    const Params& c = contact->params;
    r.icmodel = ceb ? 2 : 1;
    r.asperity_sigma_m = c.real("asperity_height_std_m");
    r.asperity_density_m2 = c.real("asperity_density_m2");
    r.asperity_radius_m = c.real("asperity_radius_m");
    r.young_Pa = c.real("youngs_modulus_Pa");
    r.poisson = c.real("poisson_ratio");
    r.yield_Pa = ceb ? c.real("yield_strength_Pa") : 0.0;
    std::vector<std::string> mapped = {"asperity_height_std_m", "asperity_density_m2", "asperity_radius_m",
                                       "youngs_modulus_Pa", "poisson_ratio"};
    if (ceb) mapped.push_back("yield_strength_Pa");
    only_mapped(*contact, mapped, registry, refuse);
    for (const char* k : {"asperity_height_std_m", "asperity_density_m2", "asperity_radius_m", "youngs_modulus_Pa"})
      if (c.real(k) == 0)
        refuse("contact", k, "CML Air computes no contact when it is 0: expected a value > 0, got 0");
  }
  if (const PluginChoice* fr = config.plugin(kind::friction)) {
    if (fr->name != "coulomb")
      refuse("friction", "model", "CML Air's friction is Coulomb's (frcoe): expected \"coulomb\", got \"" + fr->name +
                                      "\"");
    r.friction = fr->params.real("friction_coefficient");
    only_mapped(*fr, {"friction_coefficient"}, registry, refuse);
  }
  if (const PluginChoice* ad = config.plugin(kind::adhesion)) {
    if (ad->name != "lennard_jones")
      refuse("adhesion", "model", "CML Air's intermolecular force is the Lennard-Jones form (use_imf = 1): expected "
                                  "\"lennard_jones\", got \"" + ad->name + "\"");
    r.use_imf = 1;
    r.imf_a_J = ad->params.real("hamaker_A_J");
    r.imf_b_J_m6 = ad->params.real("repulsion_B_J_m6");
    only_mapped(*ad, {"hamaker_A_J", "repulsion_B_J_m6"}, registry, refuse);
    if (contact && r.imf_b_J_m6 != 0)
      refuse("adhesion", "repulsion_B_J_m6",
             "with a contact model on, CML Air sets ConstantB to 0 (the contact carries the repulsion): expected 0, "
             "got " + value_text(ParamValue(r.imf_b_J_m6)));
  }
  if (const PluginChoice* dp = config.plugin(kind::disk_profile))
    refuse("disk_profile", "model",
           "CML Air's steady solver flies over a flat disk: expected no disk profile, got \"" + dp->name + "\"");
}

// The rail file: the config's own CML file, or its native ABS translated.
CmlRailFile export_rail(const RunConfig& config, const SliderSpec& slider) {
  CmlRailFile rail;
  std::vector<std::array<double, 2>> poi;
  if (slider.transducer_m.size() >= 2) poi.push_back({slider.transducer_m[0], slider.transducer_m[1]});
  if (slider.abs.empty()) {
    AbsShape flat;
    flat.length_m = slider.length_m;
    flat.width_m = slider.width_m;
    rail = cml_rail_from(flat, slider.thickness_m, poi, "flat slider");
  } else {
    const fs::path abs = config.resolve(slider.abs);
    if (detect_abs_format(abs) == AbsFormat::CmlRail) {
      rail = read_cml_rail(abs);
      rail.thickness_m = slider.thickness_m;
      if (!poi.empty()) {
        rail.poi_x_m.insert(rail.poi_x_m.begin(), poi[0][0]);
        rail.poi_y_m.insert(rail.poi_y_m.begin(), poi[0][1] + 0.5 * slider.width_m);
      }
    } else {
      try {
        rail = cml_rail_from(read_abs_toml(abs, slider.length_m, slider.width_m), slider.thickness_m, poi,
                               abs.string());
      } catch (const GeometryError& g) {
        throw std::runtime_error(g.file() + ": " + g.key() + ": CML Air's files cannot express this: " + g.reason());
      }
    }
  }
  return rail;
}

}  // namespace

CmlExport cml_from_config(const RunConfig& config, const PluginRegistry& registry) {
  CmlExport e;
  const Refuse refuse(config.path);
  e.run.source = config.path.string();
  e.run.comments =
      "exported by hdisim from " + (config.path.empty() ? std::string("a config") : config.path.filename().string());
  const SliderSpec slider = SliderSpec::from(config.section("slider"));
  export_operating_point(config, e.run);
  export_grid(config, slider, e);
  export_slip(config, registry, refuse, e);
  export_suspension(config, refuse, e.run);
  export_surface(config, registry, refuse, e.run);
  e.rail = export_rail(config, slider);
  return e;
}

}  // namespace hdisim
