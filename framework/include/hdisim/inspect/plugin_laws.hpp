// One plugin's law on its own, outside any case (`hdisim inspect KIND MODEL`): the
// tables each kind prints, the contact probe's report and a disk profile's track.
// The CLI parses the options (cli/inspect_<kind>.cpp) and calls these.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "hdisim/adhesion_model.hpp"
#include "hdisim/core/disk_velocity.hpp"
#include "hdisim/disk_profile.hpp"
#include "hdisim/friction_law.hpp"
#include "hdisim/io/json.hpp"
#include "hdisim/loads/contact_probe.hpp"
#include "hdisim/slip_model.hpp"

namespace hdisim {

// D,Qp,Qbar as CSV for each inverse Knudsen number D (at the spacing of ambient
// pressure, h = 2 D lambda / sqrt(pi), lambda the default [air] mean free path).
// Throws std::invalid_argument where the law is not finite.
void print_slip_table(const SlipModel& slip, const std::string& model, const std::vector<double>& d,
                      std::ostream& out);

// h_m,p_Pa as CSV: the pressure at each spacing.
void print_adhesion_table(const AdhesionModel& adhesion, const std::vector<double>& h, std::ostream& out);

// p_Pa,vx_m_s,vy_m_s,tx_Pa,ty_Pa as CSV: every pressure with every sliding velocity
// (vx[k], vy[k]) at spacing h, in one field-wise call. Throws std::invalid_argument for
// a non-finite traction.
void print_friction_table(const FrictionLaw& law, const std::string& model, const std::vector<double>& p,
                          const std::vector<double>& vx, const std::vector<double>& vy, double h, std::ostream& out);

// The probe's result as one JSON object: model, surface, control ("load" or
// "approach"), force_N, approach_m, contact area, peak pressure, solver figures, grid,
// cell, and load_N under force control.
io::Json contact_probe_json(const std::string& model, const std::string& surface_file, const ContactSurface& surface,
                            const ContactProbe& r, std::optional<double> load_N);
// DIR/contact.json (`json` and the fields file), DIR/contact_fields.csv (p_Pa, gap_m
// after approach and deformation, deformation_m) and DIR/contact_pressure.png.
void write_contact_probe(const std::filesystem::path& dir, const std::string& model, const io::Json& json,
                         const ContactSurface& surface, const ContactProbe& r);

// `hdisim inspect contact`: the surface file pressed at a load (by_load) or by an
// approach `target`, the probe's JSON, and with `dir` its files too.
io::Json inspect_contact_probe(ContactModel& contact, const std::string& model, const std::string& surface_file,
                               bool by_load, double target, const std::optional<std::string>& dir);

// The track a disk profile puts under the slider centre, sampled every dt as a
// dynamic run would.
struct DiskTrack {
  double speed_m_s = 0;        // the disk's speed there: s = U t
  std::vector<double> t, s, z;  // s, m of track; z_m, height
};
// The samples of `duration_s` every `dt_s` (floor(duration / dt) + 1); throws
// std::invalid_argument for fewer than 16 or more than 1e8.
std::size_t track_samples(double duration_s, double dt_s);
DiskTrack sample_disk_track(DiskProfile& profile, const DiskMotion& motion, std::size_t samples, double dt_s);
// Its RMS, peak to valley, mean and dominant components.
void print_disk_track(const DiskTrack& track, const std::string& model, const DiskMotion& motion, double dt_s,
                      std::ostream& out);
// DIR/disk_track.csv (t_s, s_m, z_m), disk_track_spectra.csv and disk_track.png; prints what it wrote.
void write_disk_track(const std::filesystem::path& dir, const DiskTrack& track, const std::string& model, double dt_s,
                      std::ostream& out);

}  // namespace hdisim
