// Private to boards/ur5e: the OptoForce link's serial transport (opto_serial.cpp), used by
// opto_link.cpp's poll and close.
#pragma once

#include "haptos/boards/ur5e/opto_link.hpp"

namespace haptos::boards::ur5e::detail {

// Reads what the device has sent (without waiting) and runs every 22-byte frame through the
// driver at the sensor orientation link.fk.T_base_sensor.R; true when at least one frame came.
bool opto_serial_take(OptoLink& link) noexcept;
void opto_serial_close(OptoLink& link) noexcept;

}  // namespace haptos::boards::ur5e::detail
