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

// The run file's sections, read one after another into `run` as CML's READRUN does.
struct RunReader {
  const std::vector<TextLine> lines;
  const std::string& source_name;
  std::vector<Section> sections;
  CmlRun run;

  RunReader(std::string_view text, const std::string& source)
      : lines(geometry_detail::split_lines(text)), source_name(source) {
    for (std::size_t k = 0; k < lines.size(); ++k)
      if (is_header(lines[k])) {
        if (!sections.empty()) sections.back().end = k;
        sections.push_back({header_name(lines[k]), lines[k].number, k + 1, lines.size()});
      }
    run.source = source_name;
  }
  const Section* find(const std::string& key) const {
    for (const auto& s : sections)
      if (s.name.find(key) != std::string::npos) return &s;
    return nullptr;
  }
  const Section& need(const std::string& key, const std::string& title) const {
    const Section* s = find(key);
    if (!s)
      throw GeometryError(source_name, 0, title,
                          "missing section '***" + title + "***': is this a CML Air run file (Run.dat)?");
    return *s;
  }
  Records records(const Section& s) const { return Records(lines, s.begin, s.end, source_name); }
  void mark(const Records& in, std::initializer_list<const char*> fields) {
    for (const char* f : fields) run.lines[f] = in.last_line();
  }

  // Solution Control (optional): istiff isolv ioldg iadpt isave.
  void solution_control() {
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
  }

  // Initial Attitude: hm pitch roll.
  void attitude() {
    Records in = records(need("attitude", "Initial Attitude"));
    label(in, "Initial Attitude");
    const auto v = in.numbers(3, "Initial Attitude (hm pitch roll)");
    mark(in, {"hm", "pitch", "roll"});
    run.hm_m = v[0];
    run.pitch_rad = v[1];
    run.roll_rad = v[2];
  }

  // Runs: the counts, then the radii, skews, rpms and altitudes.
  void runs() {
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

  // Air Parameters: p0 al vis.
  void air() {
    Records in = records(need("air", "Air Parameters"));
    label(in, "Air Parameters");
    const auto v = in.numbers(3, "Air Parameters (p0 al vis)");
    mark(in, {"p0", "al", "vis"});
    run.p0_Pa = v[0];
    run.mean_free_path_m = v[1];
    run.viscosity_Pa_s = v[2];
  }

  // Load Parameters, with or without the suspension's stiffnesses.
  void load() {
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

  // Grid Control: node counts and grid sections (the sections are read and dropped).
  void grid_control() {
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

  // Adaptive Grid (optional).
  void adaptive_grid() {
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
  }

  // Mesh Refinement in X and Y Direction (optional): the regions.
  void refinements() {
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
  }

  // Reynolds Equation: scheme, slip model and its coefficients, as many as the label names.
  void reynolds() {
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

  // Partial Contact (optional), in the layouts of CML Air's versions.
  void partial_contact() {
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
  }

  // The SBL block's presence, and Sensitivities (optional): only whether any is non-zero.
  void sensitivities() {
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
  }

  // Additional Parameters (optional).
  void additional_parameters() {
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
  }

  // Comments (optional).
  void comments() {
    if (const Section* s = find("comments")) {
      for (std::size_t k = s->begin; k < s->end; ++k) {
        const std::string t = trim(lines[k].text);
        if (!t.empty()) run.comments += (run.comments.empty() ? "" : "\n") + t;
      }
    }
  }
};

}  // namespace

int CmlRun::line(const std::string& field) const {
  const auto it = lines.find(field);
  return it == lines.end() ? 0 : it->second;
}

CmlRun parse_cml_run(std::string_view text, const std::string& source_name) {
  RunReader r(text, source_name);
  r.solution_control();
  r.attitude();
  r.runs();
  r.air();
  r.load();
  r.grid_control();
  r.adaptive_grid();
  r.refinements();
  r.reynolds();
  r.partial_contact();
  r.sensitivities();
  r.additional_parameters();
  r.comments();
  return std::move(r.run);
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

}  // namespace hdisim
