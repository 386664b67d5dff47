// Damped sinusoids in a uniformly sampled history: y_k = sum_i R_i exp(s_i k dt), by
// the matrix pencil method (Hua & Sarkar, IEEE Trans. Acoust. Speech Signal Process.
// 38 (1990) 814): the frequencies and the decay (or growth) rates of a free response,
// such as a run released from its steady state, to set against `hdisim modes`.
#pragma once

#include <complex>
#include <span>
#include <vector>

namespace hdisim::signal {

struct DampedMode {
  double f_Hz = 0;             // > 0
  double growth_rate_1_s = 0;  // Re s: negative decays
  double amplitude = 0;        // |2 R| (a real signal: the pair s, conj(s))
  double damping_ratio() const;
};

// The `order` exponentials (complex pairs count two, a constant one) that fit y best
// in the least-squares sense, then the oscillating ones (f > 0), largest amplitude
// first. Throws std::invalid_argument when y has fewer than 3 * order samples or a
// non-finite one.
std::vector<DampedMode> damped_modes(std::span<const double> y, double dt_s, int order);

}  // namespace hdisim::signal
