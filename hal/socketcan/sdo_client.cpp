#include "socketcan/sdo_client.hpp"

#include <algorithm>
#include <cstdio>

#include "canopen/bytes.hpp"

namespace rig::socketcan {

using canopen::CanFrame;
using canopen::Multiplexer;
using canopen::SdoResponse;
using canopen::SdoResponseType;

SdoClient::SdoClient(canopen::CanBus& bus, canopen::NodeId node, Waiter waiter, double timeout_s,
                     std::function<void(const CanFrame&)> other)
    : bus_(bus),
      node_(node),
      waiter_(std::move(waiter)),
      timeout_s_(timeout_s),
      other_(std::move(other)) {}

std::string SdoClient::describe(Multiplexer mux, const char* what) const {
  char buf[64];
  std::snprintf(buf, sizeof buf, "node %u: SDO %s 0x%04X:%02X", node_, what, mux.index, mux.sub);
  return buf;
}

SetupResult SdoClient::fail(Multiplexer mux, const char* what, Wait why) const {
  if (why == Wait::send_failed) {
    return SetupResult::failure(describe(mux, what) + ": the CAN frame could not be sent");
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, ": no response within %.0f ms", timeout_s_ * 1e3);
  return SetupResult::failure(describe(mux, what) + buf);
}

SetupResult SdoClient::aborted(Multiplexer mux, const char* what, std::uint32_t code) const {
  char buf[32];
  std::snprintf(buf, sizeof buf, ": aborted 0x%08X (", code);
  return SetupResult::failure(describe(mux, what) + buf + canopen::sdo_abort_text(code) + ")");
}

// The server broke the protocol: tell it so (abort) and fail.
SetupResult SdoClient::protocol(Multiplexer mux, const char* what, std::uint32_t code,
                                const std::string& why) {
  (void)bus_.send(canopen::sdo_client_abort(node_, mux, code));
  return SetupResult::failure(describe(mux, what) + ": " + why);
}

SdoClient::Wait SdoClient::exchange(const CanFrame& request, SdoResponse& response) {
  if (!bus_.send(request)) return Wait::send_failed;
  const double deadline = waiter_.now_s() + timeout_s_;
  CanFrame f;
  for (;;) {
    while (bus_.receive(f)) {
      if (f.id == canopen::sdo_tx_id(node_)) {
        if (auto r = canopen::decode_sdo_response(f)) {
          response = *r;
          return Wait::response;
        }
      }
      if (other_) other_(f);
    }
    if (waiter_.now_s() >= deadline) return Wait::timeout;
    waiter_.idle();
  }
}

SetupResult SdoClient::download(Multiplexer mux, const std::uint8_t* data, std::size_t len) {
  constexpr const char* what = "write";
  SdoResponse r;
  const bool expedited = len <= canopen::kSdoExpeditedMax && len > 0;
  const CanFrame init =
      expedited ? canopen::sdo_download_expedited(node_, mux, data, len)
                : canopen::sdo_download_initiate(node_, mux, static_cast<std::uint32_t>(len));
  if (auto w = exchange(init, r); w != Wait::response) {
    if (w == Wait::timeout)
      (void)bus_.send(canopen::sdo_client_abort(node_, mux, canopen::sdo_abort::kTimeout));
    return fail(mux, what, w);
  }
  if (r.type == SdoResponseType::abort) return aborted(mux, what, r.abort_code);
  if (r.type != SdoResponseType::download_initiate || !(r.mux == mux)) {
    return protocol(mux, what, canopen::sdo_abort::kInvalidCommand,
                    "unexpected response to initiate download");
  }
  if (expedited) return SetupResult::success();
  bool toggle = false;
  for (std::size_t at = 0; at < len || at == 0;) {
    const std::size_t n = std::min(canopen::kSdoSegmentMax, len - at);
    const bool last = at + n >= len;
    if (auto w = exchange(canopen::sdo_download_segment(node_, toggle, data + at, n, last), r);
        w != Wait::response) {
      return fail(mux, what, w);
    }
    if (r.type == SdoResponseType::abort) return aborted(mux, what, r.abort_code);
    if (r.type != SdoResponseType::download_segment) {
      return protocol(mux, what, canopen::sdo_abort::kInvalidCommand,
                      "unexpected response to a download segment");
    }
    if (r.toggle != toggle) {
      return protocol(mux, what, canopen::sdo_abort::kToggleNotAlternated,
                      "the server's toggle bit did not alternate");
    }
    toggle = !toggle;
    at += n;
    if (last) break;
  }
  return SetupResult::success();
}

SetupResult SdoClient::upload(Multiplexer mux, std::vector<std::uint8_t>& out) {
  constexpr const char* what = "read";
  out.clear();
  SdoResponse r;
  if (auto w = exchange(canopen::sdo_upload_initiate(node_, mux), r); w != Wait::response) {
    if (w == Wait::timeout)
      (void)bus_.send(canopen::sdo_client_abort(node_, mux, canopen::sdo_abort::kTimeout));
    return fail(mux, what, w);
  }
  if (r.type == SdoResponseType::abort) return aborted(mux, what, r.abort_code);
  if (r.type != SdoResponseType::upload_initiate || !(r.mux == mux)) {
    return protocol(mux, what, canopen::sdo_abort::kInvalidCommand,
                    "unexpected response to initiate upload");
  }
  if (r.expedited) {
    out.assign(r.data.begin(), r.data.begin() + static_cast<std::ptrdiff_t>(r.data_len));
    return SetupResult::success();
  }
  const bool sized = r.size_indicated;
  const std::uint32_t announced = r.size;
  bool toggle = false;
  for (;;) {
    if (auto w = exchange(canopen::sdo_upload_segment_request(node_, toggle), r);
        w != Wait::response) {
      return fail(mux, what, w);
    }
    if (r.type == SdoResponseType::abort) return aborted(mux, what, r.abort_code);
    if (r.type != SdoResponseType::upload_segment) {
      return protocol(mux, what, canopen::sdo_abort::kInvalidCommand,
                      "unexpected response to an upload segment request");
    }
    if (r.toggle != toggle) {
      return protocol(mux, what, canopen::sdo_abort::kToggleNotAlternated,
                      "the server's toggle bit did not alternate");
    }
    out.insert(out.end(), r.data.begin(), r.data.begin() + static_cast<std::ptrdiff_t>(r.data_len));
    if (r.last) break;
    toggle = !toggle;
  }
  if (sized && out.size() != announced) {
    return SetupResult::failure(describe(mux, what) + ": received " + std::to_string(out.size()) +
                                " bytes, the server announced " + std::to_string(announced));
  }
  return SetupResult::success();
}

}  // namespace rig::socketcan
