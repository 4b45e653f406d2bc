#include "model/arx_model.hpp"

#include <cmath>
#include <limits>

namespace divepilot::model {

namespace {

using core::DesignError;
using core::DesignStatus;
using Complex = std::complex<double>;

// (s1 - s2) / (p1 - p2) with s = ln(p) / T, taking the limit 1/(T p) for coincident poles.
Complex log_divided_difference(Complex p1, Complex p2, double period_s) noexcept {
  const Complex d = p1 - p2;
  if (std::abs(d) <= 1e-9 * std::abs(p1)) return 1.0 / (period_s * 0.5 * (p1 + p2));
  return (std::log(p1) - std::log(p2)) / (period_s * d);
}

}  // namespace

ArxPoles arx_poles(const ArxModel& m) noexcept {
  ArxPoles r;
  const double disc = m.a1 * m.a1 + 4.0 * m.a2;
  if (disc >= 0.0) {
    const double root = std::sqrt(disc);
    r.p1 = 0.5 * (m.a1 + root);
    r.p2 = 0.5 * (m.a1 - root);
  } else {
    const double im = 0.5 * std::sqrt(-disc);
    r.p1 = Complex(0.5 * m.a1, im);
    r.p2 = Complex(0.5 * m.a1, -im);
    r.complex_pair = true;
  }
  return r;
}

double arx_zero(const ArxModel& m) noexcept {
  if (m.b1 == 0.0) return std::numeric_limits<double>::quiet_NaN();
  return -m.b2 / m.b1;
}

DesignStatus arx_to_continuous(const ArxModel& m, double period_s, double u0,
                               ContinuousFromArx& out) noexcept {
  if (!(period_s > 0.0)) return DesignStatus::failure(DesignError::bad_argument, "period must be > 0");
  if (!std::isfinite(m.a1) || !std::isfinite(m.a2) || !std::isfinite(m.b1) || !std::isfinite(m.b2)) {
    return DesignStatus::failure(DesignError::not_finite, "ARX parameter is not finite");
  }
  const ArxPoles p = arx_poles(m);
  if (!p.complex_pair && (p.p1.real() <= 0.0 || p.p2.real() <= 0.0)) {
    return DesignStatus::failure(DesignError::unstable_model,
                                 "ARX pole on the negative real axis: no continuous equivalent");
  }
  const Complex s1 = std::log(p.p1) / period_s;
  const Complex s2 = std::log(p.p2) / period_s;
  const double k = 0.5 * (m.b1 - m.b2);
  const Complex ratio = log_divided_difference(p.p1, p.p2, period_s);
  ContinuousFromArx r;
  r.model.a1 = -(s1 + s2).real();
  r.model.a2 = (s1 * s2).real();
  r.model.b = k * ratio.real();
  r.model.u0 = u0;
  r.s1 = s1;
  r.s2 = s2;
  r.structural_residual = m.b1 + m.b2;
  if (!r.model.finite()) return DesignStatus::failure(DesignError::not_finite, "conversion overflowed");
  out = r;
  return DesignStatus::success();
}

DesignStatus continuous_to_arx(const DivePlaneModel& m, double period_s, ArxModel& out) noexcept {
  if (!(period_s > 0.0)) return DesignStatus::failure(DesignError::bad_argument, "period must be > 0");
  if (!m.finite()) return DesignStatus::failure(DesignError::not_finite, "model is not finite");
  const double disc = m.a1 * m.a1 - 4.0 * m.a2;
  const Complex root = std::sqrt(Complex(disc, 0.0));
  const Complex s1 = 0.5 * (-m.a1 + root);
  const Complex s2 = 0.5 * (-m.a1 - root);
  const Complex p1 = std::exp(s1 * period_s);
  const Complex p2 = std::exp(s2 * period_s);
  const Complex ratio = log_divided_difference(p1, p2, period_s);  // (s1 - s2)/(p1 - p2)
  const double k = m.b / ratio.real();
  out.a1 = (p1 + p2).real();
  out.a2 = -(p1 * p2).real();
  out.b1 = k;
  out.b2 = -k;
  return DesignStatus::success();
}

}  // namespace divepilot::model
