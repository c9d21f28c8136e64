#include "sim/hpu.hpp"

#include <cmath>

namespace rig::sim {

Hpu::Hpu(const HpuParams& params, double nominal_Pa, double return_Pa) noexcept
    : tau_(params.time_constant_s),
      low_Pa_(std::isnan(params.low_Pa) ? 0.2 * nominal_Pa : params.low_Pa),
      nominal_Pa_(nominal_Pa),
      return_Pa_(return_Pa),
      supply_Pa_(return_Pa) {}

double Hpu::target_Pa(Hydraulics command) const noexcept {
  switch (command) {
    case Hydraulics::high:
      return nominal_Pa_;
    case Hydraulics::low:
      return low_Pa_;
    default:
      return return_Pa_;
  }
}

double Hpu::advance(double dt_s, double target_Pa) noexcept {
  if (!(dt_s > 0.0)) return supply_Pa_;
  const double start = supply_Pa_ - target_Pa;
  const double ratio = dt_s / tau_;
  // expm1 keeps (1 - e^{-r}) / r accurate for the small r of a 1 ms cycle against tau.
  const double decay = -std::expm1(-ratio);
  supply_Pa_ = target_Pa + start * (1.0 - decay);
  return target_Pa + start * decay / ratio;
}

HpuParams read_hpu(config::Reader& r) {
  HpuParams p;
  if (r.has("low_Pa")) p.low_Pa = r.number("low_Pa", config::Range::positive());
  p.time_constant_s = r.number("time_constant_s", config::Range::closed(1.0e-4, 100.0), 0.05);
  r.done();
  return p;
}

}  // namespace rig::sim
