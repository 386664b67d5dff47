// Checkpoints of a dynamic run (OUTPUT/checkpoint.h5, HDF5): everything a resume
// needs to continue exactly as the uninterrupted run would, and optional snapshots of
// the pressure and spacing fields (OUTPUT/snapshots/). Layout: docs/file-formats.md.
#pragma once

#include <filesystem>
#include <vector>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/dynamics/dynamics_options.hpp"
#include "hdisim/dynamics/time_stepper.hpp"

namespace hdisim {

struct Checkpoint {
  StepperState state;
  Vec6 reference{};
  Attitude initial_attitude;
  bool started_from_steady = false;
  Attitude steady_attitude;
  long rows = 0;                      // history.csv rows the checkpoint covers
  FilmState film;                     // the accepted film and its memory
  std::vector<double> contact_state;  // the contact model's warm start
};

// Replaces the file atomically (a kill during the write leaves the previous one).
// The run's [dynamics] settings go with it (settings/dynamics), from their declarations.
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& cp, const SliderCase& c,
                      const DynamicsOptions& o);
// Throws std::runtime_error naming the file when it is missing, unreadable, or was
// written for another grid or time step (dt_s) than the case's.
Checkpoint read_checkpoint(const std::filesystem::path& file, const SliderCase& c, const DynamicsOptions& o);

// OUTPUT/snapshots/snapshot_<step>.h5: t_s, x_m, y_m and the pressure and spacing
// fields (ny x nx, row-major) of the accepted film, and the contact pressure
// (contact_Pa, with contact on) of the accepted step.
void write_snapshot(const std::filesystem::path& dir, long step, double t_s, const BearingSolution& film,
                    const SliderCase& c);
// OUTPUT/snapshots.xmf (XDMF 3, for ParaView): the snapshots in `dir` (every
// snapshot_<step>.h5 there, a resumed run's earlier ones too) as a temporal collection
// on the grid's mesh, written to dir/mesh.h5. Nothing when there are no snapshots.
void write_snapshot_xdmf(const std::filesystem::path& dir, const std::filesystem::path& xmf, const SliderCase& c);

}  // namespace hdisim
