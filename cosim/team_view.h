#pragma once
// What one agent believes its team to be. There is no oracle: a partner is taken as lost only
// when its newest message is more than timeout_steps old (messages carry the step they were sent
// at), and is taken back as soon as a newer message arrives. The agent spaces itself over the
// slots it believes alive, in slot order: 2 pi / n to its two neighbours, antipodal for a pair,
// and no phase to keep at all when it hears nobody.
#include <optional>
#include <vector>

namespace standoff::cosim {

class TeamView {
 public:
  TeamView(int self, int team_size, int timeout_steps);

  // A message that `sender` sent at `sent_step` has arrived.
  void heard(int sender, int sent_step);
  // Re-evaluates who is alive at `step`; the queries below answer for the last update.
  void update(int step);

  int self() const { return self_; }
  bool alive(int slot) const { return alive_[slot]; }  // self is always alive
  int size() const { return size_; }                   // alive slots, self included
  // Steps since the newest message of `slot` was sent (since step 0 when never heard: the team
  // starts complete); 0 for self.
  int ageSteps(int slot) const { return age_[slot]; }
  // The next alive slot counter-clockwise, or -1 when alone.
  int ccwNeighbour() const { return ccw_; }
  // Desired theta_partner - theta_self for a partner with a phase term, nothing for the others.
  std::optional<double> desiredOffset(int partner) const;
  double desiredGap() const;  // 2 pi / size()

 private:
  int self_;
  int timeout_;
  std::vector<int> last_sent_;
  std::vector<int> age_;
  std::vector<bool> alive_;
  int size_;
  int ccw_ = -1, cw_ = -1;
};

}  // namespace standoff::cosim
