#include "hdisim/geometry/cml_run.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <fstream>
#include <sstream>

#include "hdisim/geometry/geometry_error.hpp"
#include "hdisim/text.hpp"
#include "records.hpp"

namespace hdisim {

using geometry_detail::Records;
using geometry_detail::TextLine;

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

using text::trim;

bool is_header(const TextLine& l) {
  const std::string t = trim(l.text);
  return t.size() >= 3 && t[0] == '*';
}

// "***************Load Parameters***************" -> "load parameters"
std::string header_name(const TextLine& l) {
  std::string t = trim(l.text);
  t.erase(std::remove(t.begin(), t.end(), '*'), t.end());
  return lower(trim(t));
}

struct Section {
  std::string name;
  int line;                 // the header's line
  std::size_t begin, end;  // body lines
};

int as_int(Records& in, double v, const std::string& what) {
  // |v| bounded too: fuzzing found int(1e15), which is undefined.
  if (v != std::floor(v) || !(std::abs(v) < 2147483648.0))
    in.fail(in.last_line(), what, "expected an integer, got " + geometry_detail::number_text(v));
  return int(v);
}

// A Fortran read of `n` values consumes one record even when n is zero (the empty
// "xnt(i), i = 2, nsx" lines of a single-region grid).
std::vector<double> read_list(Records& in, std::size_t n, const std::string& what) {
  if (n == 0) {
    in.skip_line();
    return {};
  }
  return in.numbers(n, what);
}

// Skips a label line and returns its number of words: CML's reader decides from it
// how many values the next record holds (older files have fewer).
std::size_t label(Records& in, const std::string& what) {
  const TextLine* l = in.peek();
  if (!in.skip_line()) in.fail(in.last_line(), what, "unexpected end of the section: expected a label line");
  return l->tokens.size();
}

}  // namespace

int CmlRun::line(const std::string& field) const {
  const auto it = lines.find(field);
  return it == lines.end() ? 0 : it->second;
}

CmlRun parse_cml_run(std::string_view text, const std::string& source_name) {
  const auto lines = geometry_detail::split_lines(text);
  std::vector<Section> sections;
  for (std::size_t k = 0; k < lines.size(); ++k)
    if (is_header(lines[k])) {
      if (!sections.empty()) sections.back().end = k;
      sections.push_back({header_name(lines[k]), lines[k].number, k + 1, lines.size()});
    }
  const auto find = [&](const std::string& key) -> const Section* {
    for (const auto& s : sections)
      if (s.name.find(key) != std::string::npos) return &s;
    return nullptr;
  };
  const auto need = [&](const std::string& key, const std::string& title) -> const Section& {
    const Section* s = find(key);
    if (!s)
      throw GeometryError(source_name, 0, title,
                          "missing section '***" + title + "***': is this a CML Air run file (Run.dat)?");
    return *s;
  };
  const auto records = [&](const Section& s) { return Records(lines, s.begin, s.end, source_name); };

  CmlRun run;
  run.source = source_name;
  const auto mark = [&](const Records& in, std::initializer_list<const char*> fields) {
    for (const char* f : fields) run.lines[f] = in.last_line();
  };
  if (const Section* s = find("solution control")) {
    Records in = records(*s);
    label(in, "Solution Control");
    const auto v = in.numbers(5, "Solution Control (istiff isolv ioldg iadpt isave)");
    run.istiff = as_int(in, v[0], "istiff");
    run.isolv = as_int(in, v[1], "isolv");
    run.ioldg = as_int(in, v[2], "ioldg");
    run.iadpt = as_int(in, v[3], "iadpt");
    run.isave = as_int(in, v[4], "isave");
  }
  {
    Records in = records(need("attitude", "Initial Attitude"));
    label(in, "Initial Attitude");
    const auto v = in.numbers(3, "Initial Attitude (hm pitch roll)");
    mark(in, {"hm", "pitch", "roll"});
    run.hm_m = v[0];
    run.pitch_rad = v[1];
    run.roll_rad = v[2];
  }
  {
    Records in = records(need("runs", "Runs"));
    const std::size_t words = label(in, "Runs");
    const std::string what = words < 4 ? "Runs (irad irpm ialt)" : "Runs (irad irpm ialt sort)";
    const auto v = in.numbers(words < 4 ? 3 : 4, what);
    for (double c : v)
      if (c != std::floor(c) || c < 0 || c > double(in.numbers_left()))
        in.fail(in.last_line(), what,
                "expected counts >= 0 that the rest of the section can hold (at most " +
                    std::to_string(in.numbers_left()) + "), got " + geometry_detail::number_text(c));
    if (v[0] < 1 || v[1] < 1)
      in.fail(in.last_line(), what, "expected at least one radius and one rpm (irad, irpm >= 1), got irad = " +
                                        std::to_string(int(v[0])) + ", irpm = " + std::to_string(int(v[1])));
    if (v.size() > 3) run.sort = int(v[3]);
    label(in, "radii");
    run.radii_m = read_list(in, std::size_t(v[0]), "radii (m)");
    mark(in, {"radii"});
    label(in, "skews");
    run.skews_deg = read_list(in, std::size_t(v[0]), "skews (deg), one per radius");
    mark(in, {"skews"});
    label(in, "RPMs");
    run.rpms = read_list(in, std::size_t(v[1]), "RPMs");
    mark(in, {"RPMs"});
    label(in, "altitudes");
    run.altitudes_m = read_list(in, std::size_t(v[2]), "altitudes (m)");
    mark(in, {"altitudes"});
  }
  {
    Records in = records(need("air", "Air Parameters"));
    label(in, "Air Parameters");
    const auto v = in.numbers(3, "Air Parameters (p0 al vis)");
    mark(in, {"p0", "al", "vis"});
    run.p0_Pa = v[0];
    run.mean_free_path_m = v[1];
    run.viscosity_Pa_s = v[2];
  }
  {
    Records in = records(need("load", "Load Parameters"));
    if (label(in, "Load Parameters") < 4) {  // files without suspension stiffnesses
      auto v = in.numbers(3, "Load Parameters (f0 xf0 yf0)");
      mark(in, {"f0", "xf0", "yf0"});
      run.f0_kg = v[0];
      run.xf0_m = v[1];
      run.yf0_m = v[2];
      label(in, "Load Parameters");
      v = in.numbers(3, "Load Parameters (xfs yfs emax)");
      mark(in, {"xfs", "yfs", "emax"});
      run.xfs_uN_m = v[0];
      run.yfs_uN_m = v[1];
      run.emax = v[2];
    } else {
      auto v = in.numbers(6, "Load Parameters (f0 xf0 yf0 psa rsa usestiff)");
      mark(in, {"f0", "xf0", "yf0", "psa", "rsa", "usestiff"});
      run.f0_kg = v[0];
      run.xf0_m = v[1];
      run.yf0_m = v[2];
      run.psa_rad = v[3];
      run.rsa_rad = v[4];
      run.usestiff = as_int(in, v[5], "usestiff");
      label(in, "Load Parameters");
      v = in.numbers(5, "Load Parameters (xfs yfs emax skp skr)");
      mark(in, {"xfs", "yfs", "emax", "skp", "skr"});
      run.xfs_uN_m = v[0];
      run.yfs_uN_m = v[1];
      run.emax = v[2];
      run.skp_N_m_rad = v[3];
      run.skr_N_m_rad = v[4];
    }
  }
  {
    Records in = records(need("grid control", "Grid Control"));
    label(in, "Grid Control");
    auto n = in.integers(2, "Grid Control (nx ny)", 1, 100000);
    mark(in, {"nx", "ny"});
    run.nx = int(n[0]);
    run.ny = int(n[1]);
    label(in, "Grid Control");
    n = in.integers(3, "Grid Control (nsx nsy isymm)", 0, 1000);
    mark(in, {"nsx", "nsy", "isymm"});
    run.nsx = int(n[0]);
    run.nsy = int(n[1]);
    run.isymm = int(n[2]);
    const std::size_t nsx = std::size_t(std::max(run.nsx, 1)), nsy = std::size_t(std::max(run.nsy, 1));
    label(in, "xnt");
    read_list(in, nsx - 1, "xnt(i), i = 2, nsx");
    label(in, "nxt");
    read_list(in, nsx - 1, "nxt(i), i = 2, nsx");
    label(in, "dxr");
    read_list(in, nsx, "dxr(i), i = 1, nsx");
    label(in, "ynt");
    read_list(in, nsy - 1, "ynt(i), i = 2, nsy");
    label(in, "nyt");
    read_list(in, nsy - 1, "nyt(i), i = 2, nsy");
    label(in, "dyr");
    read_list(in, nsy, "dyr(i), i = 1, nsy");
  }
  if (const Section* s = find("adaptive grid")) {
    Records in = records(*s);
    label(in, "Adaptive Grid");
    auto v = in.numbers(4, "Adaptive Grid (difmax_x decay_x ipmax_x iadaptmode_x)");
    run.difmax_x = v[0];
    run.decay_x = v[1];
    run.ipmax_x = as_int(in, v[2], "ipmax_x");
    run.iadaptmode_x = as_int(in, v[3], "iadaptmode_x");
    label(in, "Adaptive Grid");
    v = in.numbers(3, "Adaptive Grid (difmax_y decay_y ipmax_y)");
    run.difmax_y = v[0];
    run.decay_y = v[1];
    run.ipmax_y = as_int(in, v[2], "ipmax_y");
  }
  for (const char axis : {'x', 'y'}) {
    const Section* s = find(std::string("refinement in ") + axis);
    if (!s) continue;
    Records in = records(*s);
    const std::string what = std::string("Mesh Refinement in ") + char(std::toupper(axis)) + " Direction";
    label(in, what);
    const long count = in.integer(what + " (numRegions)", 0, long(in.lines_left()));
    label(in, what);
    auto& regions = axis == 'x' ? run.x_regions : run.y_regions;
    for (long k = 0; k < count; ++k) {
      const auto v = in.numbers(3, what + " region " + std::to_string(k + 1) + " (Lower Upper Amount)");
      run.lines[std::string(1, axis) + " region " + std::to_string(k + 1)] = in.last_line();
      regions.push_back({v[0], v[1], v[2]});
    }
  }
  {
    Records in = records(need("reynolds", "Reynolds Equation"));
    const std::size_t words = label(in, "Reynolds Equation");
    const std::size_t n = words < 6 ? 5 : words < 7 ? 6 : 7;
    const std::string names[] = {"ischeme", "imodel", "akmax", "beta", "gamma", "accommodation", "mgnest"};
    std::string what = "Reynolds Equation (";
    for (std::size_t k = 0; k < n; ++k) what += (k ? " " : "") + names[k];
    const auto v = in.numbers(n, what + ")");
    mark(in, {"ischeme", "imodel", "akmax", "beta", "gamma", "accommodation", "mgnest"});
    run.ischeme = as_int(in, v[0], "ischeme");
    run.imodel = as_int(in, v[1], "imodel");
    run.akmax = v[2];
    run.beta = v[3];
    run.gamma = v[4];
    if (n > 5) run.accommodation = v[5];
    if (n > 6) run.mgnest = as_int(in, v[6], "mgnest");
  }
  if (const Section* s = find("partial contact")) {
    Records in = records(*s);
    if (label(in, "Partial Contact") < 4) {  // before CMLAir 6.20: no Hamaker constants
      const auto v = in.numbers(3, "Partial Contact (icmodel stdasp dnsasp)");
      mark(in, {"icmodel", "stdasp", "dnsasp"});
      run.icmodel = as_int(in, v[0], "icmodel");
      run.asperity_sigma_m = v[1];
      run.asperity_density_m2 = v[2];
      run.has_imf_constants = false;
    } else {
      const auto v = in.numbers(5, "Partial Contact (icmodel stdasp dnsasp ConstantA ConstantB)");
      mark(in, {"icmodel", "stdasp", "dnsasp", "ConstantA", "ConstantB"});
      run.icmodel = as_int(in, v[0], "icmodel");
      run.asperity_sigma_m = v[1];
      run.asperity_density_m2 = v[2];
      run.imf_a_J = v[3];
      run.imf_b_J_m6 = v[4];
    }
    // CML's old way of turning the intermolecular force on.
    if (run.icmodel == 3) {
      run.icmodel = 0;
      run.use_imf = 1;
      run.imf_from_icmodel = true;
    }
    if (label(in, "Partial Contact") < 4) {  // before the electrostatic potential
      const auto v = in.numbers(3, "Partial Contact (rdsasp eyoung yldstr)");
      mark(in, {"rdsasp", "eyoung", "yldstr"});
      run.asperity_radius_m = v[0];
      run.young_Pa = v[1];
      run.yield_Pa = v[2];
    } else {
      const auto v = in.numbers(4, "Partial Contact (rdsasp eyoung yldstr elecpot)");
      mark(in, {"rdsasp", "eyoung", "yldstr", "elecpot"});
      run.asperity_radius_m = v[0];
      run.young_Pa = v[1];
      run.yield_Pa = v[2];
      run.potential_V = v[3];
    }
    label(in, "Partial Contact");
    const auto v = in.numbers(2, "Partial Contact (frcoe pratio)");
    mark(in, {"frcoe", "pratio"});
    run.friction = v[0];
    run.poisson = v[1];
  }
  run.has_sbl_block = find("sbl") != nullptr;
  if (const Section* s = find("sensitivities")) {
    Records in = records(*s);
    for (const char* what : {"Sensitivities (crowninc camberinc twistinc)", "Sensitivities (tlnginc tanginc loadinc)",
                             "Sensitivities (ptrqinc rtrquinc recessinc)"}) {
      label(in, "Sensitivities");
      for (double v : in.numbers(3, what)) run.sensitivities = run.sensitivities || v != 0;
    }
    if (!in.at_end()) {
      label(in, "Sensitivities");
      run.iwscale = as_int(in, in.number("Sensitivities (iwscale)"), "iwscale");
    }
  }
  if (const Section* s = find("additional parameters")) {
    // Name lines and value lines in pairs, matched by name as CML's ProcessParameter
    // does (a name containing "use_imf" is use_imf, and so on, in its order).
    std::vector<const TextLine*> body;
    for (std::size_t k = s->begin; k < s->end; ++k)
      if (!lines[k].tokens.empty()) body.push_back(&lines[k]);
    for (std::size_t k = 0; k < body.size(); k += 2) {
      const TextLine& names = *body[k];
      if (k + 1 >= body.size())
        throw GeometryError(source_name, names.number, "Additional Parameters",
                            "expected a line of values below the names '" + trim(names.text) +
                                "', got the end of the section");
      const TextLine& values = *body[k + 1];
      if (values.tokens.size() != names.tokens.size())
        throw GeometryError(source_name, values.number, "Additional Parameters",
                            "expected one value per name (" + std::to_string(names.tokens.size()) + ": " +
                                trim(names.text) + "), got " + std::to_string(values.tokens.size()) + " values");
      Records one(lines, std::size_t(values.number - 1), std::size_t(values.number), source_name);
      const auto v = one.numbers(values.tokens.size(), "Additional Parameters (" + trim(names.text) + ")");
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string& n = names.tokens[i];
        const auto has = [&](const char* w) { return n.find(w) != std::string::npos; };
        const auto flag = [&](int& out) {
          if (v[i] != std::floor(v[i]) || std::abs(v[i]) > 1e9)
            throw GeometryError(source_name, values.number, n,
                                "expected an integer (0 = off, 1 = on), got " + values.tokens[i]);
          out = int(v[i]);
        };
        if (has("output_shear")) flag(run.output_shear);
        else if (has("use_imf")) flag(run.use_imf);
        else if (has("do_humidity")) flag(run.do_humidity);
        else if (has("humidity")) run.humidity = v[i];
        else if (has("temperature")) run.temperature_C = v[i];
        else if (has("standard_air")) run.use_standard_air = v[i] != 0 ? 1 : 0;
        else run.unknown_parameters.push_back(n);
        run.lines[has("standard_air") ? "use_standard_air" : n] = values.number;
      }
    }
  }
  if (const Section* s = find("comments")) {
    for (std::size_t k = s->begin; k < s->end; ++k) {
      const std::string t = trim(lines[k].text);
      if (!t.empty()) run.comments += (run.comments.empty() ? "" : "\n") + t;
    }
  }
  return run;
}

CmlRun read_cml_run(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw GeometryError(file.string(), 0, "", "cannot open the CML run file");
  std::ostringstream os;
  os << in.rdbuf();
  return parse_cml_run(os.str(), file.string());
}

// CML Air's iqpo (flow.f90): 0 continuum, 1 first order, 2 second order, 3 and 4
// Fukui-Kaneko (3 is read as the tabulated exact solution, 4 computes it directly),
// 11 and 22 Wu and Bogy's new first and second order. Others (15, 6, 8) have no plugin.
std::string cml_slip_model(int imodel) {
  switch (imodel) {
    case 0: return "continuum";
    case 1: return "first_order";
    case 2: return "second_order";
    case 3:
    case 4: return "fukui_kaneko";
    case 11: return "wu_bogy_first";
    case 22: return "wu_bogy_second";
    default: return {};
  }
}

int cml_imodel(const std::string& slip_model) {
  for (int m : {0, 1, 2, 3, 11, 22})
    if (cml_slip_model(m) == slip_model) return m;
  return -1;
}

// nxx = nyx = 1000 in CML Air's Q4_sizes (common.f90): 993 nodes at most.
int cml_grid_nodes(int n) { return std::max(std::min((n + 7) / 16 * 16 + 1, (1000 - 2) / 16 * 16 + 1), 33); }

// ---------------------------------------------------------------------------------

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

std::string toml_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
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
  auto& warn = out.warnings;
  const auto at = [&](const std::string& field) {
    return run.source + ":" + std::to_string(run.line(field)) + ": " + field + ": ";
  };
  Writer w(out);
  const double g = kCmlNewtonsPerKg;  // CML gives the load in kg
  const double L = rail.length_m, W = rail.width_m;

  std::ostringstream head;
  head << "# hdisim run config imported from the CML Air files\n"
       << "#   run:  " << run.source << "\n#   rail: " << rail.source << "\n"
       << "# by `hdisim import cml`. Mapping rules: docs/geometry.md.\n";
  if (!run.comments.empty()) head << "# CML comments:\n" << comment_block(run.comments);
  out.header = head.str();

  const CmlAir air = cml_air(run);
  w.section("air");
  if (run.use_standard_air) {
    std::ostringstream c;
    c << "use_standard_air = 1: CML's standard air at " << run.temperature_C << " C, altitude " << num(air.altitude_m)
      << " m (mult.f90, setAlt) replaces the file's values (p0 = " << num(run.p0_Pa)
      << ", al = " << num(run.mean_free_path_m) << ", vis = " << num(run.viscosity_Pa_s) << ")";
    w.comment(c.str());
    for (const auto& [k, v] : {std::pair<const char*, double>{"pressure_Pa", air.pressure_Pa},
                               {"viscosity_Pa_s", air.viscosity_Pa_s},
                               {"mean_free_path_m", air.mean_free_path_m}})
      w.key(k, num(v), run.source, run.line("use_standard_air"), "use_standard_air");
  } else {
    w.real("pressure_Pa", air.pressure_Pa, run, "p0");
    w.real("viscosity_Pa_s", air.viscosity_Pa_s, run, "vis");
    w.real("mean_free_path_m", air.mean_free_path_m, run, "al");
  }
  if (run.do_humidity) warn.push_back(at("do_humidity") + "do_humidity = 1: humidity is not modelled by hdisim; ignored");

  w.section("slider");
  for (const auto& [k, v] : {std::pair<const char*, double>{"length_m", L}, {"width_m", W},
                             {"thickness_m", rail.thickness_m}})
    w.key(k, num(v), rail.source, 3, "L W T");
  w.key("abs", toml_quoted(abs_in_config), rail.source, 0, "the rail file");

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
                              " altitudes; only CML's first (the lowest, " + num(air.altitude_m) +
                              " m) is imported, in the standard air's pressure"
                        : std::string("CML Air ignores altitudes with use_standard_air = 0 (init.f90, CheckAlts); "
                                      "so does the import")));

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

  w.section("attitude");
  w.comment("CML's initial attitude");
  w.real("fh_m", run.hm_m, run, "hm");
  w.real("pitch_rad", run.pitch_rad, run, "pitch");
  w.real("roll_rad", run.roll_rad, run, "roll");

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
  w.key("model", toml_quoted(slip), run.source, run.line("imodel"), "imodel");
  if (run.accommodation != 1)
    warn.push_back(at("accommodation") + "accommodation coefficient " + num(run.accommodation) +
                   " is not imported: hdisim's slip models assume full accommodation");

  w.section("shear");
  w.comment("CML Air's air shear uses the ambient mean free path, mu U / (h + 2 lambda_a) (force.f90)");
  w.key("mean_free_path", toml_quoted("ambient"), run.source, 0, "CML Air's shear rule");

  w.section("suspension");
  w.key("model", toml_quoted("linear"), run.source, 0, "Load Parameters");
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
    w.key("model", toml_quoted("lennard_jones"), run.source, run.line(run.imf_from_icmodel ? "icmodel" : "use_imf"),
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
    w.key("model", toml_quoted(model), run.source, run.line("icmodel"), "icmodel");
    w.real("asperity_height_std_m", run.asperity_sigma_m, run, "stdasp");
    w.real("asperity_density_m2", run.asperity_density_m2, run, "dnsasp");
    w.real("asperity_radius_m", run.asperity_radius_m, run, "rdsasp");
    w.real("youngs_modulus_Pa", run.young_Pa, run, "eyoung");
    w.real("poisson_ratio", run.poisson, run, "pratio");
    if (ceb) w.real("yield_strength_Pa", run.yield_Pa, run, "yldstr");
    out.plugins["contact"] = model;
    w.section("friction");
    w.comment("CML frcoe: Coulomb friction on the asperity contact pressure");
    w.key("model", toml_quoted("coulomb"), run.source, run.line("frcoe"), "frcoe");
    w.real("friction_coefficient", run.friction, run, "frcoe");
    out.plugins["friction"] = "coulomb";
  }
  if (run.potential_V != 0)
    warn.push_back(at("elecpot") + "electrostatic potential elecpot = " + num(run.potential_V) +
                   " V is not imported (no electrostatic force in hdisim)");
  if (run.sensitivities) warn.push_back(run.source + ": CML sensitivity increments are not imported");
  for (const auto& n : run.unknown_parameters)
    warn.push_back(at(n) + "unknown additional parameter '" + n + "' (CML Air ignores it too)");

  if (!output_dir.empty()) {
    w.section("output");
    w.key("dir", toml_quoted(output_dir), run.source, 0, "");
  }
  out.toml = out.toml_without({});
  return out;
}

}  // namespace hdisim
