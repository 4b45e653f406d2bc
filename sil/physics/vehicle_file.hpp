#pragma once
// Loading a vehicle file (TOML) into a model description, and building the model with an optional
// coefficient perturbation (robustness runs: the truth differs from the design model).

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>

#include "physics/linear_vehicle.hpp"
#include "physics/remus100_parameters.hpp"
#include "physics/vehicle_model.hpp"

namespace divepilot::sil {

struct VehicleDescription {
  std::string kind;  // "remus100" or "linear"
  std::string name;
  std::string file;
  Remus100Parameters remus100;  // used when kind == "remus100"
  LinearModelMatrices linear;   // used when kind == "linear"
};

// How the simulated truth departs from the file: every hydrodynamic coefficient × factor, then
// each × (1 + U(−p, p)/100) drawn with its own seed, then named coefficients × their own factor
// (e.g. Cristi1990's "Muuds × 2"). For the linear model the dynamic rows of A and b are the
// coefficients (named A_w_w ... b_q).
struct Perturbation {
  double factor = 1.0;
  double random_percent = 0.0;
  std::uint64_t seed = 0;
  std::map<std::string, double> scale;
};

[[nodiscard]] VehicleDescription load_vehicle_file(const std::string& path);

// Applies the perturbation to a copy; throws ConfigError for a scale name the model lacks.
[[nodiscard]] VehicleDescription perturbed(const VehicleDescription& d, const Perturbation& p);

[[nodiscard]] std::unique_ptr<VehicleModel> make_vehicle(const VehicleDescription& d);

// The perturbable coefficients of a remus100 model by file key (a static table: no allocation).
struct CoefficientName {
  const char* name;
  double Remus100Parameters::*member;
};
[[nodiscard]] std::span<const CoefficientName> remus100_coefficient_names() noexcept;

}  // namespace divepilot::sil
