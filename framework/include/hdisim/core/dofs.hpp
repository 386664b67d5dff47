// The slider's six degrees of freedom by name, in SixDof order (z, pitch, roll out of
// plane; x, y, yaw in plane): how [modes] dofs writes a subset of them.
#pragma once

#include <array>
#include <string>

namespace hdisim {

extern const std::array<const char*, 6> kDofNames;  // z, pitch, roll, x, y, yaw

// "z,pitch,roll" -> mask; throws std::invalid_argument naming the unknown entry.
std::array<bool, 6> parse_dofs(const std::string& text);
// The mask as the config writes it: "z,pitch,roll" (kDofNames' order).
std::string dofs_text(const std::array<bool, 6>& dofs);

}  // namespace hdisim
