#include "hdisim/core/dofs.hpp"

#include <sstream>
#include <stdexcept>

#include "hdisim/text.hpp"

namespace hdisim {

const std::array<const char*, 6> kDofNames = {"z", "pitch", "roll", "x", "y", "yaw"};

std::array<bool, 6> parse_dofs(const std::string& text) {
  std::array<bool, 6> m{};
  std::stringstream ss(text);
  std::string item;
  bool any = false;
  while (std::getline(ss, item, ',')) {
    const std::string name = text::trim(item, " \t");
    bool found = false;
    for (int k = 0; k < 6; ++k)
      if (name == kDofNames[std::size_t(k)]) {
        m[std::size_t(k)] = found = any = true;
      }
    if (!found)
      throw std::invalid_argument("[modes] dofs: unknown degree of freedom '" + name +
                                  "'; valid: z, pitch, roll, x, y, yaw (comma-separated)");
  }
  if (!any) throw std::invalid_argument("[modes] dofs: name at least one of z, pitch, roll, x, y, yaw");
  return m;
}

std::string dofs_text(const std::array<bool, 6>& dofs) {
  std::string text;
  for (std::size_t k = 0; k < 6; ++k)
    if (dofs[k]) text += (text.empty() ? "" : ",") + std::string(kDofNames[k]);
  return text;
}

}  // namespace hdisim
