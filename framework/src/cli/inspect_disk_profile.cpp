// hdisim inspect disk_profile MODEL: the track a disk-profile plugin puts under the
// slider centre, sampled as a dynamic run would, with its RMS, dominant wavelengths
// and (with --output) CSVs and a plot in the layout of the seed paper's Fig. 5.
#include "hdisim/cli/inspect.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/inspect/plugin_laws.hpp"
#include "hdisim/inspect/plugin_list.hpp"

namespace hdisim::cli {

namespace {

double one_number(const ParsedArgs& args, const std::string& name, const std::string& fallback) {
  const auto v = number_list(args, name, fallback);
  if (v.size() != 1) throw UsageError("hdisim inspect: --" + name + " takes one number, got " + std::to_string(v.size()));
  return v[0];
}

int run(const ParsedArgs& args, std::ostream& out) {
  const std::string& model = args.positional(1);
  const double duration = one_number(args, "duration", "1e-3"), dt = one_number(args, "dt", "1e-7");
  const std::size_t samples = track_samples(duration, dt);
  PluginRegistry registry = make_registry(args);
  const RunConfig config = plugin_config(kind::disk_profile, model, args.values("set"), registry);
  const DiskMotion motion = disk_motion_from(config.section("disk"));
  auto profile = registry.create<DiskProfile>(kind::disk_profile, model, config.plugin(kind::disk_profile)->params);
  const DiskTrack track = sample_disk_track(*profile, motion, samples, dt);
  print_disk_track(track, model, motion, dt, out);
  if (const auto dir = args.value("output")) write_disk_track(*dir, track, model, dt, out);
  return kExitOk;
}

}  // namespace

InspectKind inspect_disk_profile() {
  return {"disk_profile",
          "prints the RMS, peak to valley and dominant wavelengths of the track under the slider centre over "
          "--duration, sampled every --dt as a dynamic run would; [disk] keys through --set disk.rpm=...; "
          "--output DIR writes disk_track.csv (t_s, s_m, z_m), disk_track_spectra.csv and disk_track.png.",
          {{"duration", 0, "S", "disk_profile: seconds of track to sample (default 1e-3)"},
           {"dt", 0, "S", "disk_profile: sampling interval (default 1e-7, CML's time step)"},
           {"output", 'o', "DIR", "disk_profile: write the track, its spectrum and a plot into DIR"}},
          run};
}

}  // namespace hdisim::cli
