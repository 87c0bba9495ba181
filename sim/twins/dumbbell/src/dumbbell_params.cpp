// Mass properties and the rolling mass matrix of the dumbbell from its wire parameters (seed 000
// eq. 3.27–3.28, 3.59–3.63; the formulas are stated in the firmware's dumbbell_model.hpp).
#include <cmath>
#include <stdexcept>
#include <string>

#include "haptos/twins/dumbbell/dumbbell_model.hpp"

namespace haptos::twins::dumbbell {
namespace {

namespace fw = tools::dumbbell;

constexpr double kGramsPerKg = 1000.0;
constexpr double kMmPerM = 1000.0;
constexpr double kMradPerRad = 1000.0;
constexpr double kHalf = 0.5;
constexpr double kQuarter = 0.25;
constexpr double kTwelfth = 1.0 / 12.0;
constexpr double kEntryMax_kg_m2 = 8.0;  // the firmware's Q28 inertia range
constexpr double kInverseMax = 4096.0;   // the firmware's M_r⁻¹ bound, 1/(kg·m²)

void require(bool ok, const std::string& field, int value) {
  if (!ok) {
    throw std::invalid_argument("dumbbell: " + field + " = " + std::to_string(value) +
                                " out of range");
  }
}

// The axle frame D in the handle frame: x_D along the handle's chosen axis, a proper rotation
// (the other two axes follow cyclically).
Eigen::Matrix3d handle_to_axle(int axis) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
  for (int c = 0; c < 3; ++c) {
    R((axis + c) % 3, c) = 1.0;
  }
  return R;
}

}  // namespace

Params params_from_wire(const DumbbellWire& w) {
  require(w.shaft_mass_g >= fw::kMassMin_g && w.shaft_mass_g <= fw::kMassMax_g, "shaft_mass_g",
          w.shaft_mass_g);
  require(w.wheel1_mass_g >= fw::kMassMin_g && w.wheel1_mass_g <= fw::kMassMax_g, "wheel1_mass_g",
          w.wheel1_mass_g);
  require(w.wheel2_mass_g >= fw::kMassMin_g && w.wheel2_mass_g <= fw::kMassMax_g, "wheel2_mass_g",
          w.wheel2_mass_g);
  require(w.shaft_radius_mm >= fw::kLengthMin_mm && w.shaft_radius_mm <= fw::kRadiusMax_mm,
          "shaft_radius_mm", w.shaft_radius_mm);
  require(w.shaft_length_mm >= fw::kLengthMin_mm && w.shaft_length_mm <= fw::kShaftLengthMax_mm,
          "shaft_length_mm", w.shaft_length_mm);
  require(w.wheel_radius_mm > w.shaft_radius_mm && w.wheel_radius_mm <= fw::kRadiusMax_mm,
          "wheel_radius_mm", w.wheel_radius_mm);
  require(w.wheel_radius_mm <= 2 * w.shaft_length_mm, "wheel_radius_mm (> 2 L)", w.wheel_radius_mm);
  require(w.gravity_mm_per_s2 >= 0 && w.gravity_mm_per_s2 <= fw::kGravityMax_mm_per_s2,
          "gravity_mm_per_s2", w.gravity_mm_per_s2);
  require(w.surface_z_mm >= -fw::kSurfaceZMax_mm && w.surface_z_mm <= fw::kSurfaceZMax_mm,
          "surface_z_mm", w.surface_z_mm);
  require(w.wheels_free == 0 || w.wheels_free == 1, "wheels_free", w.wheels_free);
  require(w.axle_axis >= 0 && w.axle_axis <= 2, "axle_axis", w.axle_axis);
  require(w.box_half_mm >= fw::kLengthMin_mm && w.box_half_mm <= fw::kBoxHalfMax_mm, "box_half_mm",
          w.box_half_mm);
  require(w.beta_max_mrad >= 0 && w.beta_max_mrad <= fw::kBetaMaxMax_mrad, "beta_max_mrad",
          w.beta_max_mrad);
  require(w.substeps >= 1 && w.substeps <= fw::kSubstepsMax, "substeps", w.substeps);

  Params p;
  const double m0 = w.shaft_mass_g / kGramsPerKg;
  const double mw1 = w.wheel1_mass_g / kGramsPerKg;
  const double mw2 = w.wheel2_mass_g / kGramsPerKg;
  const double r = w.shaft_radius_mm / kMmPerM;
  const double L = w.shaft_length_mm / kMmPerM;
  const double R = w.wheel_radius_mm / kMmPerM;
  p.m_kg = m0 + mw1 + mw2;
  p.half_length_m = kHalf * L;
  p.e_m = (mw1 - mw2) * p.half_length_m / p.m_kg;
  p.wheel_radius_m = R;
  p.I1_shaft = kHalf * m0 * r * r;
  p.I1_wheel = {kHalf * mw1 * R * R, kHalf * mw2 * R * R};
  p.I1_locked = p.I1_shaft + p.I1_wheel[0] + p.I1_wheel[1];
  const double e = p.e_m;
  const double hl = p.half_length_m;
  p.It = kQuarter * m0 * r * r + kTwelfth * m0 * L * L + kQuarter * (mw1 + mw2) * R * R +
         m0 * e * e + mw1 * (hl - e) * (hl - e) + mw2 * (hl + e) * (hl + e);
  p.gravity_m_per_s2 = w.gravity_mm_per_s2 / kMmPerM;
  p.surface_z_m = w.surface_z_mm / kMmPerM;
  p.wheels_free = w.wheels_free == 1;
  p.R_handle_D = handle_to_axle(w.axle_axis);
  p.box_half_m = w.box_half_mm / kMmPerM;
  p.beta_max_rad = w.beta_max_mrad / kMradPerRad;
  p.substeps = w.substeps;
  // Rolling speeds: V = -R (u7 + u8) / 2, Ω = -R (u7 - u8) / L, CM speed V + e Ω.
  if (p.wheels_free) {
    const Eigen::Vector2d c_omega(-R / L, R / L);
    const Eigen::Vector2d c_cm = Eigen::Vector2d::Constant(-kHalf * R) + e * c_omega;
    Eigen::Matrix2d Mr = p.m_kg * c_cm * c_cm.transpose() + p.It * c_omega * c_omega.transpose();
    Mr(0, 0) += p.I1_wheel[0];
    Mr(1, 1) += p.I1_wheel[1];
    require(Mr.cwiseAbs().maxCoeff() < kEntryMax_kg_m2, "rolling mass matrix of wheel_radius_mm",
            w.wheel_radius_mm);
    p.Mr_inv = Mr.inverse();
  } else {
    p.Mr_inv(0, 0) = 1.0 / (p.I1_locked + p.m_kg * R * R);  // V = -R u1, Ω = 0
    require(1.0 / p.Mr_inv(0, 0) < kEntryMax_kg_m2, "rolling mass of wheel_radius_mm",
            w.wheel_radius_mm);
  }
  // The firmware holds M_r⁻¹ in Q18 below 2^30 raw (4096 1/(kg·m²)).
  require(p.Mr_inv.cwiseAbs().maxCoeff() < kInverseMax, "rolling inverse mass of wheel_radius_mm",
          w.wheel_radius_mm);
  return p;
}

}  // namespace haptos::twins::dumbbell
