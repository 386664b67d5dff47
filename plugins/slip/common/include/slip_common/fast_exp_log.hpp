// exp and log for the Fukui-Kaneko table's hot path, inline and branch-free: libm's
// are calls that the compiler cannot interleave with the table lookup, and they were a
// quarter of a dynamic run's time at 257^2 (perf, docs/performance.md). Accuracy: a
// few ulp over the table's range (tests/slip/fast_exp_log_test.cpp), far inside the
// table's own 3e-9.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>

namespace hdisim::slip {

// e^x for |x| <= 708 (clamped beyond): x = k ln 2 + r with |r| <= ln 2 / 2, e^r by its
// Taylor series to r^13 (truncation below 2e-17 relative), 2^k from the exponent bits.
inline double fast_exp(double x) noexcept {
  constexpr double kMagic = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  constexpr double kInvLn2 = 1.4426950408889634;
  constexpr double kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
  x = std::min(std::max(x, -708.0), 708.0);  // (std::clamp's references stop the vectoriser)
  const double t = x * kInvLn2 + kMagic;
  const double kd = t - kMagic;
  const double r = (x - kd * kLn2Hi) - kd * kLn2Lo;
  const double p =
      1.0 + r * (1.0 + r * (1.0 / 2 + r * (1.0 / 6 + r * (1.0 / 24 + r * (1.0 / 120 + r * (1.0 / 720 +
      r * (1.0 / 5040 + r * (1.0 / 40320 + r * (1.0 / 362880 + r * (1.0 / 3628800 + r * (1.0 / 39916800 +
      r * (1.0 / 479001600 + r * (1.0 / 6227020800.0)))))))))))));
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(t);
  return p * std::bit_cast<double>((bits << 52) + (std::uint64_t(1023) << 52));
}

// ln x for positive normal x: x = m 2^e with m in [sqrt(1/2), sqrt(2)), ln m = 2 atanh f
// with f = (m - 1)/(m + 1), |f| <= 0.172, by its series to f^21 (truncation below 1e-17).
inline double fast_log(double x) noexcept {
  constexpr double kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
  constexpr std::uint64_t kMantissa = (std::uint64_t(1) << 52) - 1;
  constexpr std::uint64_t kOne = std::uint64_t(1023) << 52;
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  constexpr double kMagic = 4503599627370496.0;  // 2^52: its low bits hold an integer exactly
  const double m1 = std::bit_cast<double>((bits & kMantissa) | kOne);  // [1, 2)
  const double e1 = std::bit_cast<double>((bits >> 52) | std::bit_cast<std::uint64_t>(kMagic)) - (kMagic + 1023.0);
  const bool high = m1 > 1.4142135623730951;
  const double m = high ? 0.5 * m1 : m1, e = high ? e1 + 1.0 : e1;
  const double f = (m - 1.0) / (m + 1.0), s = f * f;
  const double series =
      s * (1.0 / 3 + s * (1.0 / 5 + s * (1.0 / 7 + s * (1.0 / 9 + s * (1.0 / 11 + s * (1.0 / 13 +
      s * (1.0 / 15 + s * (1.0 / 17 + s * (1.0 / 19 + s * (1.0 / 21))))))))));
  // 2f + 2f s (...) with the leading term kept separate: ln m to a few ulp.
  return e * kLn2Hi + (2.0 * f + (2.0 * f * series + e * kLn2Lo));
}

}  // namespace hdisim::slip
