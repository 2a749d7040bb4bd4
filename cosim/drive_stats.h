#pragma once
namespace standoff::cosim {

// Counts stop episodes with hysteresis, so that creeping in a queue is one stop, not many.
class StopCounter {
 public:
  void add(double speed) {
    if (moving_ && speed < 0.5) {
      moving_ = false;
      ++stops_;
    } else if (!moving_ && speed > 2.0) {
      moving_ = true;
    }
  }
  int stops() const { return stops_; }

 private:
  bool moving_ = true;
  int stops_ = 0;
};

}  // namespace standoff::cosim
