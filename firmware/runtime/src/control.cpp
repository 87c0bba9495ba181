// Operator commands (ControlFrame) and the event log's way out (EventFrame).
#include <initializer_list>

#include "haptos/runtime/servo.hpp"
#include "haptos/safety/fault_codes.hpp"

namespace haptos::runtime {
namespace {

using safety::EventValue;
using wire::WireUnit;

void log_runtime(ServoData& data, std::uint16_t code, std::initializer_list<EventValue> values) {
  safety::log_event(data.supervisor.log, data.cycle, code, wire::Severity::kInfo, values);
}

void log_runtime(ServoData& data, RuntimeEvent code, std::initializer_list<EventValue> values) {
  log_runtime(data, static_cast<std::uint16_t>(code), values);
}

bool torque_on(const ServoData& data) {
  return data.supervisor.state == safety::SafetyState::kArmed ||
         data.supervisor.state == safety::SafetyState::kActive;
}

void select_tool(const ServoModel& model, ServoData& data, std::uint16_t tool_id) {
  const std::size_t index = find_tool(model.tools, tool_id);
  const std::int32_t id = tool_id;
  if (index == model.tools.count) {
    log_runtime(data, RuntimeEvent::kToolRejected,
                {{id, WireUnit::none},
                 {static_cast<std::int32_t>(ToolRejection::kUnknownTool), WireUnit::none}});
    return;
  }
  if (torque_on(data)) {
    log_runtime(data, RuntimeEvent::kToolRejected,
                {{id, WireUnit::none},
                 {static_cast<std::int32_t>(ToolRejection::kTorqueOn), WireUnit::none}});
    return;
  }
  data.tool_index = index;
  reset_tool_state(model.tools.entries[index], data.tool);
  log_runtime(data, RuntimeEvent::kToolSelected, {{id, WireUnit::none}});
}

void set_param(const ServoModel& model, ServoData& data, std::uint16_t param_id,
               std::int32_t value) {
  const ToolEntry* tool = active_tool(model, data);
  const bool ok = tool != nullptr && set_tool_param(*tool, data.tool, param_id, value, model.estimator.rate_Hz);
  log_runtime(data, ok ? RuntimeEvent::kParamSet : RuntimeEvent::kParamRejected,
              {{static_cast<std::int32_t>(param_id), WireUnit::none}, {value, WireUnit::none}});
}

const char* runtime_event_name(std::uint16_t code) {
  switch (code) {
    case static_cast<std::uint16_t>(safety::InfoCode::kStateChange): return "safety state";
    case static_cast<std::uint16_t>(safety::InfoCode::kDeadmanReleased): return "dead-man released";
    case static_cast<std::uint16_t>(safety::InfoCode::kFaultsReset): return "faults reset";
    case static_cast<std::uint16_t>(safety::InfoCode::kResetRefused): return "reset refused";
    case static_cast<std::uint16_t>(safety::InfoCode::kPing): return "pong";
    case static_cast<std::uint16_t>(RuntimeEvent::kToolSelected): return "tool selected";
    case static_cast<std::uint16_t>(RuntimeEvent::kToolRejected): return "tool rejected";
    case static_cast<std::uint16_t>(RuntimeEvent::kParamSet): return "parameter set";
    case static_cast<std::uint16_t>(RuntimeEvent::kParamRejected): return "parameter rejected";
    default: break;
  }
  return code <= safety::kFaultCodeLast ? safety::fault_name(static_cast<safety::FaultCode>(code))
                                        : "event";
}

}  // namespace

void handle_control(const ServoModel& model, ServoData& data,
                    const wire::ControlFrame& control) noexcept {
  switch (control.command) {
    case wire::ControlCommand::kResetFaults:
      safety::supervisor_request(data.supervisor, safety::Request::kReset, control.fault_mask);
      return;
    case wire::ControlCommand::kSelectTool:
      select_tool(model, data, control.tool_id);
      return;
    case wire::ControlCommand::kSetParam:
      set_param(model, data, control.param_id, control.param_value);
      return;
    case wire::ControlCommand::kArm:
      safety::supervisor_request(data.supervisor, safety::Request::kArm);
      return;
    case wire::ControlCommand::kDisarm:
      safety::supervisor_request(data.supervisor, safety::Request::kDisarm);
      return;
    case wire::ControlCommand::kSafeStop:
      safety::supervisor_request(data.supervisor, safety::Request::kSafeStop);
      return;
    case wire::ControlCommand::kPing:
      log_runtime(data, static_cast<std::uint16_t>(safety::InfoCode::kPing),
                  {{static_cast<std::int32_t>(control.ping_token), WireUnit::none}});
      return;
  }
}

bool drain_event(ServoData& data, wire::EventFrame& out) noexcept {
  safety::EventRecord r;
  if (!safety::pop_event(data.supervisor.log, r)) {
    return false;
  }
  out = wire::EventFrame{};
  out.seq = ++data.event_seq;
  out.t_ns = data.t_last_ns;
  out.cycle = r.cycle;
  out.code = r.code;
  out.severity = r.severity;
  out.n_values = r.n_values;
  out.values = r.values;
  out.units = r.units;
  wire::set_event_text(out, runtime_event_name(r.code));
  return true;
}

}  // namespace haptos::runtime
