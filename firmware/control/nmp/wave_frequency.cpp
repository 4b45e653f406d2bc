#include "control/nmp/wave_frequency.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace divepilot::control {

using core::DesignError;
using core::DesignStatus;

DesignStatus WaveFrequencyEstimator::init(const WaveFrequencyParams& p, double period_s) noexcept {
  if (!(period_s > 0.0) || !(p.min_rad_s > 0.0) || !(p.max_rad_s > p.min_rad_s) || !std::isfinite(p.max_rad_s) ||
      !(p.min_amplitude > 0.0) || !(p.highpass_s > 0.0) || !(p.lowpass_s > 0.0) || !(p.rms_s > 0.0) ||
      !std::isfinite(p.highpass_s + p.lowpass_s + p.rms_s + p.min_amplitude) || p.periods < 2 ||
      p.periods > kMaxPeriods) {
    return DesignStatus::failure(DesignError::bad_argument, "wave frequency: bad band, amplitude, time constants or count");
  }
  WaveFrequencyEstimator d;
  d.p_ = p;
  d.dt_ = period_s;
  // y(k) = a (y(k-1) + x(k) - x(k-1)): a first-order high-pass with its pole at e^(-T/τ) (its step
  // response a^(k+1) is e^(-t/τ) at t = (k+1) T, not at kT: close enough for a band edge).
  d.hp_a_ = std::exp(-period_s / p.highpass_s);
  d.lp_c_ = 1.0 - std::exp(-period_s / p.lowpass_s);
  d.ms_b_ = 1.0 - std::exp(-period_s / p.rms_s);
  *this = d;
  return DesignStatus::success();
}

void WaveFrequencyEstimator::reset() noexcept {
  const WaveFrequencyParams p = p_;
  const double dt = dt_, a = hp_a_, c = lp_c_, b = ms_b_;
  *this = WaveFrequencyEstimator{};
  p_ = p;
  dt_ = dt;
  hp_a_ = a;
  lp_c_ = c;
  ms_b_ = b;
}

void WaveFrequencyEstimator::update(double x) noexcept {
  since_s_ += dt_;
  if (!std::isfinite(x)) return;
  if (!primed_) {
    x_prev_ = x;
    primed_ = true;
    return;
  }
  y_ = hp_a_ * (y_ + x - x_prev_);
  x_prev_ = x;
  z_ += lp_c_ * (y_ - z_);
  ms_ += ms_b_ * (z_ * z_ - ms_);
  amplitude_ = std::sqrt(2.0 * ms_);
  const double h = amplitude_ / 3.0;
  const int side = z_ > h ? 1 : (z_ < -h ? -1 : 0);
  if (side != 0 && side != side_) {
    if (side_ == -1 && side == 1) {
      // An upward crossing: the first only starts the clock.
      if (crossed_once_) {
        periods_[static_cast<std::size_t>(next_)] = since_s_;
        next_ = (next_ + 1) % kMaxPeriods;
        count_ = std::min(count_ + 1, kMaxPeriods);
      }
      crossed_once_ = true;
      since_s_ = 0.0;
    }
    side_ = side;
  }
  judge();
}

// The mean of the last n periods and whether each lies within ±25 % of it.
WaveFrequencyEstimator::Mean WaveFrequencyEstimator::last(int n) const noexcept {
  Mean m;
  for (int i = 1; i <= n; ++i) m.s += periods_[static_cast<std::size_t>((next_ - i + kMaxPeriods) % kMaxPeriods)];
  m.s /= n;
  for (int i = 1; i <= n; ++i) {
    const double t = periods_[static_cast<std::size_t>((next_ - i + kMaxPeriods) % kMaxPeriods)];
    m.agree = m.agree && std::fabs(t - m.s) <= 0.25 * m.s;
  }
  return m;
}

void WaveFrequencyEstimator::judge() noexcept {
  const double floor = valid_ ? 0.5 * p_.min_amplitude : p_.min_amplitude;
  // A crossing overdue by more than the longest period of the band: no sinusoid now.
  bool ok = amplitude_ >= floor && since_s_ <= 1.25 * 2.0 * std::numbers::pi / p_.min_rad_s;
  double period = 0.0;
  if (!valid_) {
    // Coming on: the last `periods` agree.
    const Mean m = count_ >= p_.periods ? last(p_.periods) : Mean{0.0, false};
    ok = ok && m.agree;
    period = m.s;
  } else if (ok) {
    // On: the sea is still there; the estimate is refined over every stored period that agrees
    // with the one in force (an odd one, from a manoeuvre or the servocompensator's own transient,
    // is left out rather than switching the servocompensator off).
    const double now = 2.0 * std::numbers::pi / omega_;
    int n = 0;
    for (int i = 0; i < count_; ++i) {
      const double t = periods_[static_cast<std::size_t>(i)];
      if (std::fabs(t - now) <= 0.25 * now) {
        period += t;
        ++n;
      }
    }
    period = n > 0 ? period / n : now;
  }
  const double w = period > 0.0 ? 2.0 * std::numbers::pi / period : 0.0;
  ok = ok && w >= p_.min_rad_s && w <= p_.max_rad_s;
  valid_ = ok;
  if (ok) omega_ = w;
}

}  // namespace divepilot::control
