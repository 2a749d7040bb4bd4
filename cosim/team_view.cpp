#include "cosim/team_view.h"

#include <algorithm>
#include <cmath>

namespace standoff::cosim {

TeamView::TeamView(int self, int team_size, int timeout_steps)
    : self_(self),
      timeout_(timeout_steps),
      last_sent_(team_size, 0),
      age_(team_size, 0),
      alive_(team_size, true),
      size_(team_size) {
  update(0);
}

void TeamView::heard(int sender, int sent_step) {
  last_sent_[sender] = std::max(last_sent_[sender], sent_step);
}

void TeamView::update(int step) {
  const int n = static_cast<int>(alive_.size());
  size_ = 0;
  for (int j = 0; j < n; ++j) {
    age_[j] = j == self_ ? 0 : std::max(0, step - last_sent_[j]);
    alive_[j] = age_[j] <= timeout_;
    size_ += alive_[j];
  }
  ccw_ = cw_ = -1;
  for (int k = 1; k < n && ccw_ < 0; ++k)
    if (alive_[(self_ + k) % n]) ccw_ = (self_ + k) % n;
  for (int k = 1; k < n && cw_ < 0; ++k)
    if (alive_[(self_ + n - k) % n]) cw_ = (self_ + n - k) % n;
}

std::optional<double> TeamView::desiredOffset(int partner) const {
  if (!alive_[partner] || partner == self_) return std::nullopt;
  if (size_ == 2) return M_PI;  // the paper's pair: antipodal
  if (partner == ccw_) return desiredGap();
  if (partner == cw_) return -desiredGap();
  return std::nullopt;  // not a neighbour: collision term only
}

double TeamView::desiredGap() const { return 2 * M_PI / size_; }

}  // namespace standoff::cosim
