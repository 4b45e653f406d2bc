#include "autopilot/control_law.hpp"

namespace divepilot::autopilot {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

double ControlLaw::step(const control::LawInput& in) noexcept {
  return std::visit(Overloaded{[](std::monostate) { return 0.0; }, [&](auto& l) { return l.step(in); }}, law_);
}

void ControlLaw::reset(const control::LawInput& in, double plane_now_rad) noexcept {
  std::visit(Overloaded{[](std::monostate) {}, [&](auto& l) { l.reset(in, plane_now_rad); }}, law_);
}

double ControlLaw::diagnostic() const noexcept {
  return std::visit(Overloaded{[](std::monostate) { return 0.0; }, [](const auto& l) { return l.diagnostic(); }}, law_);
}

}  // namespace divepilot::autopilot
