#pragma once
// The control socket of `rigd serve`: one thread, poll(2) over the listening Unix stream socket
// and every client, all non-blocking. Requests are parsed and answered here (control_protocol);
// operator commands go to the RT cycle through the ServeBridge and are answered when the
// supervisor's decision comes back. Each client's pending output is bounded (kMaxOutputBytes):
// a client that does not read its subscription fast enough, or hangs up, is dropped without
// anyone else waiting for it. No TCP: the only listener is the Unix socket.

#include <sys/types.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/control_protocol.hpp"
#include "app/event_feed.hpp"
#include "app/peer_auth.hpp"
#include "app/serve_bridge.hpp"
#include "app/serve_config.hpp"
#include "rig/status.hpp"
#include "rt/channel.hpp"
#include "rt/test_profile.hpp"

namespace rig::app {

// What status reports besides the RT snapshot: fixed for the life of the loop.
struct StaticStatus {
  std::string config;
  std::string config_sha256;      // of the file's bytes and the sets (telemetry/config_hash.hpp)
  std::vector<std::string> sets;  // `set` overrides on top of the file, "key.path=value"
  std::uint64_t generation = 1;   // configurations applied since start (1 = the first)
  std::string backend;
  double period_s = 1e-3;
  std::string telemetry_dir;
  struct Channel {
    std::string name;
    std::string controller;
    ControlledVariable controlled = ControlledVariable::force;
    std::vector<safety::LimitSpec> limits;
  };
  std::vector<Channel> channels;
  // The rig file's named tests (RunPlan::tests, the cycle's own list): `start {"test": NAME}`
  // resolves NAME to its index here. Null or empty: start takes no name but "default".
  std::shared_ptr<const std::vector<rt::TestProfile>> tests = nullptr;
};

// Counters the status command reads from the non-RT side (the writer, the event log).
struct LiveCounters {
  std::function<std::uint64_t()> records_written;
  std::function<std::uint64_t()> records_dropped;
  std::function<std::uint64_t()> events_dropped;
};

class ControlServer {
 public:
  static constexpr std::size_t kMaxOutputBytes = 1 << 20;
  static constexpr std::size_t kMaxClients = 64;

  ControlServer(ServeBridge& bridge, EventFeed& events, StaticStatus info, LiveCounters counters);
  ~ControlServer();
  ControlServer(const ControlServer&) = delete;
  ControlServer& operator=(const ControlServer&) = delete;

  // Binds and listens on `config.socket_path` (a stale socket file there is replaced), applies
  // mode and group. Fails naming a missing group or the failing call.
  SetupResult open(const ServeConfig& config);
  // Serves until `keep_going()` returns false (checked every few ms).
  void run(const std::function<bool()>& keep_going);
  // Closes every client and the listener and removes the socket file.
  void close();

  [[nodiscard]] std::size_t clients() const noexcept { return clients_.size(); }

  // After a reload: what status reports from now on. A subscription whose channels are gone
  // (the channel list changed) is ended with a notice line, {"v":1,"end":"..."}.
  void set_info(StaticStatus info);

  // The seam for reload and set (live retune): a handler runs on the socket thread, for
  // operators only, and answers with the reply's extra members (protocol::members()) or an
  // error. Without one registered, the command answers not_implemented. Register before run().
  struct HandlerResult {
    bool ok = true;
    std::string fields;                                            // when ok
    protocol::ErrorCode code = protocol::ErrorCode::bad_argument;  // when not
    std::string message;
  };
  using Handler = std::function<HandlerResult(const YAML::Node& request)>;
  void on(const std::string& cmd, Handler handler) { handlers_[cmd] = std::move(handler); }

 private:
  struct Subscription;
  struct Client;

  void accept_clients();
  void read_from(Client& c);
  void write_to(Client& c);
  void handle(Client& c, std::string_view line);
  void send(Client& c, std::string line);
  void deliver_outcomes();
  void deliver_telemetry();
  void deliver_events();
  void drop_closed();

  std::string status_fields() const;
  std::vector<std::string> channel_names() const;
  // "a, b" (or "none"): the known test names, for errors.
  std::string test_names() const;
  void command(Client& c, const std::string& id, const std::string& cmd, const YAML::Node& body);
  void subscribe(Client& c, const std::string& id, const YAML::Node& body);
  void events(Client& c, const std::string& id, const YAML::Node& body);

  ServeBridge& bridge_;
  EventFeed& feed_;
  StaticStatus info_;
  LiveCounters counters_;
  int listen_fd_ = -1;
  std::string path_;
  uid_t daemon_uid_ = 0;
  std::optional<gid_t> operators_;
  std::vector<std::unique_ptr<Client>> clients_;
  std::uint64_t next_client_ = 1;
  std::uint64_t next_token_ = 1;
  struct Pending {
    std::uint64_t client = 0;
    std::string id_json;
  };
  std::map<std::uint64_t, Pending> pending_;  // token -> who asked
  std::map<std::string, Handler> handlers_;   // reload, set
};

}  // namespace rig::app
