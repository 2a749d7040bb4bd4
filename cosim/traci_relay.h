#pragma once
// A TCP relay between libtraci and a SUMO server that guards libtraci from a hostile peer.
//
// libtraci trusts its peer: a zero-length TraCI message aborts the process, a huge length prefix
// makes it allocate gigabytes, and a peer that never answers blocks it forever (it has no
// timeouts). So we connect to the server ourselves (with a connect timeout), listen on an
// ephemeral loopback port, point libtraci at that port, and forward bytes both ways in a thread,
// checking the framing of every message the server sends. On a bad frame, a silent server or a
// closed connection the relay ends libtraci's side of the connection, so libtraci throws an
// ordinary exception, and remembers why; the caller reports that reason.
#include <atomic>
#include <mutex>
#include <string>
#include <thread>

namespace standoff::cosim {

struct TraciRelayLimits {
  double connect_timeout_s = 10;       // to reach the server
  double first_answer_timeout_s = 15;  // from libtraci's first request to the server's answer
  // After the handshake: the longest the server may stay silent while libtraci waits for an
  // answer (0 = forever). Generous, since with several clients a step legitimately waits for
  // the others; past it the run fails instead of hanging.
  double answer_timeout_s = 60;
  uint32_t max_message_bytes = 64u << 20;
};

class TraciRelay {
 public:
  // Connects to host:port and starts listening for libtraci. Throws std::runtime_error with the
  // reason if the server cannot be reached.
  TraciRelay(const std::string& host, int port, TraciRelayLimits limits = {});
  ~TraciRelay();
  TraciRelay(const TraciRelay&) = delete;
  TraciRelay& operator=(const TraciRelay&) = delete;

  // The loopback port libtraci must connect to.
  int localPort() const { return local_port_; }
  // Why the relay ended the connection ("" while it is healthy), e.g. "received a zero-length
  // TraCI message" or "the server closed the connection".
  std::string failure() const;
  // True once the relay has ended the connection because the server broke the protocol or went
  // silent during the handshake (as opposed to the server closing the connection).
  bool peerMisbehaved() const { return misbehaved_; }
  // True once the relay has ended the connection because the server, after answering before,
  // left a request unanswered for longer than answer_timeout_s.
  bool answerTimedOut() const { return answer_timed_out_; }
  // Ends the connection now (after a failure): libtraci's next read sees end-of-file, so its
  // farewell to a peer that no longer answers cannot block.
  void disconnect(const std::string& reason) { fail(reason, false); }

 private:
  void run();
  void forward();
  void fail(const std::string& reason, bool misbehaved);

  TraciRelayLimits limits_;
  int server_fd_ = -1;
  int listen_fd_ = -1;
  std::atomic<int> client_fd_{-1};  // set by the relay thread, read by disconnect()
  int wake_fds_[2] = {-1, -1};      // a pipe that stops the thread
  int local_port_ = 0;
  mutable std::mutex mutex_;
  std::string failure_;
  std::atomic<bool> misbehaved_{false};
  std::atomic<bool> answer_timed_out_{false};
  std::thread thread_;
};

}  // namespace standoff::cosim
