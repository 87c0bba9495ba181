// The firmware-side TRC and F/T code (haptos_trc_core, haptos_ft) compiled as one translation unit
// for Cortex-M4F with the firmware flags by HaptosCheckCortexM4F.cmake, which then scans the
// object for allocator, exception-runtime and soft-float double symbols (DESIGN §3).
#include "../../../../boards/ft/src/ft_driver.cpp"
#include "../../../../boards/ft/src/rdt_record.cpp"
#include "../../../../boards/trc/src/access.cpp"
#include "../../../../boards/trc/src/conversions.cpp"
#include "../../../../boards/trc/src/spec.cpp"
#include "../../../../boards/trc/src/trc_board.cpp"

namespace {

using namespace haptos::boards::trc;

// The conversions evaluate on the target as on the host.
static_assert(enc_scale_Q16(TrcRevision::kRevE, kTrcJoints - 1) == -10732831);
static_assert(adc_mux_word(0) == 0x0050);

}  // namespace

// Entry points that make the compiler emit the paths a firmware image would use.
haptos::boards::Board* trc_board_in(haptos::boards::trc::TrcPort& port) {
  static haptos::boards::trc::TrcBoard board(port, haptos::boards::trc::TrcBoardConfig{});
  return &board;
}
bool trc_spec(const char* s, haptos::boards::trc::TrcBoardSpec& out,
              haptos::boards::trc::SpecError& err) {
  return haptos::boards::trc::parse_trc_board_spec(s, out, err);
}
