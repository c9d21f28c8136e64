#include "control/symmetric_blf.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rig::control {

double SymmetricBound::at(double t_s) const noexcept {
  double kb = base + transient * std::exp(-transient_rate_per_s * t_s);
  for (const Ripple& r : ripples) kb -= r.amplitude * std::exp(std::sin(r.radps * t_s));
  return kb;
}

double SymmetricBound::floor() const noexcept {
  double f = base;
  for (const Ripple& r : ripples) f -= r.amplitude * (r.radps != 0.0 ? std::numbers::e : 1.0);
  return f;
}

double blf_term(double z, double kb, double& z_used) noexcept {
  const double limit = kBlfMaxRatio * kb;
  z_used = std::clamp(z, -limit, limit);
  return z_used / (kb * kb - z_used * z_used);
}

SymmetricBound read_symmetric_bound(config::Reader& r) {
  using config::Range;
  SymmetricBound b;
  b.base = r.number("base", Range::positive());
  b.transient = r.number("transient", Range::non_negative(), 0.0);
  b.transient_rate_per_s = r.number("transient_rate_per_s", Range::non_negative(), 0.0);
  if (r.has("ripples")) {
    auto list = r.list("ripples", 0, b.ripples.size());
    for (std::size_t i = 0; i < list.size() && i < b.ripples.size(); ++i) {
      b.ripples[i].amplitude = list[i].number("amplitude", Range::non_negative());
      b.ripples[i].radps = list[i].number("radps", Range::any());
      list[i].done();
    }
  }
  if (!(b.floor() > 0.0)) {
    r.error("base", "the bound reaches zero: base - e * sum(ripple amplitudes) must be > 0");
  }
  r.done();
  return b;
}

}  // namespace rig::control
