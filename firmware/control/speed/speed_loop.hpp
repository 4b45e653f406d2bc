#pragma once
// Surge speed on the thruster (Jia2012, sec. 2: the shaft T_M N' + N = K_M N_r drives the surge):
// a PI on the speed error around the steady-speed feedforward N = u_d / k (U = k N at steady
// speed, guidance.speed_per_rpm_m_s), with the integral held while the command is at an rpm limit
// and pushing further into it (anti-windup), and a bumpless start from the rpm flown.
//
// Design (the REMUS numbers in sil/scenarios/remus100-speed.autopilot.toml): about u0 the surge
// (m - X_u') u' = X_uu u|u| + X_prop N|N| is u' = (k N - u) / tau with tau = (m - X_u') / (2 |X_uu| u0),
// so the plant from the commanded rpm is k / ((tau s + 1)(T_M s + 1)). ki = kp / tau cancels the
// surge pole, leaving T_M s^2 + s + k kp / tau: kp = wn^2 T_M tau / k places it at wn (zeta =
// 1 / (2 wn T_M)). Allocation-free, bounded time.
// Proportional on b u_d - u (setpoint_weight b): see SpeedLoopParams.

namespace divepilot::control {

struct SpeedLoopParams {
  double kp_rpm_s_per_m{0.0};   // rpm per m/s of speed error
  double ki_rpm_per_m{0.0};     // rpm per metre of integrated speed error
  // b of the proportional term kp (b u_d - u) (Astrom & Hagglund's set-point weight): the
  // feedforward already carries a set-point step, so b = 1 counts it twice (22 % overshoot on the
  // linear surge above), b = 0.5 none; the integral always acts on u_d - u.
  double setpoint_weight{1.0};
  double speed_per_rpm_m_s{0.0};  // k: the feedforward u_d / k; > 0
  double rpm_min{0.0};
  double rpm_max{1500.0};
};

class SpeedLoop {
 public:
  /// False when the parameters cannot make a loop (k <= 0, a negative gain, rpm_min >= rpm_max,
  /// anything non-finite); the loop then commands nothing (step returns NaN).
  [[nodiscard]] bool init(const SpeedLoopParams& p) noexcept;

  /// The rpm command for the speed set point `target_m_s` with `speed_m_s` measured (NaN: the
  /// feedforward and the integral's term as it stands, no proportional, the integral held),
  /// within [rpm_min, rpm_max].
  double step(double target_m_s, double speed_m_s, double dt_s) noexcept;

  /// Start afresh flying `rpm_now`: the integral is set so that the next step at this error
  /// commands it (held within the limits).
  void reset(double target_m_s, double speed_m_s, double rpm_now) noexcept;

  [[nodiscard]] double integral_m() const noexcept { return integral_; }
  [[nodiscard]] bool limited() const noexcept { return limited_; }

 private:
  [[nodiscard]] double feedforward(double target_m_s) const noexcept { return target_m_s / p_.speed_per_rpm_m_s; }

  SpeedLoopParams p_{};
  bool ok_{false};
  double integral_{0.0};
  bool limited_{false};
};

}  // namespace divepilot::control
