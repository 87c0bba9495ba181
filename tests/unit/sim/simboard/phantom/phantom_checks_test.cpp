// The PHANToM tools' HIL checkers on synthetic traces with a known answer: the texture check finds
// a sinusoid's frequency in the card's torque and fails on the wrong one; the dynamic-object fit
// recovers ω_n and ζ of a sampled m φ̈ + b φ̇ + k φ = 0 decay — φ put into the plant's joint
// angles through the seed plane's own geometry (φ = z + l2 − y0 at q1 = 0, q2 = asin(z / l1)
// with q3 absolute = 0: URDF joint3 = −q2); the guidance ratio of two windows' RMS errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "haptos/scenario/parse.hpp"
#include "haptos/twins/phantom/contact_twin.hpp"
#include "tool_checks.hpp"

namespace haptos::simboard {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr std::uint32_t kRate_Hz = 1000;

scenario::Scenario scenario_of(const std::string& tool, const std::string& params,
                               const std::string& expect) {
  return scenario::parse_scenario("[scenario]\nname = \"c\"\nrobot = \"phantom10a\"\n"
                                  "duration_s = 4.0\n[tool]\nname = \"" + tool +
                                      "\"\n[tool.params]\n" + params + "\n[expect.tool]\n" +
                                      expect + "\n",
                                  "c.toml");
}

std::vector<CheckResult> run_checks(const scenario::Scenario& s, const RunTrace& trace) {
  std::vector<CheckResult> out;
  find_tool_checker(s.tool.name)->check(s, trace, out);
  return out;
}

// The seed plane's φ (y0 = 20 mm) at q = (0, q2, −q2): z = l1 sin q2 − l2, φ = l1 sin q2 − y0.
StepSample at_phi(double t_s, double phi_m) {
  StepSample st;
  st.t_s = t_s;
  const double q2 = std::asin((phi_m + 0.020) / twins::phantom::kL1_m);
  st.q_rad = {0.0, q2, -q2, 0.0, 0.0, 0.0};
  return st;
}

TEST(PhantomChecks, TexturePeakIsFoundAndAWrongFrequencyFails) {
  // Preset 3: f = 1.5 Hz. A 4 s record of 1.5 Hz passes; of 1.8 Hz fails (20 % off).
  for (const double f_Hz : {1.5, 1.8}) {
    RunTrace trace;
    trace.rate_Hz = kRate_Hz;
    for (std::uint32_t k = 0; k < 4 * kRate_Hz; ++k) {
      StepSample st = at_phi(static_cast<double>(k) / kRate_Hz, 0.0);
      st.tau_dac_Nm[1] = 0.2 + 0.15 * std::sin(2.0 * kPi * f_Hz * st.t_s);
      trace.steps.push_back(st);
    }
    const auto r = run_checks(
        scenario_of("phantom-contact", "surface_preset = 3", "texture_peak_error_percent = 5"),
        trace);
    ASSERT_EQ(r.size(), 1U);
    EXPECT_EQ(r[0].pass, f_Hz == 1.5) << r[0].detail;
    EXPECT_NEAR(r[0].measured, std::abs(f_Hz - 1.5) / 1.5 * 100.0, 1.0) << r[0].detail;
  }
}

TEST(PhantomChecks, DecayFitRecoversTheObjectsFrequencyAndDamping) {
  // m 50 g, k 128 N/m, b 0.506 N·s/m: ω_n 50.6 rad/s, ζ 0.100; φ(0) = −5 mm, released at 1 s.
  const double m = 0.05, k = 128.0, b = 0.506;
  const double wn = std::sqrt(k / m), zeta = b / (2.0 * std::sqrt(k * m));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  RunTrace trace;
  for (std::uint32_t i = 0; i < 3 * kRate_Hz; ++i) {
    const double t = static_cast<double>(i) / kRate_Hz;
    const double tr = std::max(t - 1.0, 0.0);
    const double phi = -0.005 * std::exp(-zeta * wn * tr) *
                       (std::cos(wd * tr) + zeta * wn / wd * std::sin(wd * tr));
    trace.steps.push_back(at_phi(t, phi));
  }
  const auto r = run_checks(
      scenario_of("phantom-contact",
                  "object = 1\nmass_mg = 50000\nstiffness_N_per_m = 128\ndamping_mN_s_per_m = 506",
                  "release_s = 1.0\nomega_error_percent = 1\nzeta_error_percent = 1"),
      trace);
  ASSERT_EQ(r.size(), 2U);
  EXPECT_TRUE(r[0].pass) << r[0].detail;
  EXPECT_TRUE(r[1].pass) << r[1].detail;
  // The same decay checked against a 20 % stiffer object fails its frequency.
  const auto stiffer = run_checks(
      scenario_of("phantom-contact",
                  "object = 1\nmass_mg = 50000\nstiffness_N_per_m = 154\ndamping_mN_s_per_m = 506",
                  "release_s = 1.0\nomega_error_percent = 5"),
      trace);
  ASSERT_EQ(stiffer.size(), 1U);
  EXPECT_FALSE(stiffer[0].pass) << stiffer[0].detail;
}

TEST(PhantomChecks, GuidanceRatioComparesTheTwoWindows) {
  // Tip 12 mm from the teacher before 2 s, 3 mm after: ratio 4.
  RunTrace trace;
  for (std::uint32_t i = 0; i < 4 * kRate_Hz; ++i) {
    StepSample st;
    st.t_s = static_cast<double>(i) / kRate_Hz;
    const double e_m = st.t_s < 2.0 ? 0.012 : 0.003;
    st.p_handle_m = {0.14 + e_m, 0.0, -0.12};
    trace.steps.push_back(st);
    TelemetrySample tm;
    tm.step = i;
    tm.tool_state[9] = 140'000;
    tm.tool_state[11] = -120'000;
    trace.telemetry.push_back(tm);
  }
  const std::string windows =
      "unguided_t0_s = 0.5\nunguided_t1_s = 1.9\nguided_t0_s = 2.1\nguided_t1_s = 3.9\n";
  const auto pass = run_checks(
      scenario_of("phantom-guidance", "mode = 0", windows + "error_ratio_min = 3.5"), trace);
  ASSERT_EQ(pass.size(), 1U);
  EXPECT_TRUE(pass[0].pass) << pass[0].detail;
  EXPECT_NEAR(pass[0].measured, 4.0, 1e-6);
  const auto fail = run_checks(
      scenario_of("phantom-guidance", "mode = 0", windows + "error_ratio_min = 4.5"), trace);
  EXPECT_FALSE(fail[0].pass) << fail[0].detail;
}

}  // namespace
}  // namespace haptos::simboard
