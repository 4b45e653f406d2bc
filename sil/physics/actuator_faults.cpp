#include "physics/actuator_faults.hpp"

namespace divepilot::sil {

ActuatorFaults::ActuatorFaults(const FaultSchedule& schedule) {
  for (const FaultSpec& f : schedule) {
    if (f.physical()) faults_.push_back(f);
  }
}

void ActuatorFaults::apply(double t_s, SternPlaneServo& servo, Thruster& thruster) const noexcept {
  bool jammed = false;
  bool lost = false;
  double divisor = 1.0;
  for (const FaultSpec& f : faults_) {
    if (!f.active(t_s)) continue;
    switch (f.kind) {
      case FaultKind::servo_jam: jammed = true; break;
      case FaultKind::servo_slow: divisor = f.factor > divisor ? f.factor : divisor; break;
      case FaultKind::thruster_loss: lost = true; break;
      default: break;
    }
  }
  servo.set_jammed(jammed);
  servo.set_rate_divisor(divisor);
  thruster.set_lost(lost);
}

}  // namespace divepilot::sil
