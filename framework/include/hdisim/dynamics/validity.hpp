// The run's physical validity at a state (docs/reliability.md, "A run stops where its
// physics does"): without a contact model a spacing <= 0 anywhere on the ABS has no
// meaning (the Reynolds equation needs a film); with one, an interference past the
// model's declared validity bound has none either. The run driver stops there, as at
// a divergence, with a message naming the time, the place and the cause.
#pragma once

#include <string>
#include <vector>

#include "hdisim/assembly/model_range.hpp"
#include "hdisim/dynamics/dynamics_options.hpp"
#include "hdisim/dynamics/slider_forces.hpp"

namespace hdisim {

// InvalidState: assembly/model_range.hpp.
// `notes`: the state's range notes (range_notes); `started_from_steady` says what the
// start offsets are relative to.
InvalidState invalid_state(const SliderCase& c, const DynamicsOptions& o, const ForceRecord& r, double t_s,
                           const std::vector<RangeNote>& notes, bool started_from_steady);

// A step that failed (cut to its smallest sub-step): is the state it was stepping
// into past the models' validity? The slider at the step's start (`r`, the last
// accepted record) over the disk at the step's end, t_s + dt_s: a disk profile that
// rises into the slider within a step makes the air bearing's solve fail before the
// run could see the state. Empty message: no such state, the failure is a divergence.
InvalidState invalid_after_failed_step(SliderCase& c, const DynamicsOptions& o, const ForceRecord& r, double t_s,
                                       bool started_from_steady);

}  // namespace hdisim
