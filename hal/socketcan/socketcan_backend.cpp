#include "socketcan/socketcan_backend.hpp"

#include <algorithm>
#include <cmath>

#include "canopen/nmt.hpp"

namespace rig::socketcan {

using canopen::cia402::Mode;

SocketCanConfig read_config(config::Reader& r, std::size_t channels, double period_s) {
  SocketCanConfig c;
  c.interface = r.text("interface", std::string("can0"));
  auto list = r.list("drives", 1, kMaxChannels);
  std::vector<bool> used(kMaxChannels, false);
  std::vector<bool> nodes(canopen::kMaxNodeId + 1, false);
  for (auto& d : list) {
    DriveEntry e;
    e.drive.node = static_cast<canopen::NodeId>(d.integer("node", 1, canopen::kMaxNodeId));
    e.channel = static_cast<std::size_t>(
        d.integer("channel", 0, static_cast<std::int64_t>(kMaxChannels) - 1, 0));
    e.drive.mode = d.choice<Mode>(
        "mode", {{"csv", Mode::cyclic_synchronous_velocity}, {"pv", Mode::profile_velocity}},
        Mode::cyclic_synchronous_velocity);
    e.drive.velocity_unit = d.choice<VelocityUnit>(
        "velocity_unit", {{"rpm", VelocityUnit::rpm}, {"counts_per_s", VelocityUnit::counts_per_s}},
        VelocityUnit::rpm);
    e.drive.counts_per_rev = d.number("counts_per_rev", config::Range::positive(), 10000.0);
    e.drive.position_counts_per_m =
        d.number("position_counts_per_m", config::Range::positive(), 1.0e6);
    e.drive.heartbeat_timeout_s =
        d.number("heartbeat_timeout_ms", config::Range::positive(), 100.0) * 1e-3;
    e.drive.heartbeat_producer_ms =
        static_cast<std::uint16_t>(d.integer("heartbeat_producer_ms", 1, 65535, 20));
    e.drive.sync = d.boolean("sync", true);
    e.drive.period_s = period_s;
    if (e.drive.heartbeat_timeout_s * 1e3 <= e.drive.heartbeat_producer_ms) {
      d.error("heartbeat_timeout_ms", "must exceed heartbeat_producer_ms (the drive's period)");
    }
    if (e.channel >= channels) {
      d.error("channel", "channel " + std::to_string(e.channel) + " but the rig has " +
                             std::to_string(channels) + " channel(s)");
    } else if (used[e.channel]) {
      d.error("channel", "channel " + std::to_string(e.channel) + " has a drive already");
    } else {
      used[e.channel] = true;
    }
    if (nodes[e.drive.node]) d.error("node", "node-ID " + std::to_string(e.drive.node) + " twice");
    nodes[e.drive.node] = true;
    d.done();
    c.drives.push_back(e);
  }
  const double stale_s = r.number("position_stale_s", config::Range::positive(), 3.0 * period_s);
  c.stale_cycles = static_cast<std::uint64_t>(std::max(1.0, std::round(stale_s / period_s)));
  r.done();
  return c;
}

SocketCanBackend::SocketCanBackend(SocketCanConfig config, canopen::CanBus* bus, Waiter waiter)
    : config_(std::move(config)), bus_(bus ? bus : &socket_), waiter_(std::move(waiter)) {
  for (const auto& e : config_.drives) {
    drives_.push_back(std::make_unique<DriveMaster>(*bus_, e.drive));
    any_sync_ = any_sync_ || e.drive.sync;
  }
  seen_updates_.assign(drives_.size(), 0);
  quiet_cycles_.assign(drives_.size(), 0);
  sync_frame_ = canopen::encode_sync();
}

SetupResult SocketCanBackend::open() {
  powered_ = false;
  if (bus_ == &socket_) {
    if (auto r = socket_.open(config_.interface); !r) return r;
  }
  for (auto& d : drives_) {
    if (auto r = d->start(waiter_); !r) {
      for (auto& other : drives_) other->quick_stop();
      return SetupResult::failure(config_.interface + ": " + r.reason);
    }
  }
  return prime_positions();
}

// The loop's first cycle must already know where every piston is (the supervisor will not
// pressurise with an invalid feedback, and a TPDO only answers a SYNC one cycle later): one
// SYNC now, and wait for every drive's position actual.
SetupResult SocketCanBackend::prime_positions() {
  constexpr double kTimeout_s = 0.5;
  if (!bus_->send(sync_frame_)) return SetupResult::failure(config_.interface + ": SYNC not sent");
  const double t0 = waiter_.now_s();
  canopen::CanFrame f;
  for (;;) {
    while (bus_->receive(f)) {
      for (auto& d : drives_) d->handle(f);
    }
    bool all = true;
    for (const auto& d : drives_) all = all && d->has_position();
    if (all) return SetupResult::success();
    if (waiter_.now_s() - t0 > kTimeout_s) break;
    waiter_.idle();
  }
  for (auto& d : drives_) d->quick_stop();
  std::string missing;
  for (const auto& d : drives_) {
    if (!d->has_position()) missing += " " + std::to_string(d->node());
  }
  return SetupResult::failure(config_.interface +
                              ": no position actual (TPDO2) within 0.5 s of a "
                              "SYNC from node(s)" +
                              missing + ": check the drive's PDO mapping");
}

void SocketCanBackend::close() noexcept {
  for (auto& d : drives_) d->disable();
  socket_.close();
}

StepStatus SocketCanBackend::read(Sample& sample) noexcept {
  canopen::CanFrame f;
  while (bus_->receive(f)) {
    for (auto& d : drives_) d->handle(f);
  }
  bool ok = true;
  for (std::size_t i = 0; i < drives_.size(); ++i) {
    DriveMaster& d = *drives_[i];
    d.update(sample.t_s);
    ChannelSample& ch = sample.ch[config_.drives[i].channel];
    for (std::size_t s = 0; s < kSignalCount; ++s) ch.fault[s] = Fault::missing;
    if (d.position_updates() != seen_updates_[i]) {
      seen_updates_[i] = d.position_updates();
      quiet_cycles_[i] = 0;
    } else {
      ++quiet_cycles_[i];
    }
    if (d.has_position()) {
      ch.position_m = d.position_m();
      ch.mark(Signal::position,
              quiet_cycles_[i] >= config_.stale_cycles ? Fault::stale : Fault::none);
    }
    if (d.faulted()) ok = false;
  }
  return ok ? StepStatus::ok : StepStatus::error;
}

StepStatus SocketCanBackend::write(const CommandSet& command) noexcept {
  const bool power = command.station.hydraulics != Hydraulics::off;
  if (power && !powered_) {
    for (auto& d : drives_) d->resume();  // re-pressurised: a quick stop of safe() is over
  }
  powered_ = power;
  bool ok = !any_sync_ || bus_->send(sync_frame_);
  for (std::size_t i = 0; i < drives_.size(); ++i) {
    const double speed = command.ch[config_.drives[i].channel].drive_speed_radps;
    if (!std::isfinite(speed)) ok = false;
    ok = drives_[i]->send_rpdo(std::isfinite(speed) ? speed : 0.0, power) && ok;
  }
  return ok ? StepStatus::ok : StepStatus::error;
}

void SocketCanBackend::safe() noexcept {
  for (auto& d : drives_) d->quick_stop();
}

void SocketCanBackend::reset_faults() noexcept {
  for (auto& d : drives_) d->reset_fault();
}

std::string SocketCanBackend::fault_detail() const {
  std::string out;
  for (const auto& d : drives_) {
    const std::string one = d->fault_detail();
    if (!one.empty()) out += (out.empty() ? "" : "; ") + one;
  }
  return out;
}

std::unique_ptr<hal::Backend> make_backend(config::Reader& r, std::size_t channels,
                                           double period_s) {
  return std::make_unique<SocketCanBackend>(read_config(r, channels, period_s));
}

}  // namespace rig::socketcan
