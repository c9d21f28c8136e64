#include "rigctl/rigctl.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "rigctl/connection.hpp"
#include "telemetry/json_writer.hpp"

namespace rig::rigctl {

namespace {

using telemetry::json_quote;

constexpr const char* kDefaultSocket = "/run/rigd/rigd.sock";

std::string usage() {
  return R"(rigctl — operate a running `rigd serve` over its control socket

usage: rigctl [--socket PATH] [--json] COMMAND
  status                      station state, the test, loop statistics, faults, the named
                              tests, channels (a table)
  hydraulics off|low|high     pressurise or depressurise
  start [TEST]                start a test: one of the rig file's `tests:` by name, or
                              without TEST (or "default") the channels' own references
  stop | hold | resume        stop the test (ramp down), freeze or release the reference
  reset                       leave FAULT for SAFE once every trip condition has cleared
  reload                      re-read the rig file: gains retune live, anything else is
                              applied in SAFE state (refused with the reasons otherwise); a
                              file with errors changes nothing and lists them (file:line)
  set KEY=VALUE               the running configuration plus one key (controller.kp=0.002,
                              channels.NAME.controller.ki=..., loop.period_s=...), validated
                              like the file; kept until the next reload
  watch SIG[,SIG...] [--rate HZ] [--duration S]
                              live values (force, position, reference, error, valve, ...;
                              <channel>.<signal> for other channels) and the station state
  events [--follow]           the recent supervisor events, then new ones with --follow

  --socket PATH   default $RIGD_SOCKET, else /run/rigd/rigd.sock
  --json          print the daemon's reply lines as they come

exit codes: 0 ok, 1 usage, 2 the daemon refused or answered an error, 3 cannot connect
)";
}

std::string request(const std::string& cmd, const std::string& args = {}) {
  return "{\"v\":1,\"id\":1,\"cmd\":" + json_quote(cmd) + args + "}";
}

std::string num(const YAML::Node& n, int precision = 6) {
  if (!n || n.IsNull()) return "-";
  try {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", precision, n.as<double>());
    return buf;
  } catch (const YAML::Exception&) {
    return n.Scalar();
  }
}

std::string text(const YAML::Node& n) {
  return n && n.IsScalar() ? n.Scalar() : "-";
}

YAML::Node parse(const std::string& line) {
  try {
    return YAML::Load(line);
  } catch (const YAML::Exception&) {
    return {};
  }
}

// The reply's error as "code: message", or "" when ok.
std::string error_of(const YAML::Node& reply) {
  if (!reply.IsMap()) return "malformed reply";
  if (reply["ok"] && reply["ok"].as<std::string>() == "true") return {};
  const YAML::Node e = reply["error"];
  if (!e) return "error";
  return text(e["code"]) + ": " + text(e["message"]);
}

std::string pad(std::string s, std::size_t w) {
  if (s.size() < w) s.append(w - s.size(), ' ');
  return s;
}

void print_status(const YAML::Node& r) {
  const YAML::Node loop = r["loop"];
  const YAML::Node fault = r["fault"];
  std::cout << pad("state", 11) << text(r["state"]) << (text(r["held"]) == "true" ? " (held)" : "")
            << "\n";
  std::cout << pad("test time", 11) << num(r["t_s"]) << " s\n";
  std::cout << pad("test", 11) << text(r["test"]) << "\n";
  std::string tests;
  for (const auto& t : r["tests"]) {
    const YAML::Node d = t["duration_s"];
    tests += (tests.empty() ? "" : ", ") + text(t["name"]) +
             (d && !d.IsNull() ? " (" + num(d) + " s)" : std::string());
  }
  std::cout << pad("tests", 11) << (tests.empty() ? "none" : tests) << "\n";
  const YAML::Node applied = r["applied"];
  std::cout << pad("config", 11) << text(r["config"]) << " (sha256 "
            << text(applied["sha256"]).substr(0, 12) << ", applied #" << text(applied["generation"])
            << ")\n";
  for (const auto& set : applied["sets"]) std::cout << pad("  set", 11) << text(set) << "\n";
  std::cout << pad("backend", 11) << text(r["backend"]) << ", period " << num(r["period_s"])
            << " s\n";
  std::cout << pad("loop", 11) << text(loop["cycles"]) << " cycles, " << text(loop["overruns"])
            << " overruns; latency p50 " << num(loop["latency_us"]["p50"], 4) << " us, p99 "
            << num(loop["latency_us"]["p99"], 4) << " us, max " << num(loop["latency_us"]["max"], 4)
            << " us\n";
  std::cout << pad("fault", 11);
  if (text(fault["latched"]) == "true") {
    std::cout << text(fault["code"]) << " on channel " << text(fault["channel"]) << " ("
              << text(fault["quantity"]) << " " << num(fault["value"]) << ", limit "
              << num(fault["limit"]) << ", " << text(fault["action"]) << ")\n";
  } else {
    std::cout << "none\n";
  }
  const YAML::Node t = r["telemetry"];
  std::cout << pad("telemetry", 11) << text(t["dir"]) << " (" << text(t["records_written"])
            << " records, " << text(t["records_dropped"]) << " dropped)\n\n";
  const std::vector<std::string> head{"channel",  "controller", "controls", "reference",
                                      "measured", "error",      "valve_V",  "limits"};
  std::vector<std::vector<std::string>> rows{head};
  for (const auto& ch : r["channels"]) {
    rows.push_back({text(ch["name"]), text(ch["controller"]), text(ch["controlled"]),
                    num(ch["reference"]), num(ch["measured"]), num(ch["error"]),
                    num(ch["valve_V"], 4), std::to_string(ch["limits"].size())});
  }
  std::vector<std::size_t> width(head.size(), 0);
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size() + 2);
  }
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) std::cout << pad(row[i], width[i]);
    std::cout << "\n";
  }
}

void print_event(const YAML::Node& e) {
  std::cout << "t=" << num(e["t_s"]) << " s  " << text(e["kind"]);
  for (const auto& kv : e) {
    const std::string k = kv.first.Scalar();
    if (k == "t_s" || k == "kind" || k == "cycle" || k == "channel") continue;
    if (kv.second.IsNull() || (kv.second.IsScalar() && kv.second.Scalar().empty())) continue;
    std::cout << "  " << k << "=" << (kv.second.IsScalar() ? kv.second.Scalar() : "?");
  }
  std::cout << "\n";
}

struct Args {
  std::string socket;
  bool json = false;
  std::vector<std::string> words;
};

// The arguments of one request (",\"k\":v..."), or nothing on bad usage (message in `err`).
std::optional<std::string> request_args(const Args& a, std::string& err) {
  const auto& w = a.words;
  const std::string& cmd = w[0];
  const auto n = w.size();
  if (cmd == "hydraulics") {
    if (n != 2 || (w[1] != "off" && w[1] != "low" && w[1] != "high")) {
      err = "hydraulics needs off, low or high";
      return std::nullopt;
    }
    return ",\"level\":" + json_quote(w[1]);
  }
  if (cmd == "start") {
    if (n > 2) err = "start takes at most one TEST";
    return n == 2 ? ",\"test\":" + json_quote(w[1]) : std::string();
  }
  if (cmd == "set") {
    if (n != 2 || w[1].find('=') == std::string::npos) {
      err = "set needs KEY=VALUE";
      return std::nullopt;
    }
    const auto eq = w[1].find('=');
    return ",\"key\":" + json_quote(w[1].substr(0, eq)) +
           ",\"value\":" + json_quote(w[1].substr(eq + 1));
  }
  for (const char* simple : {"status", "stop", "hold", "resume", "reset", "reload"}) {
    if (cmd == simple) {
      if (n != 1) err = cmd + " takes no arguments";
      return std::string();
    }
  }
  err = "unknown command '" + cmd + "'";
  return std::nullopt;
}

int one_shot(Connection& conn, const Args& a) {
  std::string err;
  const auto args = request_args(a, err);
  if (!args || !err.empty()) {
    std::cerr << "rigctl: " << err << "\n\n" << usage();
    return kExitUsage;
  }
  const std::string& cmd = a.words[0];
  std::string wire = cmd;
  if (cmd == "hydraulics") wire = "hydraulics";
  if (!conn.send_line(request(wire, *args))) {
    std::cerr << "rigctl: the daemon closed the connection\n";
    return kExitConnect;
  }
  const auto line = conn.read_line();
  if (!line) {
    std::cerr << "rigctl: no reply (the daemon closed the connection)\n";
    return kExitConnect;
  }
  const YAML::Node reply = parse(*line);
  const std::string error = error_of(reply);
  if (a.json) {
    std::cout << *line << "\n";
  } else if (!error.empty()) {
    std::cerr << "rigctl " << cmd << ": " << error << "\n";
  } else if (cmd == "status") {
    print_status(reply);
  } else if (cmd == "reload" || cmd == "set") {
    std::cout << text(reply["message"]) << "(applied: " << text(reply["applied"]) << ", sha256 "
              << text(reply["sha256"]) << ")\n";
  } else {
    std::cout << cmd << (a.words.size() > 1 ? " " + a.words[1] : "") << ": " << text(reply["from"])
              << " -> " << text(reply["state"]) << "\n";
  }
  return error.empty() ? kExitOk : kExitRefused;
}

int watch(Connection& conn, const Args& a) {
  std::vector<std::string> signals;
  double rate_Hz = 10.0;
  double duration_s = -1.0;
  for (std::size_t i = 1; i < a.words.size(); ++i) {
    const std::string& w = a.words[i];
    if ((w == "--rate" || w == "--duration") && i + 1 < a.words.size()) {
      char* end = nullptr;
      const double v = std::strtod(a.words[i + 1].c_str(), &end);
      if (end == a.words[i + 1].c_str() || *end != '\0' || !(v > 0.0)) {
        std::cerr << "rigctl watch: " << w << " needs a positive number\n";
        return kExitUsage;
      }
      (w == "--rate" ? rate_Hz : duration_s) = v;
      ++i;
    } else if (signals.empty() && w[0] != '-') {
      std::stringstream ss(w);
      for (std::string s; std::getline(ss, s, ',');) {
        if (!s.empty()) signals.push_back(s);
      }
    } else {
      std::cerr << "rigctl watch: unexpected '" << w << "'\n\n" << usage();
      return kExitUsage;
    }
  }
  if (signals.empty()) {
    std::cerr << "rigctl watch: name at least one signal (e.g. force,reference)\n";
    return kExitUsage;
  }
  std::string list = "[";
  for (std::size_t i = 0; i < signals.size(); ++i) list += (i ? "," : "") + json_quote(signals[i]);
  list += "]";
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.17g", rate_Hz);
  if (!conn.send_line(request("subscribe", ",\"signals\":" + list + ",\"rate_Hz\":" + rate))) {
    return kExitConnect;
  }
  const auto ack = conn.read_line();
  if (!ack) return kExitConnect;
  if (const std::string err = error_of(parse(*ack)); !err.empty()) {
    if (a.json) std::cout << *ack << "\n";
    std::cerr << "rigctl watch: " << err << "\n";
    return kExitRefused;
  }
  if (a.json) std::cout << *ack << "\n";
  const bool tty = ::isatty(STDOUT_FILENO) != 0 && !a.json;
  const auto end = std::chrono::steady_clock::now() +
                   std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                       std::chrono::duration<double>(duration_s));
  for (;;) {
    int timeout_ms = -1;
    if (duration_s > 0.0) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          end - std::chrono::steady_clock::now());
      if (left.count() <= 0) break;
      timeout_ms = static_cast<int>(left.count());
    }
    const auto line = conn.read_line(timeout_ms);
    if (!line) break;
    if (a.json) {
      std::cout << *line << std::endl;
      continue;
    }
    const YAML::Node u = parse(*line);
    std::ostringstream os;
    os << "t=" << pad(num(u["t_s"], 6), 9) << " " << pad(text(u["state"]), 16);
    for (const auto& s : signals) os << "  " << s << "=" << pad(num(u["values"][s], 6), 12);
    if (tty) {
      std::cout << "\r" << os.str() << std::flush;
    } else {
      std::cout << os.str() << std::endl;
    }
  }
  if (tty) std::cout << "\n";
  return kExitOk;
}

int events(Connection& conn, const Args& a) {
  bool follow = false;
  for (std::size_t i = 1; i < a.words.size(); ++i) {
    if (a.words[i] != "--follow" && a.words[i] != "-f") {
      std::cerr << "rigctl events: unexpected '" << a.words[i] << "'\n";
      return kExitUsage;
    }
    follow = true;
  }
  if (!conn.send_line(request("events", follow ? ",\"follow\":true" : ""))) return kExitConnect;
  const auto reply = conn.read_line();
  if (!reply) return kExitConnect;
  const YAML::Node r = parse(*reply);
  if (const std::string err = error_of(r); !err.empty()) {
    std::cerr << "rigctl events: " << err << "\n";
    return kExitRefused;
  }
  if (a.json) {
    std::cout << *reply << std::endl;
  } else {
    for (const auto& e : r["events"]) print_event(e);
  }
  while (follow) {
    const auto line = conn.read_line();
    if (!line) break;
    if (a.json) {
      std::cout << *line << std::endl;
    } else {
      print_event(parse(*line)["event"]);
      std::cout.flush();
    }
  }
  return kExitOk;
}

}  // namespace

int main_entry(int argc, char** argv) {
  Args a;
  if (const char* env = std::getenv("RIGD_SOCKET"); env != nullptr && *env != '\0') a.socket = env;
  if (a.socket.empty()) a.socket = kDefaultSocket;
  for (int i = 1; i < argc; ++i) {
    const std::string w = argv[i];
    if (a.words.empty() && w == "--socket" && i + 1 < argc) {
      a.socket = argv[++i];
    } else if (a.words.empty() && w == "--json") {
      a.json = true;
    } else if (a.words.empty() && (w == "--help" || w == "-h")) {
      std::cout << usage();
      return kExitOk;
    } else {
      a.words.push_back(w);
    }
  }
  if (a.words.empty()) {
    std::cerr << usage();
    return kExitUsage;
  }
  const std::string& cmd = a.words[0];
  if (cmd != "watch" && cmd != "events") {
    std::string err;
    if (!request_args(a, err) || !err.empty()) {
      std::cerr << "rigctl: " << err << "\n\n" << usage();
      return kExitUsage;
    }
  }
  Connection conn;
  if (const auto err = conn.connect(a.socket)) {
    std::cerr << "rigctl: " << *err << "\n";
    return kExitConnect;
  }
  if (cmd == "watch") return watch(conn, a);
  if (cmd == "events") return events(conn, a);
  return one_shot(conn, a);
}

}  // namespace rig::rigctl
