#pragma once
// Full-order Luenberger observer on the 4-state model [w, q, theta, z] (model/heave_pitch_model):
// the heave velocity w is estimated too, and the pitch a depth-only observer infers includes the
// heave-pitch coupling the 3-state observer (luenberger_observer.hpp) drops.
//
// Same structure as the 3-state observer (Cristi1990 sec. V, current-estimator form): the measured
// channels among q, theta, z form one weighted innovation y_c = c_c x, all four poles are placed on
// (Ad, c_c) by duality (prediction gain Lp at e^(p_i T), M = Ad^-1 Lp). A depth-only twin, designed
// for the same poles, takes over while the attitude is invalid (a lost gyro): depth alone keeps the
// 4-state model observable. Hand-over is exact (the incoming observer continues from the outgoing
// one's prediction). The first update initialises the estimate from the measurements (w = 0,
// unmeasured q, theta = 0), so there is no start-up transient from a zero state.
//
// A fifth state, a constant offset d on the plane (x' = A x + b (delta + d), d' = 0), makes the
// estimates unbiased on a vehicle that is not trimmed neutral. Without it the plane the vehicle
// holds its depth with is read as a pitch moment the model does not expect: on Yang2016's REMUS
// (9 N buoyant, +-30 % coefficients, yang2016-step-10-15m-raw.toml) the trim plane of -8 deg gave
// a pitch estimate of 75 to 90 deg from depth alone (1.58 rad at worst) while the vehicle flew
// within 20 deg of level; with the offset state the worst is 0.76 rad, in the transient of the
// raw step, and 7 deg in the steady state (what remains is the perturbed coefficients, which no
// single offset absorbs). Its pole is configured beside the four of the vehicle's states (the
// offset is learnt with that time constant).
//
// Without the measurements it corrects on (depth lost), the observer predicts on the model alone
// for at most `max_coast_cycles`, then holds its estimate and re-initialises from the next
// measurements. The model is open-loop unstable for a real vehicle (REMUS 100 at 1.54 m/s: a pitch
// pair at 0.39 +- 0.39j 1/s, doubling in 1.8 s), so an unbounded coast diverges: on the shipped
// depth-loss scenarios the pitch estimate reached 1e8 rad before this bound.

#include <array>

#include <Eigen/Core>

#include "core/design_status.hpp"
#include "core/poles.hpp"
#include "model/heave_pitch_model.hpp"

namespace divepilot::control {

struct FullOrderChannels {
  bool pitch_rate{false};
  bool pitch{false};
  bool depth{true};
  std::array<double, 3> weights{1.0, 1.0, 1.0};  // innovation weights of q, theta, z
};

// The observer's state: the model's [w, q, theta, z] and the plane offset d (rad).
inline constexpr int kObserverStates = 5;
inline constexpr int kPlaneOffset = 4;
using ObserverMatrix = Eigen::Matrix<double, kObserverStates, kObserverStates>;
using ObserverVector = Eigen::Matrix<double, kObserverStates, 1>;
using ObserverRow = Eigen::Matrix<double, 1, kObserverStates>;

struct FullOrderDesign {
  ObserverMatrix ad;   // [[Ad, bd], [0, 1]]: the model discretised (ZOH), d held
  ObserverVector bd;   // [bd; 0]
  ObserverRow c;       // combined output row (zero for w, d and unmeasured channels)
  ObserverVector lp;   // eig(Ad - lp c) = e^(p_i T)
  ObserverVector m;    // Ad^-1 lp
  double period_s{0.0};
};

// The depth-only observer's gain from a steady-state Kalman filter instead of placed poles: with
// depth alone, the pitch is a second derivative of a noisy, quantised signal, and poles fast
// enough for the lag are too fast for the noise (faults/gyro-loss-120s.toml: no one pole set kept
// every random seed within the band; that scenario has the sweep). The
// filter weighs the two from the noise the vehicle has: continuous white accelerations on w and q
// (the forces and moments the linear model misses) and a random walk of the plane offset, against
// the depth's noise per observer cycle. A depth sensor slower than the cycle, its sample held k
// cycles, counts as sd sqrt(k): the same noise power per unit time (REMUS: 0.02 m at 10 Hz in a
// 50 Hz cycle, with its 1 cm quantum, sqrt((0.02^2 + 0.01^2/12) * 5) = 0.045 m).
struct DepthOnlyKalman {
  bool enabled{false};
  // Only while the attitude is invalid: a configured observer on depth alone keeps its placed
  // poles while the gyro is valid (then only its heave and offset are flown) and switches to the
  // Kalman gain without it (observer.depth_only_gain = "kalman_without_gyro").
  bool gyro_lost_only{false};
  double depth_sd_m{0.045};             // the depth's noise, sd per observer cycle
  double heave_accel_m_s2{0.05};        // w' white noise, m/s^2 per sqrt(Hz)
  double pitch_accel_rad_s2{0.3};       // q' white noise, rad/s^2 per sqrt(Hz)
  double offset_drift_rad{0.003};       // d' white noise, rad per sqrt(s) (> 0: d must stay observable)
  [[nodiscard]] bool valid() const noexcept;
};

// `continuous_poles`: the four of the vehicle's states; `offset_pole`: the plane offset's (< 0).
[[nodiscard]] core::DesignStatus design_full_order_observer(const model::HeavePitchModel& model,
                                                            const FullOrderChannels& channels,
                                                            const core::Poles<4>& continuous_poles,
                                                            double offset_pole, double period_s,
                                                            FullOrderDesign& out) noexcept;

// The depth-only design (c = e_z) with the steady-state Kalman gain: P from the DARE of the dual
// (Ad^T, c^T) with Q = diag(heave^2, pitch^2, 0, 0, drift^2) T (the continuous intensities over a
// cycle, first order in T: at |p| T < 0.1 the higher terms are under 10 % of these guesses'
// own precision), R = depth_sd^2; lp = Ad P c^T / (c P c^T + R), m = Ad^-1 lp = P c^T / (...).
// Design time only: the Riccati solver allocates (core/riccati.hpp). `p` gets the prior
// covariance when given.
[[nodiscard]] core::DesignStatus design_depth_only_kalman(const model::HeavePitchModel& model, const DepthOnlyKalman& k,
                                                          double period_s, FullOrderDesign& out,
                                                          ObserverMatrix* p = nullptr);

class FullOrderObserver {
 public:
  /// Designs the configured observer and, when it measures q or theta, its depth-only twin. With
  /// `kalman.enabled` the observer that runs on depth alone (the configured one when it measures
  /// only z, else the twin) takes the Kalman gain; the poles design the others. With
  /// `kalman.gyro_lost_only` too, a configured observer on depth alone keeps its poles and gets a
  /// Kalman twin for the cycles without a valid attitude.
  [[nodiscard]] core::DesignStatus init(const model::HeavePitchModel& model, const FullOrderChannels& channels,
                                        const core::Poles<4>& continuous_poles, double offset_pole,
                                        double period_s, int max_coast_cycles, const DepthOnlyKalman& kalman = {});

  /// y = [q, theta, z] (NaN where invalid this cycle); `attitude_valid` false runs the depth-only
  /// twin. Returns [w, q, theta, z]. A non-finite measured channel skips the correction
  /// (prediction only, for at most max_coast_cycles in a row; then the estimate is held).
  model::HeavePitchVector update(double q, double theta, double z, double previous_delta,
                                 bool attitude_valid) noexcept;

  [[nodiscard]] model::HeavePitchVector estimate() const noexcept { return x_hat_.head<4>(); }
  /// The plane offset d the vehicle's trim asks for, rad (the plane the model needs beyond δ).
  [[nodiscard]] double plane_offset() const noexcept { return x_hat_(kPlaneOffset); }
  [[nodiscard]] bool on_depth_only() const noexcept { return on_twin_; }
  [[nodiscard]] bool holding() const noexcept { return coasting_ > max_coast_cycles_; }
  [[nodiscard]] const FullOrderDesign& design() const noexcept { return configured_; }
  [[nodiscard]] const FullOrderDesign& depth_only_design() const noexcept { return twin_; }

 private:
  FullOrderDesign configured_{};
  FullOrderDesign twin_{};
  bool has_twin_{false};
  bool on_twin_{false};
  bool started_{false};
  int max_coast_cycles_{0};
  int coasting_{0};  // updates in a row without the measurements
  ObserverVector x_hat_{ObserverVector::Zero()};
};

}  // namespace divepilot::control
