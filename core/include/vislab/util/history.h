#pragma once
#include <cstddef>
#include <vector>

namespace vislab {

// Undo/redo over snapshots of a settings value T (copyable, equality-comparable). The owner calls
// record() with the current value whenever an edit is complete (e.g. when no mouse button is held):
// a value equal to the newest snapshot is not recorded, so a drag that lasts many frames is one step.
template <typename T>
class History {
 public:
  explicit History(size_t limit = 200) : limit_(limit) {}
  // Records the value as the newest state (drops the redo branch).
  void record(const T& v) {
    if (!states_.empty() && states_[pos_] == v) return;
    if (!states_.empty()) states_.resize(pos_ + 1);
    states_.push_back(v);
    if (states_.size() > limit_) states_.erase(states_.begin());
    pos_ = states_.size() - 1;
  }
  bool canUndo() const { return !states_.empty() && pos_ > 0; }
  bool canRedo() const { return pos_ + 1 < states_.size(); }
  // The state before the current one (or the current one when there is none).
  const T& undo() {
    if (canUndo()) --pos_;
    return states_[pos_];
  }
  const T& redo() {
    if (canRedo()) ++pos_;
    return states_[pos_];
  }
  size_t size() const { return states_.size(); }

 private:
  size_t limit_;
  std::vector<T> states_;
  size_t pos_ = 0;
};

}  // namespace vislab
