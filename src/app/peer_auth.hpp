#pragma once
// Who is on the other end of a Unix socket (SO_PEERCRED), and whether they may move the
// actuator: root, the daemon's own uid, or a member of the operators group -- by the peer's
// primary group or its user's supplementary groups in the group database (getgrouplist(3)).
// Read-only commands need nothing beyond being able to connect (the socket's mode and group).
// Non-RT.

#include <sys/types.h>

#include <optional>
#include <string>

namespace rig::app {

struct Peer {
  pid_t pid = 0;
  uid_t uid = 0;
  gid_t gid = 0;
};

// The connected peer of `fd`, or nothing when the kernel will not say.
[[nodiscard]] std::optional<Peer> peer_of(int fd);
// The gid of group `name`, or nothing when there is no such group.
[[nodiscard]] std::optional<gid_t> group_id(const std::string& name);
// True for uid 0, `daemon_uid`, or membership of `operators` (none: nobody else).
[[nodiscard]] bool may_operate(const Peer& peer, uid_t daemon_uid, std::optional<gid_t> operators);

}  // namespace rig::app
