#pragma once
// Rate-of-change gate with a reference that only plausible samples move. SignalMonitor's rate
// check compares each sample with the one before, so after a 5 m spike the genuine sample that
// follows is a 5 m "jump" back; here the reference is the last ACCEPTED sample and the allowed
// change grows with the time since it (max_rate * (t - t_ref) + allowance). A spike is rejected
// for as long as it lasts and the next genuine sample passes; a real, persistent step (a bias
// change) is accepted once the vehicle could physically have got there, so the gate cannot lock
// out a sensor for ever.

namespace divepilot::safety {

class JumpGate {
 public:
  /// max_rate_per_s <= 0: no sample is ever a jump.
  JumpGate(double max_rate_per_s, double allowance) noexcept
      : max_rate_per_s_(max_rate_per_s), allowance_(allowance) {}

  /// Whether a fresh, finite sample is further from the reference than physics allows. No side
  /// effect: the caller decides with accept() whether the sample becomes the reference.
  [[nodiscard]] bool is_jump(double value, double stamp_s) const noexcept;
  /// Make a sample the reference (one that passed is_jump() and the other checks).
  void accept(double value, double stamp_s) noexcept;
  void reset() noexcept { have_reference_ = false; }

  [[nodiscard]] bool has_reference() const noexcept { return have_reference_; }
  [[nodiscard]] double reference() const noexcept { return reference_; }

 private:
  double max_rate_per_s_;
  double allowance_;
  double reference_{0.0};
  double reference_stamp_s_{0.0};
  bool have_reference_{false};
};

}  // namespace divepilot::safety
