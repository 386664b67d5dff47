// The framework sections of a run config, gathered from the systems that declare
// them: [air] [slider] [disk] [attitude] (core), [grid] (geometry), [solver] [shear]
// (reynolds), [steady], [dynamics], [modes], [output] (io). Everything that loads a
// run config hands this to load_config (config/loader.hpp); config itself links none
// of those systems.
#pragma once

#include "hdisim/config/schema.hpp"

namespace hdisim {

const ConfigSchema& run_schema();

}  // namespace hdisim
