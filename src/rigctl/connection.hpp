#pragma once
// A blocking line-oriented client connection to the control socket.

#include <optional>
#include <string>

namespace rig::rigctl {

class Connection {
 public:
  Connection() = default;
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  // An error message (naming the path and the likely fix) when the daemon cannot be reached.
  std::optional<std::string> connect(const std::string& path);
  bool send_line(const std::string& line);
  // The next line without its newline; nothing at end of stream, or when `timeout_ms` >= 0
  // passes first.
  std::optional<std::string> read_line(int timeout_ms = -1);

 private:
  int fd_ = -1;
  std::string buffer_;
};

}  // namespace rig::rigctl
