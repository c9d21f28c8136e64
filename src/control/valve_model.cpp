#include "control/valve_model.hpp"

#include <algorithm>
#include <cmath>

namespace rig::control {

namespace {
// Half the metering drop for flow in `direction` (+1: P -> A, B -> T); never negative.
double half_drop(const ValveModel& v, double direction, double load_Pa) noexcept {
  const double dp = v.supply_Pa - v.return_Pa - (direction >= 0.0 ? load_Pa : -load_Pa);
  return std::max(0.0, 0.5 * dp);
}
}  // namespace

double ValveModel::flow_gain(double direction, double load_Pa) const noexcept {
  return kv * std::sqrt(half_drop(*this, direction, load_Pa));
}

double ValveModel::load_flow(double u_V, double load_Pa) const noexcept {
  return u_V * flow_gain(u_V, load_Pa);
}

double ValveModel::command_for_load_flow(double q_m3ps, double load_Pa,
                                         double limit_V) const noexcept {
  const double gain = flow_gain(q_m3ps, load_Pa);
  const double largest = q_m3ps >= 0.0 ? limit_V : -limit_V;
  if (!(gain > 0.0)) return q_m3ps == 0.0 ? 0.0 : largest;
  return std::clamp(q_m3ps / gain, -limit_V, limit_V);
}

ValveModel read_valve_model(config::Reader& r) {
  using config::Range;
  ValveModel v;
  v.rated_V = r.number("rated_V", Range::positive(), 10.0);
  const double rated_flow = r.number("rated_flow_L_per_min", Range::positive()) / 60000.0;
  const double rated_drop = r.number("rated_drop_Pa", Range::positive());
  v.supply_Pa = r.number("supply_Pa", Range::positive());
  v.return_Pa = r.number("return_Pa", Range::non_negative(), 1.0e5);
  if (v.return_Pa >= v.supply_Pa) r.error("return_Pa", "must be below supply_Pa");
  v.kv = rated_flow / (v.rated_V * std::sqrt(0.5 * rated_drop));
  r.done();
  return v;
}

}  // namespace rig::control
