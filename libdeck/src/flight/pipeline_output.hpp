// The Controller adapters' one mapping from a simulator pipeline's output to ControllerOutput.
#pragma once

#include "deck/flight/controller.hpp"

namespace deck::flight {

/// `p` as a ControllerOutput; `deck_valid` is the adapter's own rule for a usable deck.
inline ControllerOutput ToControllerOutput(const sim::PipelineOutput& p, bool deck_valid) {
  ControllerOutput out;
  out.deck_valid = deck_valid;
  out.deck_px = p.track.ellipse;
  out.command_valid = p.setpoint_valid;
  for (int i = 0; i < 3; ++i) {
    out.v_body_m_s[i] = p.setpoint.v_control_m_s[i];
    out.a_ff_body_m_s2[i] = p.setpoint.a_ff_control_m_s2[i];
  }
  out.yaw_rate_rad_s = p.setpoint.yaw_rate_rad_s;
  out.motors_off = p.setpoint.motors_off;
  out.gimbal_valid = p.gimbal.valid;
  out.gimbal_pitch_rad = p.gimbal.angles_rad.pitch_rad;
  out.state = p.status.state;
  out.abort_reason = p.status.abort_reason;
  out.trigger = p.status.trigger;
  out.t_trigger_s = p.status.t_trigger_s;
  return out;
}

}  // namespace deck::flight
