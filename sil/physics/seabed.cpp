#include "physics/seabed.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "physics/toml_reader.hpp"

namespace divepilot::sil {

Seabed::Seabed(std::vector<SeabedPoint> points) : points_(std::move(points)) {
  for (std::size_t i = 1; i < points_.size(); ++i) {
    if (!(points_[i].x_m > points_[i - 1].x_m)) throw ConfigError("seabed: x_m must increase strictly");
  }
}

Seabed Seabed::from_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open seabed CSV");
  std::string line;
  std::vector<SeabedPoint> pts;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (n == 1) {
      if (line.rfind("x_m,depth_m", 0) != 0) throw ConfigError(path + ":1: header must be 'x_m,depth_m'");
      continue;
    }
    if (line.empty()) continue;
    std::istringstream ls(line);
    SeabedPoint p{};
    char comma = 0;
    if (!(ls >> p.x_m >> comma >> p.depth_m) || comma != ',' || !std::isfinite(p.x_m) || !std::isfinite(p.depth_m) ||
        p.depth_m < 0.0 || p.depth_m > 11000.0) {
      throw ConfigError(path + ":" + std::to_string(n) + ": '" + line + "' is not 'x_m,depth_m' with depth in [0, 11000] m");
    }
    if (!pts.empty() && !(p.x_m > pts.back().x_m)) {
      throw ConfigError(path + ":" + std::to_string(n) + ": x_m = " + std::to_string(p.x_m) + " must be greater than the previous row's");
    }
    pts.push_back(p);
  }
  if (pts.empty()) throw ConfigError(path + ": no seabed points");
  return Seabed(std::move(pts));
}

double Seabed::depth_m(double x) const noexcept {
  if (points_.empty()) return std::numeric_limits<double>::infinity();
  if (x <= points_.front().x_m) return points_.front().depth_m;
  if (x >= points_.back().x_m) return points_.back().depth_m;
  const auto it = std::upper_bound(points_.begin(), points_.end(), x,
                                   [](double v, const SeabedPoint& p) { return v < p.x_m; });
  const SeabedPoint& b = *it;
  const SeabedPoint& a = *(it - 1);
  return a.depth_m + (b.depth_m - a.depth_m) * (x - a.x_m) / (b.x_m - a.x_m);
}

std::optional<double> Seabed::ray_range_m(double x0, double z0, double dx, double dz, double max_range) const noexcept {
  if (points_.empty()) return std::nullopt;
  if (z0 >= depth_m(x0)) return 0.0;  // already on or below the bottom
  // March over the segments the ray's x-extent crosses; on each the bottom is linear, so the
  // crossing of z0 + t dz = d(x0 + t dx) is one division.
  const double x_end = x0 + dx * max_range;
  double t_prev = 0.0;
  auto crossing = [&](double t_a, double t_b) -> std::optional<double> {
    const double ga = z0 + t_a * dz - depth_m(x0 + t_a * dx);
    const double gb = z0 + t_b * dz - depth_m(x0 + t_b * dx);
    if (ga < 0.0 && gb >= 0.0) return t_a + (t_b - t_a) * (-ga) / (gb - ga);
    return std::nullopt;
  };
  // Breakpoints strictly between x0 and x_end, in the ray's order, bound the linear pieces.
  if (std::abs(dx) > 1e-12) {
    const double lo = std::min(x0, x_end), hi = std::max(x0, x_end);
    auto first = std::upper_bound(points_.begin(), points_.end(), lo, [](double v, const SeabedPoint& p) { return v < p.x_m; });
    auto last = std::lower_bound(points_.begin(), points_.end(), hi, [](const SeabedPoint& p, double v) { return p.x_m < v; });
    if (dx > 0) {
      for (auto it = first; it != last; ++it) {
        const double t = (it->x_m - x0) / dx;
        if (auto c = crossing(t_prev, t)) return c;
        t_prev = t;
      }
    } else {
      for (auto it = last; it != first; --it) {
        const double t = ((it - 1)->x_m - x0) / dx;
        if (auto c = crossing(t_prev, t)) return c;
        t_prev = t;
      }
    }
  }
  return crossing(t_prev, max_range);
}

}  // namespace divepilot::sil
