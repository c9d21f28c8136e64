#pragma once
// rigctl: the operator's command line over rigd serve's control socket (protocol v1,
// src/app/control_protocol.hpp). Human output by default, the raw reply lines with --json.
// Exit codes: 0 ok, 1 usage, 2 the daemon refused or answered an error, 3 cannot connect.

namespace rig::rigctl {

inline constexpr int kExitOk = 0;
inline constexpr int kExitUsage = 1;
inline constexpr int kExitRefused = 2;
inline constexpr int kExitConnect = 3;

int main_entry(int argc, char** argv);

}  // namespace rig::rigctl
