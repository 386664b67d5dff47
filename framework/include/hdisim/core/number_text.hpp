// A message's figures: printf formatting of up to four doubles into a string, for the
// checks and reports that quote the numbers behind a refusal.
#pragma once

#include <cstdio>
#include <string>

namespace hdisim {

inline std::string format_numbers(const char* format, double a, double b = 0, double c = 0, double d = 0) {
  char buf[400];
  std::snprintf(buf, sizeof buf, format, a, b, c, d);
  return buf;
}

}  // namespace hdisim
