#include "physics/open_loop.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace divepilot::sil {
namespace {

// %.17g round-trips a double, so "bit-identical CSV" and "bit-identical state" are the same claim.
void put(std::ostream& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, ",%.17g", v);
  out << buf;
}

void put_reading(std::ostream& out, const SensorReading& r) {
  if (r.valid) {
    put(out, r.value);
  } else {
    out << ",";
  }
  out << (r.valid ? ",1" : ",0");
}

}  // namespace

void write_csv_header(std::ostream& out) {
  out << "t_s,u_m_s,w_m_s,q_rad_s,x_m,z_m,theta_rad,plane_rad,rpm,depth_rate_m_s,"
         "seabed_depth_m,wave_elevation_m,current_x_m_s,current_z_m_s,wave_heave_N,wave_pitch_Nm,"
         "depth_m,depth_valid,pitch_rate_rad_s,pitch_rate_valid,pitch_rad,pitch_valid,speed_m_s,speed_valid,"
         "echo_down_range_m,echo_down_valid,echo_ahead_range_m,echo_ahead_valid,plane_feedback_rad,plane_feedback_valid,"
         "rpm_feedback,rpm_feedback_valid\n";
}

void write_csv_row(std::ostream& out, const Simulation& sim) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", sim.time_s());
  out << buf;
  const StateVector& s = sim.state();
  for (int i = 0; i < 6; ++i) put(out, s[i]);
  put(out, sim.plane_rad());
  put(out, sim.rpm());
  put(out, sim.truth().depth_rate_m_s);
  if (sim.seabed().defined()) {
    put(out, sim.seabed().depth_m(s[state_index::x]));
  } else {
    out << ",";
  }
  put(out, sim.waves().elevation_m(s[state_index::x], sim.time_s()));
  put(out, sim.current().x_m_s());
  put(out, sim.current().z_m_s());
  put(out, sim.last_wave_loads().heave_force_N);
  put(out, sim.last_wave_loads().pitch_moment_Nm);
  const SensorSuite& ss = sim.sensors();
  put_reading(out, ss.depth().reading());
  put_reading(out, ss.pitch_rate().reading());
  put_reading(out, ss.pitch());
  put_reading(out, ss.speed());
  put_reading(out, ss.echo(kEchoDown).reading());
  put_reading(out, ss.echo(kEchoAhead).reading());
  put_reading(out, ss.plane());
  put_reading(out, ss.rpm());
  out << '\n';
}

long run_open_loop(Simulation& sim, const Commands& commands, double duration_s, std::ostream& out) {
  write_csv_header(out);
  write_csv_row(out, sim);
  long rows = 1;
  const long steps = std::lround(duration_s / sim.control_period_s());
  for (long k = 0; k < steps; ++k) {
    sim.step(commands);
    write_csv_row(out, sim);
    ++rows;
  }
  return rows;
}

}  // namespace divepilot::sil
