#include "app/telemetry_header.hpp"

#include <chrono>

#include "telemetry/header.hpp"

namespace rig::app {

std::vector<std::string> telemetry_header(const RigSetup& setup,
                                          const telemetry::Columns& columns) {
  telemetry::HeaderInfo info;
  info.config = setup.source;
  info.config_sha256 = setup.config_hash;
  info.rig = setup.description;
  info.backend = std::string(setup.backend->name());
  info.start = std::chrono::system_clock::now();
  info.period_s = setup.loop.period_s;
  info.decimation = setup.telemetry.decimation;
  info.formats = {"csv"};
  if (setup.telemetry.mat) info.formats.emplace_back("mat");
  for (const auto& c : setup.channels) {
    info.channels.push_back(
        {c.name, c.controlled == ControlledVariable::force ? "force" : "position",
         c.actuator == Actuator::valve ? "valve" : "drive", std::string(c.controller->type())});
  }
  return telemetry::header_lines(info, columns);
}

}  // namespace rig::app
