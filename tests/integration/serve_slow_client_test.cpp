// A client that asks and never reads is dropped once its unread replies pass the server's
// bound (ControlServer::kMaxOutputBytes), and nobody else waits for it.
#include <gtest/gtest.h>

#include "app/control_server.hpp"
#include "serve_fixture.hpp"

namespace rig {
namespace {

using namespace std::chrono_literals;
using namespace serve_testing;

TEST_F(ServeTest, AClientThatDoesNotReadIsDroppedAtTheOutputBoundAndOthersAreServed) {
  Client slow(socket_);
  Client other(socket_);
  ASSERT_TRUE(slow.connected() && other.connected());
  const YAML::Node first = other.ask(cmd("status"));
  ASSERT_TRUE(ok(first));
  const std::size_t reply_bytes = YAML::Dump(first).size();  // the order of one status reply
  // Enough status requests that their replies exceed the bound several times over, more than
  // the kernel's socket buffers can hide.
  const std::size_t n = 4 * app::ControlServer::kMaxOutputBytes / reply_bytes + 1000;
  std::string burst;
  for (std::size_t i = 0; i < n; ++i) burst += cmd("status") + "\n";
  // Blocking sends; the server may drop the client before all of it is through (EPIPE).
  std::size_t sent = 0;
  while (sent < burst.size()) {
    const ssize_t k = ::send(slow.fd(), burst.data() + sent, burst.size() - sent, MSG_NOSIGNAL);
    if (k <= 0) break;
    sent += static_cast<std::size_t>(k);
  }
  ASSERT_GT(sent, burst.size() / 4);

  // The other client is answered while (and after) the slow one is being dropped.
  for (int i = 0; i < 20; ++i) {
    ASSERT_TRUE(ok(other.ask(cmd("status")))) << "request " << i;
  }
  // The slow client, reading at last, gets the replies the kernel held, then end of file.
  std::size_t replies = 0;
  bool eof = false;
  for (;;) {
    const auto l = slow.line(5000ms);
    if (!l) {
      eof = slow.at_eof();
      break;
    }
    ++replies;
  }
  EXPECT_TRUE(eof) << "the server closed the connection";
  EXPECT_LT(replies, n) << "not every reply was queued for a client that did not read";
  EXPECT_NE(log_text().find("reads too slowly; dropped"), std::string::npos) << log_text();
  EXPECT_TRUE(ok(other.ask(cmd("status"))));
}

}  // namespace
}  // namespace rig
