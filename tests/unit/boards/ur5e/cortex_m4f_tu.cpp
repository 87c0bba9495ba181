// The firmware-side RTDE codec and IEEE-754 conversions (haptos_ur5e_rtde) compiled as one
// translation unit for Cortex-M4F with the firmware flags by HaptosCheckCortexM4F.cmake, which then
// scans the object for allocator, exception-runtime and soft-float double symbols (DESIGN §3): the
// wire's doubles must stay integer bit patterns on the target.
#include "../../../../boards/ur5e/src/ieee754.cpp"
#include "../../../../boards/ur5e/src/rtde_decode.cpp"
#include "../../../../boards/ur5e/src/rtde_encode.cpp"
#include "../../../../boards/ur5e/src/rtde_types.cpp"

// Entry points that make the compiler emit the paths a firmware image would use.
std::int32_t ur5e_q_urad(const haptos::boards::ur5e::PackageView& p,
                         const haptos::boards::ur5e::Recipe& r) {
  std::int32_t q[6] = {};
  const haptos::boards::ur5e::DataReader reader{&p, &r};
  static_cast<void>(haptos::boards::ur5e::read_scaled(reader, 1, haptos::boards::ur5e::kMicroPerUnit,
                                                      q, 6));
  return q[0];
}
std::uint64_t ur5e_tau_bits(std::int32_t tau_uNm) {
  return haptos::boards::ur5e::binary64_from_scaled(tau_uNm, haptos::boards::ur5e::kMicroPerUnit);
}
