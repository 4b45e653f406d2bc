#pragma once
// Seabed as a piecewise-linear depth profile along the track, held flat beyond its end points;
// from scenario points or a CSV file. Gives the depth under a point and the range along a ray
// (echo sounders).

#include <optional>
#include <string>
#include <vector>

namespace divepilot::sil {

struct SeabedPoint {
  double x_m;
  double depth_m;
};

class Seabed {
 public:
  Seabed() = default;  // no seabed: depth() is +inf, no echo returns
  // Points strictly increasing in x (validated by the loader; asserted here by a throw).
  explicit Seabed(std::vector<SeabedPoint> points);

  // CSV with a header line and columns x_m,depth_m; ConfigError names file:line on bad rows.
  [[nodiscard]] static Seabed from_csv(const std::string& path);

  [[nodiscard]] bool defined() const noexcept { return !points_.empty(); }
  [[nodiscard]] double depth_m(double x_m) const noexcept;
  // Distance from (x, z) along the unit direction (dx, dz) (earth axes, z down) to the first
  // crossing of the seabed within max_range; nullopt if none.
  [[nodiscard]] std::optional<double> ray_range_m(double x_m, double z_m, double dx, double dz,
                                                  double max_range_m) const noexcept;
  [[nodiscard]] const std::vector<SeabedPoint>& points() const noexcept { return points_; }

 private:
  std::vector<SeabedPoint> points_;
};

}  // namespace divepilot::sil
