// The haptos wire protocol in one include: frames, their codecs, CRC-32C, COBS stream framing.
// Layout tables: README.md beside this file.
#pragma once

#include "haptos/wire/cobs.hpp"
#include "haptos/wire/command_frame.hpp"
#include "haptos/wire/control_frame.hpp"
#include "haptos/wire/crc32c.hpp"
#include "haptos/wire/decode_any.hpp"
#include "haptos/wire/decode_reason.hpp"
#include "haptos/wire/event_frame.hpp"
#include "haptos/wire/frame_codec.hpp"
#include "haptos/wire/port_snapshot_frame.hpp"
#include "haptos/wire/port_write_frame.hpp"
#include "haptos/wire/protocol.hpp"
#include "haptos/wire/sensor_frame.hpp"
#include "haptos/wire/stream.hpp"
#include "haptos/wire/telemetry_frame.hpp"
