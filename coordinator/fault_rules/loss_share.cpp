#include "coordinator/fault_rules/loss_share.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace concord::coordinator {

LossShare::LossShare(double mpc_rate)
    : lost_(static_cast<std::size_t>(std::max(1.0, std::round(kWindow * mpc_rate))), false) {}

bool LossShare::end_tick() {
  if (filled_ == lost_.size()) {
    lost_in_window_ -= lost_[next_] ? 1 : 0;
  } else {
    ++filled_;
  }
  lost_[next_] = lost_this_tick_;
  lost_in_window_ += lost_this_tick_ ? 1 : 0;
  next_ = (next_ + 1) % lost_.size();
  lost_this_tick_ = false;
  return static_cast<double>(lost_in_window_) > kShare * static_cast<double>(lost_.size());
}

std::string LossShare::why() const {
  char text[160];
  std::snprintf(text, sizeof text,
                "answers lost in %zu of the last %zu ticks (more than %.0f %%): the links lose "
                "too much to control the robot",
                lost_in_window_, lost_.size(), 100 * kShare);
  return text;
}

}  // namespace concord::coordinator
