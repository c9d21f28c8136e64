#pragma once
// Carries out the live part of a reload plan: hands each retuned channel's new controller (built
// by load_rig of the edited file, off the RT thread) to that channel's ControllerHandoff. The RT
// loop swaps it in at the top of its next cycle (ControllerHandoff::take with the channel's last
// command); the caller later collect()s the retired controllers off the RT thread. Non-RT.

#include <span>
#include <string>

#include "app/reload_plan.hpp"
#include "control/controller_handoff.hpp"

namespace rig::app {

struct ApplyResult {
  bool ok = false;      // every retuned channel's controller was handed over
  std::string message;  // the plan's report, or why nothing was handed over
  std::size_t offered = 0;
};

// Refuses (offers nothing) unless plan.kind() == gains, `handoffs` has one slot per channel and
// no slot of a retuned channel still has a swap in flight. Moves the offered controllers out of
// `candidate`.
ApplyResult offer_retunes(const ReloadPlan& plan, RigSetup& candidate,
                          std::span<control::ControllerHandoff> handoffs);

}  // namespace rig::app
