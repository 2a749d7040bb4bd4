#include "cosim/traci_relay.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

namespace standoff::cosim {
namespace {

using Clock = std::chrono::steady_clock;

// Every TraCI answer holds at least the status of the command it answers: the 4-byte message
// length, then [length:ubyte][command:ubyte][result:ubyte][description:int-length string].
constexpr uint32_t kSmallestAnswerBytes = 4 + 1 + 1 + 1 + 4;

void setNoDelay(int fd) {
  // Without it, Nagle's algorithm and delayed ACKs add tens of milliseconds to each small
  // request/answer round trip through the relay.
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
}

bool sendAll(int fd, const char* data, size_t n) {
  while (n > 0) {
    const ssize_t sent = ::send(fd, data, n, MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent <= 0) return false;
    data += sent;
    n -= static_cast<size_t>(sent);
  }
  return true;
}

int pollMs(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>(left, 0, std::numeric_limits<int>::max()));
}

// A blocking TCP connection to host:port, established within timeout_s.
int connectWithTimeout(const std::string& host, int port, double timeout_s) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  if (const int rc = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &found); rc != 0)
    throw std::runtime_error(std::string("cannot resolve the host: ") + ::gai_strerror(rc));
  std::string last_error = "no address";
  int fd = -1;
  const auto deadline =
      Clock::now() + std::chrono::milliseconds(static_cast<long long>(timeout_s * 1000));
  for (addrinfo* a = found; a != nullptr && fd < 0; a = a->ai_next) {
    const int s = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (s < 0) continue;
    const int flags = ::fcntl(s, F_GETFL);
    ::fcntl(s, F_SETFL, flags | O_NONBLOCK);
    int err = 0;
    if (::connect(s, a->ai_addr, a->ai_addrlen) != 0) {
      err = errno;
      if (err == EINPROGRESS) {
        pollfd p{s, POLLOUT, 0};
        const int ready = ::poll(&p, 1, pollMs(deadline));
        socklen_t len = sizeof err;
        if (ready <= 0)
          err = ETIMEDOUT;
        else
          ::getsockopt(s, SOL_SOCKET, SO_ERROR, &err, &len);
      }
    }
    if (err == 0) {
      ::fcntl(s, F_SETFL, flags);
      fd = s;
    } else {
      last_error = std::strerror(err);
      ::close(s);
    }
  }
  ::freeaddrinfo(found);
  if (fd < 0) throw std::runtime_error(last_error);
  setNoDelay(fd);
  return fd;
}

std::string bytesText(uint32_t n) { return std::to_string(n) + " bytes"; }

}  // namespace

TraciRelay::TraciRelay(const std::string& host, int port, TraciRelayLimits limits)
    : limits_(limits) {
  server_fd_ = connectWithTimeout(host, port, limits_.connect_timeout_s);
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  if (listen_fd_ < 0 || ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(listen_fd_, 1) != 0 ||
      ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0 ||
      ::pipe2(wake_fds_, O_CLOEXEC) != 0) {
    const std::string why = std::strerror(errno);
    for (int fd : {server_fd_, listen_fd_, wake_fds_[0], wake_fds_[1]})
      if (fd >= 0) ::close(fd);
    throw std::runtime_error("cannot open a local relay port: " + why);
  }
  local_port_ = ntohs(addr.sin_port);
  thread_ = std::thread([this] { run(); });
}

TraciRelay::~TraciRelay() {
  const char stop = 1;
  [[maybe_unused]] const ssize_t n = ::write(wake_fds_[1], &stop, 1);
  thread_.join();
  for (int fd : {server_fd_, listen_fd_, client_fd_.load(), wake_fds_[0], wake_fds_[1]})
    if (fd >= 0) ::close(fd);
}

std::string TraciRelay::failure() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failure_;
}

void TraciRelay::fail(const std::string& reason, bool misbehaved) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (failure_.empty()) failure_ = reason;
  }
  if (misbehaved) misbehaved_ = true;
  // FIN to libtraci: its pending read returns end-of-file and it throws. Our descriptor stays
  // open until the relay is destroyed, so libtraci's farewell writes are not answered with a reset.
  if (const int client = client_fd_; client >= 0) ::shutdown(client, SHUT_WR);
  ::shutdown(server_fd_, SHUT_RDWR);
}

void TraciRelay::run() {
  // libtraci connects right after the relay is built; waiting longer means it never will.
  const auto deadline =
      Clock::now() +
      std::chrono::milliseconds(static_cast<long long>(limits_.first_answer_timeout_s * 1000));
  pollfd p[2] = {{listen_fd_, POLLIN, 0}, {wake_fds_[0], POLLIN, 0}};
  while (true) {
    const int ready = ::poll(p, 2, pollMs(deadline));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0 || (p[1].revents & POLLIN)) return;
    break;
  }
  client_fd_ = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (client_fd_ < 0) return;
  // disconnect() may have come before the connection.
  if (!failure().empty()) ::shutdown(client_fd_, SHUT_WR);
  setNoDelay(client_fd_);
  forward();
}

void TraciRelay::forward() {
  std::vector<char> buffer(64 * 1024);
  char header[4];
  size_t header_bytes = 0;      // of the current server message's length prefix
  uint64_t body_remaining = 0;  // of the current server message, after its prefix
  bool answered = false;        // the server has sent at least one byte
  // libtraci is synchronous: after it sends a request it waits for the whole answer. `waiting`
  // is true from a request until the server's bytes end on a message boundary; while it is, the
  // server must send something before `answer_deadline` (the handshake has its own limit).
  bool waiting = false;
  Clock::time_point answer_deadline{};
  const auto timeoutMs = [](double s) {
    return std::chrono::milliseconds(static_cast<long long>(s * 1000));
  };
  pollfd p[3] = {{client_fd_, POLLIN, 0}, {server_fd_, POLLIN, 0}, {wake_fds_[0], POLLIN, 0}};
  while (true) {
    const bool bounded = waiting && (!answered || limits_.answer_timeout_s > 0);
    const int ready = ::poll(p, 3, bounded ? pollMs(answer_deadline) : -1);
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) return fail(std::string("relay poll failed: ") + std::strerror(errno), false);
    if (p[2].revents & POLLIN) return;
    if (ready == 0) {
      char text[128];
      if (!answered) {
        std::snprintf(text, sizeof text, "no answer from a SUMO server within %g s",
                      limits_.first_answer_timeout_s);
        return fail(text, true);
      }
      std::snprintf(text, sizeof text, "the server stopped answering: no answer within %g s",
                    limits_.answer_timeout_s);
      answer_timed_out_ = true;
      return fail(text, false);
    }
    if (p[0].revents & (POLLIN | POLLHUP | POLLERR)) {
      const ssize_t n = ::recv(client_fd_, buffer.data(), buffer.size(), 0);
      if (n <= 0) {
        // libtraci closed its side: pass the end on to the server and stop.
        ::shutdown(server_fd_, SHUT_WR);
        p[0].fd = -1;
        return;
      }
      if (!waiting) {
        waiting = true;
        answer_deadline = Clock::now() + timeoutMs(answered ? limits_.answer_timeout_s
                                                            : limits_.first_answer_timeout_s);
      }
      if (!sendAll(server_fd_, buffer.data(), static_cast<size_t>(n)))
        return fail("the server closed the connection", false);
    }
    if (p[1].revents & (POLLIN | POLLHUP | POLLERR)) {
      const ssize_t got = ::recv(server_fd_, buffer.data(), buffer.size(), 0);
      if (got <= 0)
        return fail(answered ? "the server closed the connection"
                             : "the peer closed the connection without answering the handshake",
                    !answered);
      answered = true;
      // A slow answer that keeps arriving is not a silent server: each chunk renews the limit.
      answer_deadline = Clock::now() + timeoutMs(limits_.answer_timeout_s);
      // What passed the checks goes to libtraci in one write: a header sent apart from its body
      // would wake libtraci twice per message.
      std::string out;
      out.reserve(static_cast<size_t>(got) + 4);
      size_t at = 0;
      const size_t n = static_cast<size_t>(got);
      while (at < n) {
        if (body_remaining == 0) {
          header[header_bytes++] = buffer[at++];
          if (header_bytes < 4) continue;
          header_bytes = 0;
          uint32_t length = 0;
          for (char c : header) length = (length << 8) | static_cast<unsigned char>(c);
          std::string bad;
          if (length == 0)
            bad = "received a zero-length TraCI message";
          else if (length < kSmallestAnswerBytes)
            bad = "received a TraCI message of " + bytesText(length) +
                  ", shorter than any valid answer";
          else if (length > limits_.max_message_bytes)
            bad = "announced a TraCI message of " + bytesText(length) + ", more than the " +
                  std::to_string(limits_.max_message_bytes >> 20) + " MiB limit";
          if (!bad.empty()) {
            sendAll(client_fd_, out.data(), out.size());
            return fail(bad, true);
          }
          out.append(header, 4);
          body_remaining = length - 4;
          continue;
        }
        const size_t chunk = static_cast<size_t>(std::min<uint64_t>(body_remaining, n - at));
        out.append(buffer.data() + at, chunk);
        at += chunk;
        body_remaining -= chunk;
      }
      if (!sendAll(client_fd_, out.data(), out.size())) return;
      if (body_remaining == 0 && header_bytes == 0) waiting = false;  // the answer is complete
    }
  }
}

}  // namespace standoff::cosim
