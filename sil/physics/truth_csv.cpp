#include "physics/truth_csv.hpp"

#include <cmath>

namespace divepilot::sil {

void write_truth_header(std::FILE* out) {
  std::fputs(
      "time_s,depth_m,pitch_rad,plane_rad,rpm,u_m_s,w_m_s,q_rad_s,x_m,depth_rate_m_s,wave_elevation_m,"
      "seabed_depth_m,altitude_m,current_x_m_s,current_z_m_s,plane_cmd_rad,rpm_cmd\n",
      out);
}

void write_truth_row(std::FILE* out, const Simulation& sim, const Commands& commands) {
  const StateVector& s = sim.state();
  const VehicleOutputs o = sim.truth();
  const double x = s[state_index::x];
  const double seabed = sim.seabed().defined() ? sim.seabed().depth_m(x) : std::nan("");
  // %.12g: well below every sensor's resolution, and a third shorter than round-trip %.17g.
  std::fprintf(out, "%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n",
               sim.time_s(), o.depth_m, o.pitch_rad, sim.plane_rad(), sim.rpm(), s[state_index::u], s[state_index::w],
               s[state_index::q], x, o.depth_rate_m_s, sim.waves().elevation_m(x, sim.time_s()), seabed, seabed - o.depth_m,
               sim.current().x_m_s(), sim.current().z_m_s(), commands.plane_rad, commands.rpm);
}

}  // namespace divepilot::sil
