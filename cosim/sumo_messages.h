#pragma once
// SUMO's own reason for a failure, as one line. libsumo often throws a bare "Process Error" and
// writes the real reason ("Error: ...") to std::cerr (and to a --log file that is only flushed
// when the simulation closes); SumoErrorCapture collects those lines while SUMO is called, and
// sumoReason() turns them, or the exception's text, into one quotable line.
#include <iostream>
#include <sstream>
#include <string>

namespace standoff::cosim {

// While alive, whatever SUMO writes to std::cerr goes to text() instead of the terminal, so that
// a failure is one message line from us that quotes SUMO, not SUMO's lines besides ours. Unless
// discard() was called (the text was quoted), the text is passed on to std::cerr at the end:
// nothing SUMO says is lost. Not thread-safe (std::cerr is global), which is fine: libsumo runs
// one simulation per process.
class SumoErrorCapture {
 public:
  SumoErrorCapture() : previous_(std::cerr.rdbuf(buffer_.rdbuf())) {}
  ~SumoErrorCapture() {
    std::cerr.rdbuf(previous_);
    if (!discarded_) std::cerr << buffer_.str() << std::flush;
  }
  SumoErrorCapture(const SumoErrorCapture&) = delete;
  SumoErrorCapture& operator=(const SumoErrorCapture&) = delete;
  std::string text() const { return buffer_.str(); }
  void discard() { discarded_ = true; }

 private:
  std::ostringstream buffer_;
  std::streambuf* previous_;
  bool discarded_ = false;
};

// One line: SUMO's first "Error:" message in `sumo_output` (its indented continuation lines, such
// as " In file ...", joined with spaces), followed by "(and N more SUMO errors)" if there are
// more; without any, the exception text `what`, prefixed "Error: " as SUMO writes it.
std::string sumoReason(const std::string& sumo_output, const std::string& what);

}  // namespace standoff::cosim
