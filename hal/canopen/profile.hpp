#pragma once
// The PDO layout rigd's master configures in every CiA 402 drive (and the simulated drive
// defaults to): RPDO1 controlword + target velocity; TPDO1 statusword + velocity actual; TPDO2
// position actual; all synchronous, transmission type 1 (every SYNC).

#include "canopen/cia402.hpp"
#include "canopen/pdo.hpp"

namespace rig::canopen {

inline constexpr PdoMap kRpdo1Map{
    {{{cia402::od::kControlword, 0, 16}, {cia402::od::kTargetVelocity, 0, 32}}}, 2};
inline constexpr PdoMap kTpdo1Map{
    {{{cia402::od::kStatusword, 0, 16}, {cia402::od::kVelocityActual, 0, 32}}}, 2};
inline constexpr PdoMap kTpdo2Map{{{{cia402::od::kPositionActual, 0, 32}}}, 1};

}  // namespace rig::canopen
