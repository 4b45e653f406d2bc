#pragma once
// Reading a SIL run directory back in tests (truth.csv, firmware.csv, sim.json) and the step
// figures the closed-loop tests assert: settling time, overshoot, and the hold band.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace divepilot::sil::test {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  [[nodiscard]] std::size_t index(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error("no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  }
  [[nodiscard]] std::vector<double> column(const std::string& name) const {
    const std::size_t j = index(name);
    std::vector<double> v;
    v.reserve(rows.size());
    for (const auto& r : rows) v.push_back(j < r.size() ? std::strtod(r[j].c_str(), nullptr) : std::nan(""));
    return v;
  }
  [[nodiscard]] std::vector<std::string> text(const std::string& name) const {
    const std::size_t j = index(name);
    std::vector<std::string> v;
    for (const auto& r : rows) v.push_back(j < r.size() ? r[j] : std::string());
    return v;
  }
};

inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

inline CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  CsvTable t;
  std::string line;
  if (std::getline(in, line)) t.header = split_csv_line(line);
  while (std::getline(in, line)) t.rows.push_back(split_csv_line(line));
  return t;
}

inline std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Figures of a depth step from `from_m` to `to_m` at t_step_s, on the truth.
struct StepFigures {
  double overshoot_percent{0.0};    // beyond to_m, in % of the step
  double settling_s{-1.0};          // after t_step: from then on |z - to| <= tolerance (-1: never)
  double band_m{0.0};               // max |z - to| from t_hold_s to the end
  double max_pitch_rad{0.0};
};

inline StepFigures step_figures(const CsvTable& truth, double t_step_s, double from_m, double to_m, double tolerance_m,
                                double t_hold_s) {
  const auto t = truth.column("time_s");
  const auto z = truth.column("depth_m");
  const auto th = truth.column("pitch_rad");
  StepFigures f;
  const double dir = to_m > from_m ? 1.0 : -1.0;
  double beyond = 0.0;
  double last_out = t_step_s;
  for (std::size_t i = 0; i < t.size(); ++i) {
    f.max_pitch_rad = std::max(f.max_pitch_rad, std::fabs(th[i]));
    if (t[i] < t_step_s) continue;
    beyond = std::max(beyond, dir * (z[i] - to_m));
    if (std::fabs(z[i] - to_m) > tolerance_m) last_out = t[i];
    if (t[i] >= t_hold_s) f.band_m = std::max(f.band_m, std::fabs(z[i] - to_m));
  }
  f.overshoot_percent = 100.0 * beyond / std::fabs(to_m - from_m);
  f.settling_s = last_out >= t.back() ? -1.0 : last_out - t_step_s;
  return f;
}

}  // namespace divepilot::sil::test
