#pragma once
// Commands for the rig PC's hardware, outside the loop:
//   rigd safe-outputs --config FILE   drive every output to its safe value and exit (the
//                                     systemd unit's ExecStopPost: a D/A holds its last value
//                                     when the process dies)
//   rigd hwcheck --config FILE [--loopback OUT=IN] [--points N] [--samples N] [--tolerance-mV X]
//                                     commissioning: boards, subdevices, ranges, calibration,
//                                     every configured channel raw and scaled, an AO -> AI
//                                     loopback test with gain and offset errors

#include <string>
#include <vector>

namespace rig::app {

int safe_outputs_command(const std::vector<std::string>& args);
int hwcheck_command(const std::vector<std::string>& args);

}  // namespace rig::app
