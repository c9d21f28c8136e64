#include "telemetry/header.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <ctime>
#include <sstream>
#include <utility>

namespace rig::telemetry {
namespace {

// Longest suffix first where one ends another (_mps2 before _mps... and _mps before _s).
constexpr std::array<std::pair<std::string_view, std::string_view>, 13> kSuffixUnits{{
    {"_m3ps", "m^3/s"},
    {"_mps2", "m/s^2"},
    {"_radps", "rad/s"},
    {"_mps", "m/s"},
    {"_Pa", "Pa"},
    {"_Ns", "N*s"},
    {"_us", "us"},
    {"_N", "N"},
    {"_m", "m"},
    {"_V", "V"},
    {"_s", "s"},
    {"_A", "A"},
    {"_rad", "rad"},
}};

// The fixed columns that count or code rather than measure.
constexpr std::array<std::string_view, 4> kDimensionless{"cycle", "state", "fault", "invalid_mask"};

}  // namespace

const char* rigd_version() noexcept {
  return RIG_VERSION;
}

std::string utc_iso8601(std::chrono::system_clock::time_point t) {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch());
  const std::time_t secs = static_cast<std::time_t>(ms.count() / 1000);
  std::tm tm{};
  gmtime_r(&secs, &tm);
  std::array<char, 32> buf{};
  const std::size_t n = std::strftime(buf.data(), buf.size(), "%Y-%m-%dT%H:%M:%S", &tm);
  std::string out(buf.data(), n);
  const auto milli = static_cast<int>(ms.count() % 1000);
  out += '.';
  out += static_cast<char>('0' + milli / 100);
  out += static_cast<char>('0' + milli / 10 % 10);
  out += static_cast<char>('0' + milli % 10);
  out += 'Z';
  return out;
}

std::string column_unit(std::string_view column) {
  const auto dot = column.rfind('.');
  const std::string_view field = dot == std::string_view::npos ? column : column.substr(dot + 1);
  for (const auto d : kDimensionless) {
    if (field == d) return "1";
  }
  if (field == "t_s") return "s";
  for (const auto& [suffix, unit] : kSuffixUnits) {
    if (field.size() > suffix.size() && field.ends_with(suffix)) return std::string(unit);
  }
  return "";
}

std::vector<std::string> header_lines(const HeaderInfo& info, const Columns& columns) {
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "rigd" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "version" << YAML::Value << rigd_version();
  y << YAML::Key << "config" << YAML::Value << info.config;
  y << YAML::Key << "config_sha256" << YAML::Value << info.config_sha256;
  y << YAML::Key << "rig" << YAML::Value << info.rig;
  y << YAML::Key << "backend" << YAML::Value << info.backend;
  y << YAML::Key << "start_utc" << YAML::Value << utc_iso8601(info.start);
  y << YAML::Key << "period_s" << YAML::Value << info.period_s;
  y << YAML::Key << "decimation" << YAML::Value << info.decimation;
  y << YAML::Key << "formats" << YAML::Value << YAML::Flow << info.formats;
  y << YAML::Key << "channels" << YAML::Value << YAML::BeginSeq;
  for (const auto& c : info.channels) {
    y << YAML::Flow << YAML::BeginMap;
    y << YAML::Key << "name" << YAML::Value << c.name;
    y << YAML::Key << "controlled" << YAML::Value << c.controlled;
    y << YAML::Key << "actuator" << YAML::Value << c.actuator;
    y << YAML::Key << "controller" << YAML::Value << c.controller;
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;
  y << YAML::Key << "columns" << YAML::Value << YAML::BeginSeq;
  for (const auto& name : columns.names()) {
    y << YAML::Flow << YAML::BeginMap;
    y << YAML::Key << "name" << YAML::Value << name;
    y << YAML::Key << "unit" << YAML::Value << column_unit(name);
    y << YAML::EndMap;
  }
  y << YAML::EndSeq << YAML::EndMap << YAML::EndMap;

  std::vector<std::string> lines;
  std::stringstream s(y.c_str());
  std::string line;
  while (std::getline(s, line)) lines.push_back(line);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + '\n';
  return out;
}

}  // namespace rig::telemetry
