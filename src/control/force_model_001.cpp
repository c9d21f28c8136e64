#include "control/force_model_001.hpp"

#include <vector>

namespace rig::control {

Theta read_theta(config::Reader& r, std::string_view key, config::Range range,
                 const Theta& fallback) {
  const std::vector<double> v = r.numbers(
      key, range, 4, 4, std::vector<double>{fallback(0), fallback(1), fallback(2), fallback(3)});
  if (v.size() != 4) return fallback;
  return {v[0], v[1], v[2], v[3]};
}

}  // namespace rig::control
