// The relay between libtraci and a TraCI server: it forwards well-formed messages untouched and
// ends the connection, with a reason, on a bad length prefix, a silent server or a closed one.
#include "cosim/traci_relay.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "support/loopback.h"

namespace standoff::cosim {
namespace {

// A one-connection server on loopback: `serve` gets the accepted socket.
class FakeServer {
 public:
  explicit FakeServer(std::function<void(int)> serve) {
    fd_ = test::listenOnLoopback(1, port_);
    EXPECT_GE(fd_, 0);
    thread_ = std::thread([this, serve] {
      const int c = ::accept(fd_, nullptr, nullptr);
      if (c < 0) return;
      serve(c);
      while (!done_) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      ::close(c);
    });
  }
  ~FakeServer() {
    done_ = true;
    ::shutdown(fd_, SHUT_RDWR);
    thread_.join();
    ::close(fd_);
  }
  int port() const { return port_; }

 private:
  int fd_ = -1;
  int port_ = 0;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

int connectTo(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = htons(static_cast<uint16_t>(port));
  EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  return fd;
}

// Everything the client receives until the relay ends the connection.
std::string receiveUntilClosed(int fd) {
  std::string got;
  char buffer[4096];
  while (true) {
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) return got;
    got.append(buffer, static_cast<size_t>(n));
  }
}

std::string message(const std::string& body) {
  const uint32_t length = htonl(static_cast<uint32_t>(body.size() + 4));
  return std::string(reinterpret_cast<const char*>(&length), 4) + body;
}

void sendAll(int fd, const std::string& bytes) {
  ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
}

TEST(TraciRelay, ForwardsWellFormedMessagesBothWays) {
  const std::string answer =
      message(std::string("\x07\x00\x00\x00\x00\x00\x00", 7)) + message(std::string(100000, 'x'));
  std::string request_seen;
  FakeServer server([&](int c) {
    char buffer[64];
    const ssize_t n = ::recv(c, buffer, sizeof buffer, 0);
    request_seen.assign(buffer, static_cast<size_t>(std::max<ssize_t>(n, 0)));
    sendAll(c, answer);
    ::shutdown(c, SHUT_WR);
  });
  TraciRelay relay("127.0.0.1", server.port());
  const int client = connectTo(relay.localPort());
  sendAll(client, "hello");
  EXPECT_EQ(receiveUntilClosed(client), answer);
  EXPECT_EQ(request_seen, "hello");
  EXPECT_EQ(relay.failure(), "the server closed the connection");
  EXPECT_FALSE(relay.peerMisbehaved());
  ::close(client);
}

TEST(TraciRelay, EndsTheConnectionOnAZeroLengthMessage) {
  const std::string good = message(std::string(7, '\0'));
  FakeServer server([&](int c) { sendAll(c, good + std::string(4, '\0') + "more"); });
  TraciRelay relay("127.0.0.1", server.port());
  const int client = connectTo(relay.localPort());
  sendAll(client, "q");
  EXPECT_EQ(receiveUntilClosed(client), good);  // the bad message is not passed on
  EXPECT_EQ(relay.failure(), "received a zero-length TraCI message");
  EXPECT_TRUE(relay.peerMisbehaved());
  ::close(client);
}

TEST(TraciRelay, EndsTheConnectionOnAMessageShorterThanAnyAnswer) {
  FakeServer server([&](int c) { sendAll(c, message("ab")); });
  TraciRelay relay("127.0.0.1", server.port());
  const int client = connectTo(relay.localPort());
  sendAll(client, "q");
  EXPECT_EQ(receiveUntilClosed(client), "");
  EXPECT_NE(relay.failure().find("6 bytes"), std::string::npos) << relay.failure();
  EXPECT_TRUE(relay.peerMisbehaved());
  ::close(client);
}

TEST(TraciRelay, EndsTheConnectionOnAMessageAboveTheCap) {
  FakeServer server([&](int c) { sendAll(c, std::string("\x00\x10\x00\x01", 4)); });
  TraciRelayLimits limits;
  limits.max_message_bytes = 1 << 20;
  TraciRelay relay("127.0.0.1", server.port(), limits);
  const int client = connectTo(relay.localPort());
  sendAll(client, "q");
  EXPECT_EQ(receiveUntilClosed(client), "");
  EXPECT_NE(relay.failure().find("1048577 bytes"), std::string::npos) << relay.failure();
  EXPECT_TRUE(relay.peerMisbehaved());
  ::close(client);
}

TEST(TraciRelay, AcceptsAMessageSplitAcrossManyWrites) {
  const std::string answer = message(std::string(20, 'y'));
  FakeServer server([&](int c) {
    for (char ch : answer) {
      sendAll(c, std::string(1, ch));
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ::shutdown(c, SHUT_WR);
  });
  TraciRelay relay("127.0.0.1", server.port());
  const int client = connectTo(relay.localPort());
  sendAll(client, "q");
  EXPECT_EQ(receiveUntilClosed(client), answer);
  EXPECT_FALSE(relay.peerMisbehaved());
  ::close(client);
}

TEST(TraciRelay, GivesUpOnAServerThatNeverAnswers) {
  FakeServer server([](int) {});
  TraciRelayLimits limits;
  limits.first_answer_timeout_s = 0.2;
  TraciRelay relay("127.0.0.1", server.port(), limits);
  const int client = connectTo(relay.localPort());
  sendAll(client, "q");
  EXPECT_EQ(receiveUntilClosed(client), "");  // ends instead of blocking forever
  EXPECT_EQ(relay.failure(), "no answer from a SUMO server within 0.2 s");
  EXPECT_TRUE(relay.peerMisbehaved());
  ::close(client);
}

TEST(TraciRelay, RefusesAPortNobodyListensOn) {
  int port = 0;
  {
    FakeServer server([](int) {});
    port = server.port();
  }
  EXPECT_THROW(TraciRelay("127.0.0.1", port), std::runtime_error);
}

}  // namespace
}  // namespace standoff::cosim
