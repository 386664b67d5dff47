// Where a model's evaluation left the range it is meant for (docs/reliability.md,
// "Models out of their range"). A model reports each quantity past one of its bounds
// once per evaluation, at its worst value: past the range it is accurate in it is a
// warning; past the bound it is valid for (`invalid`), the answer has no meaning and a
// dynamic run stops there.
#pragma once

#include <string>

namespace hdisim {

struct OutOfRange {
  std::string quantity;   // what, as a user reads it: "elastic contact pressure"
  std::string unit;       // SI unit of value and bound: "Pa", "m", "1"
  double value = 0;       // the worst value of the evaluation
  double bound = 0;       // the bound it passed
  std::string bound_is;   // what the bound is, naming the parameters that set it:
                          // "5 x the hardness (max_pressure_over_hardness x hardness_Pa)"
  double x_m = 0, y_m = 0;  // where the worst value is (slider frame)
  bool invalid = false;   // past the model's validity, not only its accuracy
};

}  // namespace hdisim
