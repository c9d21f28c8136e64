#pragma once
// Blocking SDO client for start-up configuration (non-RT): one transfer at a time to one node,
// expedited for up to 4 bytes, segmented beyond; each response awaited for `timeout_s`. Frames
// that are not this node's SDO responses (heartbeats, EMCY, other nodes) go to `other`, so the
// caller still sees boot-up and emergencies while configuring.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "canopen/bytes.hpp"
#include "canopen/can_bus.hpp"
#include "canopen/sdo.hpp"
#include "rig/status.hpp"
#include "socketcan/waiter.hpp"

namespace rig::socketcan {

class SdoClient {
 public:
  SdoClient(canopen::CanBus& bus, canopen::NodeId node, Waiter waiter, double timeout_s = 0.5,
            std::function<void(const canopen::CanFrame&)> other = {});

  // Writes `data` to the object. Errors name the node, the object, and the abort code with its
  // CiA 301 meaning, or the timeout.
  [[nodiscard]] SetupResult download(canopen::Multiplexer mux, const std::uint8_t* data,
                                     std::size_t len);
  // Reads the object into `out` (any length; segmented when the server says so).
  [[nodiscard]] SetupResult upload(canopen::Multiplexer mux, std::vector<std::uint8_t>& out);

  template <class T>
  [[nodiscard]] SetupResult write(canopen::Multiplexer mux, T value) {
    std::uint8_t b[sizeof(T)];
    canopen::put<T>(b, value);
    return download(mux, b, sizeof(T));
  }
  // Reads an object of exactly sizeof(T) bytes.
  template <class T>
  [[nodiscard]] SetupResult read(canopen::Multiplexer mux, T& value) {
    std::vector<std::uint8_t> out;
    if (auto r = upload(mux, out); !r) return r;
    if (out.size() != sizeof(T)) {
      return SetupResult::failure(describe(mux, "read") + ": " + std::to_string(out.size()) +
                                  " bytes, expected " + std::to_string(sizeof(T)));
    }
    value = canopen::get<T>(out.data());
    return SetupResult::success();
  }

  [[nodiscard]] canopen::NodeId node() const noexcept { return node_; }

 private:
  enum class Wait { response, timeout, send_failed };
  Wait exchange(const canopen::CanFrame& request, canopen::SdoResponse& response);
  SetupResult fail(canopen::Multiplexer mux, const char* what, Wait why) const;
  SetupResult aborted(canopen::Multiplexer mux, const char* what, std::uint32_t code) const;
  SetupResult protocol(canopen::Multiplexer mux, const char* what, std::uint32_t code,
                       const std::string& why);
  std::string describe(canopen::Multiplexer mux, const char* what) const;

  canopen::CanBus& bus_;
  canopen::NodeId node_;
  Waiter waiter_;
  double timeout_s_;
  std::function<void(const canopen::CanFrame&)> other_;
};

}  // namespace rig::socketcan
