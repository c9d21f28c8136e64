#include "app/control_server.hpp"

#include <poll.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "app/control_protocol.hpp"
#include "app/telemetry_signals.hpp"
#include "app/test_profiles.hpp"
#include "safety/event.hpp"

namespace rig::app {

using protocol::ErrorCode;

struct ControlServer::Subscription {
  std::vector<SignalRef> signals;
  std::uint64_t every_cycles = 1;  // deliver one record in this many cycles
  std::uint64_t next_cycle = 0;
};

struct ControlServer::Client {
  std::uint64_t id = 0;
  int fd = -1;
  Peer peer;
  bool operator_ok = false;
  std::string in;
  bool discarding = false;  // skipping the rest of an over-long line
  std::string out;
  bool closing = false;  // drop once the output is sent (or at once if dead)
  bool dead = false;
  std::optional<Subscription> subscription;
  bool follow_events = false;
  std::uint64_t next_event = 0;
};

namespace {

std::string errno_text(const char* what) {
  return std::string(what) + ": " + std::strerror(errno);
}

std::optional<safety::Command> operator_command(const std::string& cmd) {
  using safety::Command;
  if (cmd == "start") return Command::start;
  if (cmd == "stop") return Command::stop;
  if (cmd == "hold") return Command::hold;
  if (cmd == "resume") return Command::resume;
  if (cmd == "reset") return Command::reset;
  return std::nullopt;
}

// stop and hold only ever take the rig towards rest, so anyone who may connect may ask for them
// (an observer seeing trouble should not need an operator's rights to halt it).
bool needs_operator(safety::Command c) {
  return c != safety::Command::stop && c != safety::Command::hold;
}

std::string_view controlled_name(ControlledVariable v) {
  return v == ControlledVariable::force ? "force" : "position";
}

}  // namespace

ControlServer::ControlServer(ServeBridge& bridge, EventFeed& events, StaticStatus info,
                             LiveCounters counters)
    : bridge_(bridge), feed_(events), info_(std::move(info)), counters_(std::move(counters)) {}

ControlServer::~ControlServer() {
  close();
}

SetupResult ControlServer::open(const ServeConfig& config) {
  daemon_uid_ = ::geteuid();
  std::optional<gid_t> socket_gid;
  if (!config.socket_group.empty()) {
    socket_gid = group_id(config.socket_group);
    if (!socket_gid) {
      return SetupResult::failure("serve.socket.group: no group named '" + config.socket_group +
                                  "' (create it, or set the key to \"\" for rigd's own group)");
    }
  }
  if (!config.operators_group.empty()) {
    operators_ = group_id(config.operators_group);
    if (!operators_) {
      return SetupResult::failure("serve.socket.operators_group: no group named '" +
                                  config.operators_group +
                                  "' (create it, or set the key to \"\" for root and rigd only)");
    }
  }
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (config.socket_path.size() >= sizeof addr.sun_path) {
    return SetupResult::failure("socket path too long: " + config.socket_path);
  }
  std::memcpy(addr.sun_path, config.socket_path.c_str(), config.socket_path.size() + 1);
  listen_fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (listen_fd_ < 0) return SetupResult::failure(errno_text("socket"));
  // A socket file left by a daemon that died is replaced; anything else at the path is not.
  struct stat st {};
  if (::lstat(config.socket_path.c_str(), &st) == 0) {
    if (!S_ISSOCK(st.st_mode)) {
      return SetupResult::failure(config.socket_path + " exists and is not a socket");
    }
    ::unlink(config.socket_path.c_str());
  }
  if (::bind(listen_fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    return SetupResult::failure(errno_text(("bind " + config.socket_path).c_str()));
  }
  path_ = config.socket_path;
  if (::chmod(path_.c_str(), static_cast<mode_t>(config.socket_mode)) != 0) {
    return SetupResult::failure(errno_text(("chmod " + path_).c_str()));
  }
  if (socket_gid && ::chown(path_.c_str(), static_cast<uid_t>(-1), *socket_gid) != 0) {
    return SetupResult::failure(
        errno_text(("chown :" + config.socket_group + " " + path_).c_str()));
  }
  if (::listen(listen_fd_, 16) != 0) return SetupResult::failure(errno_text("listen"));
  return SetupResult::success();
}

void ControlServer::close() {
  for (auto& c : clients_) ::close(c->fd);
  clients_.clear();
  if (listen_fd_ >= 0) {
    ::close(listen_fd_);
    listen_fd_ = -1;
    ::unlink(path_.c_str());
  }
  bridge_.enable_tap(false);
}

void ControlServer::run(const std::function<bool()>& keep_going) {
  std::vector<pollfd> fds;
  while (keep_going()) {
    fds.clear();
    fds.push_back({listen_fd_, POLLIN, 0});
    for (const auto& c : clients_) {
      const short events = static_cast<short>(POLLIN | (c->out.empty() ? 0 : POLLOUT));
      fds.push_back({c->fd, events, 0});
    }
    // 5 ms: outcomes, telemetry and events arrive from other threads without a wake-up (the RT
    // side makes no syscalls), so the thread looks for them at 200 Hz, the tap's rate.
    const int n = ::poll(fds.data(), fds.size(), 5);
    if (n < 0 && errno != EINTR) {
      spdlog::error("control socket: poll failed: {}", std::strerror(errno));
      return;
    }
    for (std::size_t i = 1; i < fds.size(); ++i) {
      Client& c = *clients_[i - 1];
      if ((fds[i].revents & (POLLIN | POLLHUP | POLLERR)) != 0) read_from(c);
      if ((fds[i].revents & POLLOUT) != 0) write_to(c);
    }
    if ((fds[0].revents & POLLIN) != 0) accept_clients();
    deliver_outcomes();
    deliver_telemetry();
    deliver_events();
    for (auto& c : clients_) {
      if (!c->out.empty() && !c->dead) write_to(*c);
    }
    drop_closed();
  }
}

void ControlServer::accept_clients() {
  for (;;) {
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) return;
    const auto peer = peer_of(fd);
    if (!peer || clients_.size() >= kMaxClients) {
      spdlog::warn("control socket: refused a connection ({})",
                   peer ? "too many clients" : "no peer credentials");
      ::close(fd);
      continue;
    }
    auto c = std::make_unique<Client>();
    c->id = next_client_++;
    c->fd = fd;
    c->peer = *peer;
    c->operator_ok = may_operate(*peer, daemon_uid_, operators_);
    spdlog::debug("control socket: client {} connected (pid {}, uid {}, operator {})", c->id,
                  peer->pid, peer->uid, c->operator_ok);
    clients_.push_back(std::move(c));
  }
}

void ControlServer::read_from(Client& c) {
  char buf[4096];
  for (;;) {
    const ssize_t n = ::recv(c.fd, buf, sizeof buf, 0);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
      c.dead = true;
      return;
    }
    if (n < 0) break;
    c.in.append(buf, static_cast<std::size_t>(n));
    std::size_t start = 0;
    for (std::size_t nl; (nl = c.in.find('\n', start)) != std::string::npos; start = nl + 1) {
      if (c.discarding) {
        c.discarding = false;
        continue;
      }
      handle(c, std::string_view(c.in).substr(start, nl - start));
    }
    c.in.erase(0, start);
    if (c.in.size() > protocol::kMaxLineBytes) {
      if (!c.discarding) {
        send(c,
             protocol::error_reply("null", ErrorCode::bad_json, "request line longer than 64 KiB"));
      }
      c.discarding = true;
      c.in.clear();
    }
  }
}

void ControlServer::write_to(Client& c) {
  while (!c.out.empty()) {
    const ssize_t n = ::send(c.fd, c.out.data(), c.out.size(), MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return;
      c.dead = true;
      return;
    }
    c.out.erase(0, static_cast<std::size_t>(n));
  }
}

void ControlServer::send(Client& c, std::string line) {
  if (c.dead) return;
  if (c.out.size() + line.size() > kMaxOutputBytes) {
    spdlog::warn("control socket: client {} (pid {}) reads too slowly; dropped", c.id, c.peer.pid);
    c.dead = true;
    return;
  }
  c.out += line;
}

void ControlServer::drop_closed() {
  bool subscribers = false;
  for (auto it = clients_.begin(); it != clients_.end();) {
    Client& c = **it;
    if (c.dead || (c.closing && c.out.empty())) {
      spdlog::debug("control socket: client {} gone", c.id);
      ::close(c.fd);
      it = clients_.erase(it);
      continue;
    }
    subscribers = subscribers || c.subscription.has_value();
    ++it;
  }
  bridge_.enable_tap(subscribers);
}

void ControlServer::handle(Client& c, std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (line.find_first_not_of(" \t") == std::string_view::npos) return;  // blank keep-alive
  const auto parsed = protocol::parse_request(line);
  if (parsed.error) {
    send(c,
         protocol::error_reply(parsed.error->id_json, parsed.error->code, parsed.error->message));
    return;
  }
  const auto& r = *parsed.request;
  spdlog::debug("control socket: client {} (uid {}): {}", c.id, c.peer.uid, r.cmd);
  if (r.cmd == "status") {
    send(c, protocol::ok_reply(r.id_json, status_fields()));
  } else if (r.cmd == "subscribe") {
    subscribe(c, r.id_json, r.body);
  } else if (r.cmd == "events") {
    events(c, r.id_json, r.body);
  } else if (r.cmd == "hydraulics" || operator_command(r.cmd) || r.cmd == "reload" ||
             r.cmd == "set") {
    command(c, r.id_json, r.cmd, r.body);
  } else {
    send(c, protocol::error_reply(r.id_json, ErrorCode::unknown_command,
                                  "unknown command '" + r.cmd +
                                      "' (status, hydraulics, start, stop, hold, resume, reset, "
                                      "events, subscribe, reload, set)"));
  }
}

void ControlServer::command(Client& c, const std::string& id, const std::string& cmd,
                            const YAML::Node& body) {
  std::optional<safety::Command> command = operator_command(cmd);
  if (cmd == "hydraulics") {
    std::string level;
    if (const auto err = protocol::text_arg(body, "level", level, true)) {
      send(c, protocol::error_reply(id, ErrorCode::bad_argument, *err + " (off, low or high)"));
      return;
    }
    if (level == "off") command = safety::Command::hydraulics_off;
    if (level == "low") command = safety::Command::hydraulics_low;
    if (level == "high") command = safety::Command::hydraulics_high;
    if (!command) {
      send(c, protocol::error_reply(id, ErrorCode::bad_argument,
                                    "\"level\" must be off, low or high, got '" + level + "'"));
      return;
    }
  }
  // reload and set change what the loop does: operators only, like the actuator commands.
  const bool privileged = !command || needs_operator(*command);
  if (privileged && !c.operator_ok) {
    send(c,
         protocol::error_reply(
             id, ErrorCode::unauthorised,
             "uid " + std::to_string(c.peer.uid) + " may not " + cmd +
                 ": it needs root, rigd's own user or membership of serve.socket.operators_group"));
    return;
  }
  if (!command) {
    const auto h = handlers_.find(cmd);
    if (h == handlers_.end()) {
      send(c, protocol::error_reply(id, ErrorCode::not_implemented,
                                    cmd + " is not implemented yet by this rigd"));
      return;
    }
    const HandlerResult r = h->second(body);
    send(c, r.ok ? protocol::ok_reply(id, r.fields) : protocol::error_reply(id, r.code, r.message));
    return;
  }
  std::size_t test_index = rt::Cycle::kChannelReferences;
  if (cmd == "start") {
    std::string test;
    if (const auto err = protocol::text_arg(body, "test", test, false)) {
      send(c, protocol::error_reply(id, ErrorCode::bad_argument, *err));
      return;
    }
    if (!test.empty() && test != kDefaultTestName) {
      const auto* tests = info_.tests.get();
      for (std::size_t i = 0; tests != nullptr && i < tests->size(); ++i) {
        if ((*tests)[i].name == test) test_index = i;
      }
      if (test_index == rt::Cycle::kChannelReferences) {
        send(c, protocol::error_reply(id, ErrorCode::bad_argument,
                                      "unknown test '" + test + "' (tests: " + test_names() +
                                          "; \"default\" or none: the channels' own references)"));
        return;
      }
    }
  }
  const std::uint64_t token = next_token_++;
  if (!bridge_.submit({token, *command, test_index})) {
    send(c, protocol::error_reply(id, ErrorCode::busy, "command queue full; retry"));
    return;
  }
  spdlog::info("control socket: uid {} (pid {}) asks {}{}", c.peer.uid, c.peer.pid,
               safety::name(*command),
               test_index != rt::Cycle::kChannelReferences ? " " + (*info_.tests)[test_index].name
                                                           : std::string());
  pending_[token] = {c.id, id};
}

void ControlServer::deliver_outcomes() {
  CommandOutcome o;
  while (bridge_.poll_outcome(o)) {
    const auto it = pending_.find(o.token);
    if (it == pending_.end()) continue;
    const Pending p = it->second;
    pending_.erase(it);
    if (o.accepted) {
      spdlog::info("{} accepted: {} -> {}", safety::name(o.command), safety::name(o.from),
                   safety::name(o.to));
    } else {
      spdlog::warn("{} refused in {}: {}", safety::name(o.command), safety::name(o.from),
                   o.reason != nullptr ? o.reason : "");
    }
    for (auto& c : clients_) {
      if (c->id != p.client) continue;
      if (o.accepted) {
        send(*c, protocol::ok_reply(p.id_json, ",\"from\":\"" + std::string(safety::name(o.from)) +
                                                   "\",\"state\":\"" +
                                                   std::string(safety::name(o.to)) + "\""));
      } else {
        send(*c, protocol::error_reply(p.id_json, ErrorCode::refused,
                                       std::string(safety::name(o.command)) + " refused in " +
                                           std::string(safety::name(o.from)) + ": " +
                                           (o.reason != nullptr ? o.reason : "")));
      }
    }
  }
}

void ControlServer::subscribe(Client& c, const std::string& id, const YAML::Node& body) {
  const YAML::Node sig = body["signals"];
  if (!sig || !sig.IsSequence() || sig.size() == 0) {
    send(c, protocol::error_reply(id, ErrorCode::bad_argument,
                                  "\"signals\" must be a non-empty list such as "
                                  "[\"force\",\"reference\"]"));
    return;
  }
  Subscription s;
  std::vector<std::string> names;
  for (const auto& n : sig) {
    const std::string name = n.IsScalar() ? n.Scalar() : "";
    std::string err;
    const auto ref = resolve_signal(name, channel_names(), err);
    if (!ref) {
      send(c, protocol::error_reply(id, ErrorCode::bad_argument, err));
      return;
    }
    s.signals.push_back(*ref);
    names.push_back(name);
  }
  double rate_Hz = 50.0;
  if (const auto err = protocol::number_arg(body, "rate_Hz", rate_Hz)) {
    send(c, protocol::error_reply(id, ErrorCode::bad_argument, *err));
    return;
  }
  if (!(rate_Hz > 0.0) || rate_Hz > ServeBridge::kTapRate_Hz) {
    send(c, protocol::error_reply(id, ErrorCode::bad_argument, "\"rate_Hz\" must be in (0, 200]"));
    return;
  }
  s.every_cycles =
      static_cast<std::uint64_t>(std::max(1.0, std::round(1.0 / (rate_Hz * info_.period_s))));
  c.subscription = std::move(s);
  bridge_.enable_tap(true);
  telemetry::JsonWriter w;
  w.begin_object().key("signals").begin_array();
  for (const auto& n : names) w.value(std::string_view(n));
  w.end_array().field("rate_Hz",
                      1.0 / (static_cast<double>(c.subscription->every_cycles) * info_.period_s));
  w.end_object();
  send(c, protocol::ok_reply(id, protocol::members(w)));
}

void ControlServer::deliver_telemetry() {
  telemetry::Record r;
  while (bridge_.poll_tap(r)) {
    for (auto& c : clients_) {
      if (!c->subscription || c->dead) continue;
      Subscription& s = *c->subscription;
      if (r.cycle < s.next_cycle) continue;
      s.next_cycle = r.cycle + s.every_cycles;
      telemetry::JsonWriter w;
      w.begin_object().field("v", std::int64_t{protocol::kVersion}).field("t_s", r.t_s);
      w.field("state", safety::name(static_cast<safety::StationState>(r.state)));
      w.key("values").begin_object();
      for (const auto& ref : s.signals) w.field(ref.name, signal_value(r, ref));
      w.end_object().end_object();
      send(*c, protocol::one_line(w) + "\n");
    }
  }
}

void ControlServer::events(Client& c, const std::string& id, const YAML::Node& body) {
  bool follow = false;
  if (const auto err = protocol::bool_arg(body, "follow", follow)) {
    send(c, protocol::error_reply(id, ErrorCode::bad_argument, *err));
    return;
  }
  std::uint64_t next = 0;
  const auto lines = feed_.recent(100, next);
  std::string fields = ",\"follow\":" + std::string(follow ? "true" : "false") + ",\"events\":[";
  for (std::size_t i = 0; i < lines.size(); ++i) fields += (i ? "," : "") + lines[i];
  fields += "]";
  send(c, protocol::ok_reply(id, fields));
  c.follow_events = follow;
  c.next_event = next;
}

void ControlServer::deliver_events() {
  for (auto& c : clients_) {
    if (!c->follow_events || c->dead) continue;
    for (const auto& line : feed_.since(c->next_event, c->next_event)) {
      send(*c, "{\"v\":" + std::to_string(protocol::kVersion) + ",\"event\":" + line + "}\n");
    }
  }
}

void ControlServer::set_info(StaticStatus info) {
  std::vector<std::string> before = channel_names();
  info_ = std::move(info);
  if (before == channel_names()) return;
  for (auto& c : clients_) {
    if (!c->subscription || c->dead) continue;
    c->subscription.reset();
    send(*c, "{\"v\":" + std::to_string(protocol::kVersion) +
                 ",\"end\":\"the channel list changed (reload); subscribe again\"}\n");
  }
}

std::vector<std::string> ControlServer::channel_names() const {
  std::vector<std::string> names;
  for (const auto& ch : info_.channels) names.push_back(ch.name);
  return names;
}

std::string ControlServer::test_names() const {
  std::string out;
  if (info_.tests) {
    for (const auto& t : *info_.tests) out += (out.empty() ? "" : ", ") + t.name;
  }
  return out.empty() ? "none" : out;
}

std::string ControlServer::status_fields() const {
  const StatusSnapshot s = bridge_.status();
  telemetry::JsonWriter w;
  w.begin_object();
  w.field("state", safety::name(s.state)).field("held", s.held).field("t_s", s.test_time_s);
  w.field("config", std::string_view(info_.config))
      .field("backend", std::string_view(info_.backend))
      .field("period_s", info_.period_s);
  w.key("applied").begin_object();
  w.field("sha256", std::string_view(info_.config_sha256)).field("generation", info_.generation);
  w.key("sets").begin_array();
  for (const auto& set : info_.sets) w.value(std::string_view(set));
  w.end_array().end_object();
  w.key("loop").begin_object();
  w.field("cycles", s.cycles).field("overruns", s.overruns).field("skipped_ticks", s.skipped_ticks);
  w.key("latency_us").begin_object();
  w.field("p50", s.latency_p50_us).field("p99", s.latency_p99_us).field("max", s.latency_max_us);
  w.end_object();
  w.key("compute_us").begin_object();
  w.field("p99", s.compute_p99_us).field("max", s.compute_max_us);
  w.end_object().end_object();
  w.key("fault").begin_object();
  w.field("latched", s.faulted).field("code", safety::code_name(s.trip.code));
  if (s.faulted) {
    w.field("channel", std::uint64_t{s.trip.channel}).field("t_s", s.trip.t_s);
    w.field("value", s.trip.value).field("limit", s.trip.limit);
    w.field("quantity", safety::name(s.trip.quantity)).field("action", safety::name(s.trip.action));
  }
  w.end_object();
  const std::size_t n_tests = info_.tests ? info_.tests->size() : 0;
  w.key("test");
  if (s.test < n_tests) {
    w.value(std::string_view((*info_.tests)[s.test].name));
  } else {
    w.value(kDefaultTestName);
  }
  w.key("tests").begin_array();
  for (std::size_t i = 0; i < n_tests; ++i) {
    const rt::TestProfile& t = (*info_.tests)[i];
    w.begin_object().field("name", std::string_view(t.name)).key("duration_s");
    if (std::isfinite(t.duration_s)) {
      w.value(t.duration_s);
    } else {
      w.null();
    }
    w.end_object();
  }
  w.end_array();
  w.key("channels").begin_array();
  for (std::size_t i = 0; i < info_.channels.size(); ++i) {
    const auto& ch = info_.channels[i];
    const ChannelStatus& live = s.ch[i];
    w.begin_object();
    w.field("name", std::string_view(ch.name))
        .field("controller", std::string_view(ch.controller))
        .field("controlled", controlled_name(ch.controlled));
    w.field("reference", live.reference)
        .field("measured", live.measured)
        .field("error", live.error);
    w.field("valve_V", live.valve_V).field("drive_speed_radps", live.drive_speed_radps);
    w.key("limits").begin_array();
    for (const auto& l : ch.limits) {
      w.begin_object().field("quantity", safety::limit_key(l.quantity));
      w.field("lower", l.lower).field("upper", l.upper).field("action", safety::name(l.action));
      w.end_object();
    }
    w.end_array().end_object();
  }
  w.end_array();
  w.key("telemetry").begin_object();
  w.field("dir", std::string_view(info_.telemetry_dir));
  if (counters_.records_written) w.field("records_written", counters_.records_written());
  if (counters_.records_dropped) w.field("records_dropped", counters_.records_dropped());
  if (counters_.events_dropped) w.field("events_dropped", counters_.events_dropped());
  w.end_object();
  w.end_object();
  return protocol::members(w);
}

}  // namespace rig::app
