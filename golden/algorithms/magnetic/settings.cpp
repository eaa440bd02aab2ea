#include "golden/algorithms/magnetic/settings.hpp"

#include "golden/common/config/config.hpp"
#include "golden/common/records/units.hpp"

namespace wf::golden::magnetic {

namespace {
constexpr double kMu0Over4Pi = 1e-7;  // T*m/A, exact enough for the dipole constant (mu0 = 4 pi 1e-7)
}  // namespace

std::vector<Vec3> sensor_positions_from_cm(const std::vector<std::array<double, 3>>& cm) {
  std::vector<Vec3> out;
  out.reserve(cm.size());
  for (const auto& p : cm) out.emplace_back(p[0] * units::kMPerCm, p[1] * units::kMPerCm, p[2] * units::kMPerCm);
  return out;
}

std::vector<Vec3> thesis_sensor_positions_m() {
  return sensor_positions_from_cm(BeltConfig{}.sensor_positions_cm);  // the one statement of Fig 5.12's belt
}

std::array<double, 6> bounds_from_thesis_units(const std::array<double, 6>& cm_and_unitless) {
  std::array<double, 6> out = cm_and_unitless;
  for (int i = 0; i < 3; ++i) out[static_cast<std::size_t>(i)] *= units::kMPerCm;
  return out;
}

MagneticSettings thesis_magnetic_settings() {
  MagneticSettings s;
  s.belt.sensor_positions_m = thesis_sensor_positions_m();
  return s;
}

double dipole_constant_Tm3(double moment_Am2) { return kMu0Over4Pi * moment_Am2; }

}  // namespace wf::golden::magnetic
