#include "app/reload_apply.hpp"

namespace rig::app {

ApplyResult offer_retunes(const ReloadPlan& plan, RigSetup& candidate,
                          std::span<control::ControllerHandoff> handoffs) {
  ApplyResult result;
  result.message = plan.report();
  if (plan.kind() != ChangeKind::gains) return result;
  if (handoffs.size() != plan.channels.size() || candidate.channels.size() != handoffs.size()) {
    result.message = "reload: the running loop has " + std::to_string(handoffs.size()) +
                     " channel slots, the plan " + std::to_string(plan.channels.size());
    return result;
  }
  // All or nothing: a half-applied retune would leave the file and the rig disagreeing.
  for (std::size_t i = 0; i < handoffs.size(); ++i) {
    if (plan.channels[i].kind == ChangeKind::gains && handoffs[i].pending()) {
      result.message = "reload: channel '" + plan.channels[i].channel +
                       "' is still taking over its previous retune; try again";
      return result;
    }
  }
  for (std::size_t i = 0; i < handoffs.size(); ++i) {
    if (plan.channels[i].kind != ChangeKind::gains) continue;
    if (!handoffs[i].offer(candidate.channels[i].controller)) {
      result.message = "reload: channel '" + plan.channels[i].channel +
                       "' has an uncollected retired controller; try again";
      return result;
    }
    ++result.offered;
  }
  result.ok = true;
  return result;
}

}  // namespace rig::app
