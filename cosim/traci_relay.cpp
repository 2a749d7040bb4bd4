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
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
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

std::chrono::milliseconds durationMs(double seconds) {
  return std::chrono::milliseconds(static_cast<long long>(seconds * 1000));
}

bool readable(const pollfd& p) { return p.revents & (POLLIN | POLLHUP | POLLERR); }

// Cuts the server's byte stream into TraCI messages (a 4-byte big-endian length that counts
// itself, then the body) and refuses a length libtraci would choke on, before libtraci sees it.
// A message may arrive split anywhere, even inside its length prefix, so the state carries over
// from one chunk to the next.
class AnswerFraming {
 public:
  explicit AnswerFraming(uint32_t max_message_bytes) : max_message_bytes_(max_message_bytes) {}

  // Appends to `out` the bytes of data[0, n) that passed; returns why the first bad message is
  // refused ("" when all passed). The bytes before a bad message are in `out`.
  std::string pass(const char* data, size_t n, std::string& out) {
    size_t at = 0;
    while (at < n) {
      if (body_remaining_ == 0) {
        header_[header_bytes_++] = data[at++];
        if (header_bytes_ < 4) continue;
        header_bytes_ = 0;
        const uint32_t length = announcedLength();
        if (std::string bad = refusal(length); !bad.empty()) return bad;
        out.append(header_, 4);
        body_remaining_ = length - 4;
        continue;
      }
      const size_t chunk = static_cast<size_t>(std::min<uint64_t>(body_remaining_, n - at));
      out.append(data + at, chunk);
      at += chunk;
      body_remaining_ -= chunk;
    }
    return "";
  }

  // True when the bytes passed so far end exactly where a message ends.
  bool atMessageBoundary() const { return body_remaining_ == 0 && header_bytes_ == 0; }

 private:
  uint32_t announcedLength() const {
    uint32_t length = 0;
    for (char c : header_) length = (length << 8) | static_cast<unsigned char>(c);
    return length;
  }

  std::string refusal(uint32_t length) const {
    if (length == 0) return "received a zero-length TraCI message";
    if (length < kSmallestAnswerBytes)
      return "received a TraCI message of " + bytesText(length) + ", shorter than any valid answer";
    if (length > max_message_bytes_)
      return "announced a TraCI message of " + bytesText(length) + ", more than the " +
             std::to_string(max_message_bytes_ >> 20) + " MiB limit";
    return "";
  }

  uint32_t max_message_bytes_;
  char header_[4] = {};
  size_t header_bytes_ = 0;      // of the current message's length prefix
  uint64_t body_remaining_ = 0;  // of the current message, after its prefix
};

// Why an exchange ended: a failure to report, or quietly ("": stopped, or libtraci hung up).
struct Ending {
  std::string failure;
  bool misbehaved = false;        // the server broke the protocol or ignored the handshake
  bool answer_timed_out = false;  // the server left a request unanswered past answer_timeout_s
};

// Forwards bytes both ways between libtraci (client) and the server until one side ends, the
// server misbehaves or goes silent, or the wake pipe stops it.
class Exchange {
 public:
  Exchange(int client_fd, int server_fd, int wake_fd, const TraciRelayLimits& limits)
      : limits_(limits),
        framing_(limits.max_message_bytes),
        buffer_(64 * 1024),
        polled_{{client_fd, POLLIN, 0}, {server_fd, POLLIN, 0}, {wake_fd, POLLIN, 0}} {}

  Ending run() {
    while (true) {
      const int ready = ::poll(polled_, 3, pollTimeoutMs());
      if (ready < 0 && errno == EINTR) continue;
      if (ready < 0) return {std::string("relay poll failed: ") + std::strerror(errno)};
      if (polled_[kWake].revents & POLLIN) return {};
      if (ready == 0) return silence();
      if (readable(polled_[kClient]))
        if (std::optional<Ending> end = relayRequest()) return *end;
      if (readable(polled_[kServer]))
        if (std::optional<Ending> end = relayAnswer()) return *end;
    }
  }

 private:
  enum Polled { kClient, kServer, kWake };

  int clientFd() const { return polled_[kClient].fd; }
  int serverFd() const { return polled_[kServer].fd; }

  // libtraci is synchronous: after it sends a request it waits for the whole answer. While it
  // waits, the server must send something before answer_deadline_ (the handshake has its own
  // limit); otherwise the poll may wait forever.
  int pollTimeoutMs() const {
    const bool bounded = waiting_ && (!answered_ || limits_.answer_timeout_s > 0);
    return bounded ? pollMs(answer_deadline_) : -1;
  }

  // The poll timed out while libtraci waited for an answer.
  Ending silence() const {
    char text[128];
    if (!answered_) {
      std::snprintf(text, sizeof text, "no answer from a SUMO server within %g s",
                    limits_.first_answer_timeout_s);
      return {text, true};
    }
    std::snprintf(text, sizeof text, "the server stopped answering: no answer within %g s",
                  limits_.answer_timeout_s);
    return {text, false, true};
  }

  // libtraci -> server, unchecked: libtraci is ours. Starts the answer clock of a new request.
  std::optional<Ending> relayRequest() {
    const ssize_t n = ::recv(clientFd(), buffer_.data(), buffer_.size(), 0);
    if (n <= 0) {
      // libtraci closed its side: pass the end on to the server and stop.
      ::shutdown(serverFd(), SHUT_WR);
      return Ending{};
    }
    if (!waiting_) {
      waiting_ = true;
      answer_deadline_ = Clock::now() + durationMs(answered_ ? limits_.answer_timeout_s
                                                             : limits_.first_answer_timeout_s);
    }
    if (!sendAll(serverFd(), buffer_.data(), static_cast<size_t>(n)))
      return Ending{"the server closed the connection"};
    return std::nullopt;
  }

  // Server -> libtraci, each message's length checked by the framing.
  std::optional<Ending> relayAnswer() {
    const ssize_t got = ::recv(serverFd(), buffer_.data(), buffer_.size(), 0);
    if (got <= 0)
      return answered_
                 ? Ending{"the server closed the connection"}
                 : Ending{"the peer closed the connection without answering the handshake", true};
    answered_ = true;
    // A slow answer that keeps arriving is not a silent server: each chunk renews the limit.
    answer_deadline_ = Clock::now() + durationMs(limits_.answer_timeout_s);
    // What passed the checks goes to libtraci in one write: a header sent apart from its body
    // would wake libtraci twice per message.
    std::string out;
    out.reserve(static_cast<size_t>(got) + 4);
    const std::string bad = framing_.pass(buffer_.data(), static_cast<size_t>(got), out);
    if (!bad.empty()) {
      sendAll(clientFd(), out.data(), out.size());
      return Ending{bad, true};
    }
    if (!sendAll(clientFd(), out.data(), out.size())) return Ending{};
    if (framing_.atMessageBoundary()) waiting_ = false;  // the answer is complete
    return std::nullopt;
  }

  const TraciRelayLimits& limits_;
  AnswerFraming framing_;
  std::vector<char> buffer_;
  pollfd polled_[3];
  bool answered_ = false;  // the server has sent at least one byte
  bool waiting_ = false;   // from a request until the server's bytes end on a message boundary
  Clock::time_point answer_deadline_{};
};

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
  const Ending end = Exchange(client_fd_, server_fd_, wake_fds_[0], limits_).run();
  if (end.answer_timed_out) answer_timed_out_ = true;
  if (!end.failure.empty()) fail(end.failure, end.misbehaved);
}

}  // namespace standoff::cosim
