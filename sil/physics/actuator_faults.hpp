#pragma once
// The physical faults of a scenario (servo_jam, servo_slow, thruster_loss) put on the actuator
// models at the start of each control step. The feedback devices sample the actuators' true
// state, so a jammed plane or a stopped shaft is what the autopilot sees in the feedback.
// Allocation-free after construction.

#include <vector>

#include "physics/fault_schedule.hpp"
#include "physics/stern_plane_servo.hpp"
#include "physics/thruster.hpp"

namespace divepilot::sil {

class ActuatorFaults {
 public:
  // Keeps the physical faults of the schedule; the others are the device emulators' business.
  explicit ActuatorFaults(const FaultSchedule& schedule);

  // Sets the actuators' fault state for the step starting at t_s. Several servo_slow faults at
  // once: the largest factor wins (they describe one servo, not a chain of them).
  void apply(double t_s, SternPlaneServo& servo, Thruster& thruster) const noexcept;

  [[nodiscard]] bool empty() const noexcept { return faults_.empty(); }

 private:
  std::vector<FaultSpec> faults_;
};

}  // namespace divepilot::sil
