#include "hdisim/dynamics/checkpoint.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "hdisim/io/hdf5_file.hpp"
#include "hdisim/io/xdmf.hpp"

namespace hdisim {

namespace {

// 2: state/iteration_stiffness, the predictor; 3: state/force (generalized-alpha),
// film/previous_ph_Pa_m (BDF2); 4: the [dynamics] settings in settings/dynamics.
constexpr std::int64_t kFormatVersion = 4;
constexpr const char* kSettings = "settings/dynamics";

std::vector<double> vec(const Vec6& v) { return {v.begin(), v.end()}; }

Vec6 vec6(const std::vector<double>& v, const std::filesystem::path& file, const char* name) {
  if (v.size() != 6) throw std::runtime_error(file.string() + ": error: dataset " + name + " has " +
                                              std::to_string(v.size()) + " values, expected 6");
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

std::vector<double> attitude(const Attitude& a) { return {a.fh_m, a.pitch_rad, a.roll_rad}; }

Attitude attitude(const std::vector<double>& v, const std::filesystem::path& file, const char* name) {
  if (v.size() != 3) throw std::runtime_error(file.string() + ": error: dataset " + name + " has " +
                                              std::to_string(v.size()) + " values, expected 3");
  return {v[0], v[1], v[2]};
}

// Every [dynamics] key as an attribute, from its declaration (DynamicsOptions::table()).
void write_settings(io::Hdf5Writer& w, const DynamicsOptions& o) {
  w.group(kSettings);
  for (const auto& [key, value] : DynamicsOptions::table().values(o)) {
    if (const auto* d = std::get_if<double>(&value)) w.attribute(kSettings, key, *d);
    else if (const auto* i = std::get_if<std::int64_t>(&value)) w.attribute(kSettings, key, *i);
    else if (const auto* b = std::get_if<bool>(&value)) w.attribute(kSettings, key, std::int64_t(*b));
    else if (const auto* t = std::get_if<std::string>(&value)) w.attribute(kSettings, key, *t);
  }
}

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& cp, const SliderCase& c,
                      const DynamicsOptions& o) {
  const StepperState& s = cp.state;
  io::Hdf5Writer w(file);
  w.attribute("/", "format_version", kFormatVersion);
  w.attribute("/", "nx", std::int64_t(c.grid().nx()));
  w.attribute("/", "ny", std::int64_t(c.grid().ny()));
  write_settings(w, o);
  w.attribute("/", "t_s", s.t_s);
  w.attribute("/", "step", std::int64_t(s.step));
  w.attribute("/", "history_rows", std::int64_t(cp.rows));
  w.attribute("/", "started_from_steady", std::int64_t(cp.started_from_steady));
  w.write("grid/x_m", c.grid().x_m, "m");
  w.write("grid/y_m", c.grid().y_m, "m");
  // State in SixDof order: z (m), pitch, roll (rad), x, y (m), yaw (rad).
  w.write("state/q", vec(s.q), "m, rad, rad, m, m, rad");
  w.write("state/v", vec(s.v), "m/s, rad/s, rad/s, m/s, m/s, rad/s");
  w.write("state/a", vec(s.a), "m/s^2, rad/s^2, rad/s^2, m/s^2, m/s^2, rad/s^2");
  w.write("state/a_previous", vec(s.a_previous), "m/s^2, rad/s^2, rad/s^2, m/s^2, m/s^2, rad/s^2");
  w.write("state/reference", vec(cp.reference), "m, rad, rad, m, m, rad");
  w.write("state/force", vec(s.force), "N, N m, N m, N, N, N m");
  w.write("state/iteration_matrix", std::vector<double>(s.iteration_matrix.begin(), s.iteration_matrix.end()), 6, 6);
  w.write("state/iteration_stiffness", std::vector<double>(s.iteration_stiffness.begin(), s.iteration_stiffness.end()),
          6, 6);
  w.write("start/initial_attitude", attitude(cp.initial_attitude), "m, rad, rad");
  w.write("start/steady_attitude", attitude(cp.steady_attitude), "m, rad, rad");
  w.attribute("state", "extrapolate", std::int64_t(s.extrapolate));
  w.attribute("state", "cut_level", std::int64_t(s.cut_level));
  w.attribute("state", "easy_steps", std::int64_t(s.easy_steps));
  w.attribute("state", "steps_cut", std::int64_t(s.steps_cut));
  w.attribute("state", "steps_refined", std::int64_t(s.steps_refined));
  w.attribute("state", "substeps", std::int64_t(s.substeps));
  w.attribute("state", "coupling_iterations", std::int64_t(s.coupling_iterations));
  w.attribute("state", "reynolds_iterations", std::int64_t(s.reynolds_iterations));
  w.attribute("state", "iteration_h_s", s.iteration_h_s);
  w.attribute("state", "refresh", std::int64_t(s.refresh));
  const std::size_t nx = c.grid().nx(), ny = c.grid().ny();
  w.write("film/p_Pa", cp.film.pressure_Pa, ny, nx, "Pa");
  w.write("film/ph_Pa_m", cp.film.ph_Pa_m, ny, nx, "Pa m");
  // BDF2's second point: p h one step back, and that step (0: none, the film at rest).
  w.write("film/previous_ph_Pa_m", cp.film.has_previous ? cp.film.previous_ph_Pa_m : cp.film.ph_Pa_m, ny, nx, "Pa m");
  w.attribute("film", "previous_dt_s", cp.film.has_previous ? cp.film.dt_s : 0.0);
  w.write("contact/state", cp.contact_state);
  w.commit();
}

Checkpoint read_checkpoint(const std::filesystem::path& file, const SliderCase& c, const DynamicsOptions& o) {
  const double dt_s = o.dt_s;
  if (!std::filesystem::exists(file))
    throw std::runtime_error(file.string() + ": error: no checkpoint to resume from (run without --resume first)");
  io::Hdf5Reader r(file);
  const std::int64_t version = r.integer_attribute("/", "format_version");
  if (version != kFormatVersion)
    throw std::runtime_error(file.string() + ": error: checkpoint format " + std::to_string(version) +
                             ", this hdisim reads format " + std::to_string(kFormatVersion));
  const std::int64_t nx = r.integer_attribute("/", "nx"), ny = r.integer_attribute("/", "ny");
  if (nx != std::int64_t(c.grid().nx()) || ny != std::int64_t(c.grid().ny()))
    throw std::runtime_error(file.string() + ": error: the checkpoint is for a " + std::to_string(nx) + " x " +
                             std::to_string(ny) + " grid, the config builds " + std::to_string(c.grid().nx()) +
                             " x " + std::to_string(c.grid().ny()) + "; resume with the config of the run");
  if (r.read("grid/x_m") != c.grid().x_m || r.read("grid/y_m") != c.grid().y_m)
    throw std::runtime_error(file.string() + ": error: the checkpoint's grid differs from the config's "
                             "(another slider, [grid] or geometry); resume with the config of the run");
  const double cp_dt = r.real_attribute(kSettings, "dt_s");
  if (cp_dt != dt_s) {
    char buf[200];
    std::snprintf(buf, sizeof buf, ": error: the checkpoint was written with [dynamics] dt_s = %.6g s, the config "
                                   "has %.6g s; resume with the same step", cp_dt, dt_s);
    throw std::runtime_error(file.string() + buf);
  }
  Checkpoint cp;
  StepperState& s = cp.state;
  s.t_s = r.real_attribute("/", "t_s");
  s.step = long(r.integer_attribute("/", "step"));
  cp.rows = long(r.integer_attribute("/", "history_rows"));
  cp.started_from_steady = r.integer_attribute("/", "started_from_steady") != 0;
  s.q = vec6(r.read("state/q"), file, "state/q");
  s.v = vec6(r.read("state/v"), file, "state/v");
  s.a = vec6(r.read("state/a"), file, "state/a");
  s.a_previous = vec6(r.read("state/a_previous"), file, "state/a_previous");
  cp.reference = vec6(r.read("state/reference"), file, "state/reference");
  s.force = vec6(r.read("state/force"), file, "state/force");
  const io::Matrix m = r.read_matrix("state/iteration_matrix");
  if (m.rows != 6 || m.cols != 6) throw std::runtime_error(file.string() + ": error: state/iteration_matrix is not 6 x 6");
  std::copy(m.values.begin(), m.values.end(), s.iteration_matrix.begin());
  const io::Matrix k = r.read_matrix("state/iteration_stiffness");
  if (k.rows != 6 || k.cols != 6)
    throw std::runtime_error(file.string() + ": error: state/iteration_stiffness is not 6 x 6");
  std::copy(k.values.begin(), k.values.end(), s.iteration_stiffness.begin());
  cp.initial_attitude = attitude(r.read("start/initial_attitude"), file, "start/initial_attitude");
  cp.steady_attitude = attitude(r.read("start/steady_attitude"), file, "start/steady_attitude");
  s.extrapolate = r.integer_attribute("state", "extrapolate") != 0;
  s.cut_level = int(r.integer_attribute("state", "cut_level"));
  s.easy_steps = int(r.integer_attribute("state", "easy_steps"));
  s.steps_cut = long(r.integer_attribute("state", "steps_cut"));
  s.steps_refined = long(r.integer_attribute("state", "steps_refined"));
  s.substeps = long(r.integer_attribute("state", "substeps"));
  s.coupling_iterations = long(r.integer_attribute("state", "coupling_iterations"));
  s.reynolds_iterations = long(r.integer_attribute("state", "reynolds_iterations"));
  s.iteration_h_s = r.real_attribute("state", "iteration_h_s");
  s.refresh = r.integer_attribute("state", "refresh") != 0;
  cp.film.pressure_Pa = r.read_matrix("film/p_Pa").values;
  cp.film.ph_Pa_m = r.read_matrix("film/ph_Pa_m").values;
  cp.film.dt_s = r.real_attribute("film", "previous_dt_s");
  cp.film.has_previous = cp.film.dt_s > 0;
  if (cp.film.has_previous) cp.film.previous_ph_Pa_m = r.read_matrix("film/previous_ph_Pa_m").values;
  cp.contact_state = r.read("contact/state");
  return cp;
}

void write_snapshot(const std::filesystem::path& dir, long step, double t_s, const BearingSolution& film,
                    const SliderCase& c) {
  std::filesystem::create_directories(dir);
  char name[64];
  std::snprintf(name, sizeof name, "snapshot_%09ld.h5", step);
  io::Hdf5Writer w(dir / name);
  w.attribute("/", "t_s", t_s);
  w.attribute("/", "step", std::int64_t(step));
  w.write("x_m", c.grid().x_m, "m");
  w.write("y_m", c.grid().y_m, "m");
  const std::size_t nx = c.grid().nx(), ny = c.grid().ny();
  w.write("p_Pa", film.pressure_Pa, ny, nx, "Pa");
  w.write("h_m", film.spacing_m, ny, nx, "m");
  if (c.contact) w.write("contact_Pa", c.surface->fields().contact_Pa, ny, nx, "Pa");
  w.commit();
}

void write_snapshot_xdmf(const std::filesystem::path& dir, const std::filesystem::path& xmf, const SliderCase& c) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("snapshot_", 0) == 0 && e.path().extension() == ".h5") files.push_back(e.path());
  }
  if (files.empty()) return;
  std::sort(files.begin(), files.end());  // zero-padded steps: in time order
  std::vector<io::XdmfStep> steps;
  const std::string folder = dir.filename().string();
  for (const auto& f : files) {
    io::Hdf5Reader r(f);
    io::XdmfStep s;
    s.t_s = r.real_attribute("/", "t_s");
    s.file = folder + "/" + f.filename().string();
    for (const char* name : {"p_Pa", "h_m", "contact_Pa"})
      if (r.exists(name)) s.fields.push_back(name);
    steps.push_back(std::move(s));
  }
  io::Hdf5Writer mesh(dir / "mesh.h5");
  io::write_grid_mesh(mesh, c.grid());
  mesh.commit();
  io::write_xdmf(xmf, c.grid(), folder + "/mesh.h5", steps, true);
}

}  // namespace hdisim
