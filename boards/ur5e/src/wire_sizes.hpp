// Private to the codec sources: sizes of the big-endian fields and the list separator.
#pragma once

#include <cstddef>
#include <cstdint>

namespace haptos::boards::ur5e::detail {

inline constexpr std::size_t kU16_B = 2;
inline constexpr std::size_t kU32_B = 4;
inline constexpr std::size_t kU64_B = 8;
inline constexpr char kSeparator = ',';  // rtde.md §3.4: names and types joined by ','

}  // namespace haptos::boards::ur5e::detail
