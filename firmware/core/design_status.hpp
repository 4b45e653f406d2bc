#pragma once
// Result of a design-time computation (pole placement, null vectors, model conversion). Flight
// code has no exceptions, so every design function reports what went wrong through this value;
// the message is a string literal, safe to log from any context.

namespace divepilot::core {

enum class DesignError {
  ok = 0,
  not_finite,           // an input or an intermediate result is NaN or infinite
  not_controllable,     // (A, b) is (numerically) not controllable
  not_observable,       // (A, c) is (numerically) not observable
  unpaired_complex_pole,  // a complex pole without its conjugate: no real gain places it
  no_pole_at_zero,      // sliding-mode design needs one closed-loop pole at 0 (Cristi1990, eq. 17)
  rank_not_deficient,   // a left null vector was asked of a full-rank matrix
  rank_too_low,         // the null space has dimension > 1: the null vector is not unique
  bad_argument,         // out-of-range scalar (negative period, empty output set, ...)
  unstable_model,       // an ARX pole outside the unit circle or on the negative real axis
};

struct DesignStatus {
  DesignError code{DesignError::ok};
  const char* message{"ok"};

  [[nodiscard]] constexpr bool ok() const noexcept { return code == DesignError::ok; }
  [[nodiscard]] static constexpr DesignStatus success() noexcept { return {}; }
  [[nodiscard]] static constexpr DesignStatus failure(DesignError c, const char* m) noexcept {
    return {c, m};
  }
};

}  // namespace divepilot::core
