"""deck_companion against deck_autopilot_sim over loopback UDP, decoded by pymavlink.

pymavlink is an independent decoder of the companion's stream (its Python codec, not the C
headers the companion is built with): a relay between the two processes forwards every datagram
and decodes the companion's side. Checked: message rates, frames and fields for both autopilot
profiles, and the hold within 0.5 s of a link loss or a camera loss.
"""

from __future__ import annotations

import json
import os
import socket
import subprocess
import threading
import time
from pathlib import Path
from typing import Any

import pytest

os.environ.setdefault("MAVLINK20", "1")
if not os.environ.get("CI"):  # in CI pymavlink must be there (scripts/python_tests.sh installs it)
    pytest.importorskip("pymavlink")
from pymavlink.dialects.v20 import common as mav  # noqa: E402

ROOT = Path(os.environ.get("DECK_REPO_ROOT", Path(__file__).resolve().parents[2]))
TOOLS = ROOT / "build" / "tools"
COMPANION = TOOLS / "deck_companion"
AUTOPILOT = TOOLS / "deck_autopilot_sim"


def _tools() -> None:
    if COMPANION.exists() and AUTOPILOT.exists():
        return
    message = f"{COMPANION} / {AUTOPILOT} not built (run scripts/setup.sh)"
    if os.environ.get("CI"):
        pytest.fail(message)
    pytest.skip(message)


def _free_port(kind: int = socket.SOCK_DGRAM) -> int:
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class Relay:
    """Forwards datagrams autopilot <-> companion and decodes the companion's with pymavlink."""

    def __init__(self) -> None:
        self.from_ap = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.from_ap.bind(("127.0.0.1", 0))
        self.to_companion = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.to_companion.bind(("127.0.0.1", 0))
        self.companion_port = _free_port()
        self.ap_addr: tuple[str, int] | None = None
        self.codec = mav.MAVLink(None)
        self.codec.robust_parsing = True
        self.messages: list[tuple[float, Any]] = []  # (monotonic s, message) from the companion
        self.last_ap_packet = 0.0
        self.ap_packets = 0
        self._stop = False
        self._thread = threading.Thread(target=self._run, daemon=True)

    @property
    def ap_port(self) -> int:
        return int(self.from_ap.getsockname()[1])

    def start(self) -> None:
        self._thread.start()

    def stop(self) -> None:
        self._stop = True
        self._thread.join(timeout=2)
        self.from_ap.close()
        self.to_companion.close()

    def _run(self) -> None:
        import select

        while not self._stop:
            ready, _, _ = select.select([self.from_ap, self.to_companion], [], [], 0.05)
            for s in ready:
                data, addr = s.recvfrom(65536)
                if s is self.from_ap:
                    self.ap_addr = addr
                    self.ap_packets += 1
                    self.last_ap_packet = time.monotonic()
                    self.to_companion.sendto(data, ("127.0.0.1", self.companion_port))
                else:
                    now = time.monotonic()
                    for m in self.codec.parse_buffer(data) or []:
                        self.messages.append((now, m))
                    if self.ap_addr is not None:
                        self.from_ap.sendto(data, self.ap_addr)

    def of(self, name: str) -> list[tuple[float, Any]]:
        return [(t, m) for t, m in self.messages if m.get_type() == name]


def _run(tmp_path: Path, autopilot: str, mode: str, seconds: float, ap_args: list[str]) -> tuple[Relay, dict, dict]:
    _tools()
    relay = Relay()
    relay.start()
    frames = f"tcp://127.0.0.1:{_free_port(socket.SOCK_STREAM)}"
    ap_json, c_json = tmp_path / "ap.json", tmp_path / "companion.json"
    ap = subprocess.Popen(
        [str(AUTOPILOT), "--autopilot", autopilot, "--mavlink", f"udpout:127.0.0.1:{relay.ap_port}",
         "--frames", frames, "--duration", str(seconds + 3.0), "--json", str(ap_json), *ap_args],
        stderr=subprocess.DEVNULL)
    try:
        time.sleep(0.3)
        companion = subprocess.run(
            [str(COMPANION), "--autopilot", autopilot, "--mode", mode, "--engage", "auto",
             "--mavlink", f"udpin:127.0.0.1:{relay.companion_port}", "--camera", frames,
             "--duration", str(seconds), "--json", str(c_json)],
            capture_output=True, text=True, timeout=seconds + 30)
        assert companion.returncode == 0, companion.stderr
        ap.wait(timeout=30)
    finally:
        if ap.poll() is None:
            ap.kill()
        relay.stop()
    return relay, json.loads(c_json.read_text()), json.loads(ap_json.read_text())


def _rate(samples: list[tuple[float, Any]], t0: float, t1: float) -> float:
    n = sum(1 for t, _ in samples if t0 <= t <= t1)
    return n / (t1 - t0)


@pytest.mark.parametrize("autopilot", ["px4", "ardupilot"])
def test_precision_landing_stream(tmp_path: Path, autopilot: str) -> None:
    relay, comp, ap = _run(tmp_path, autopilot, "precland", 5.0, ["--deck", "0.5", "0.2"])
    targets = relay.of("LANDING_TARGET")
    assert len(targets) > 60, comp
    t0, t1 = targets[0][0], targets[-1][0]
    assert _rate(targets, t0 + 0.5, t1) >= 20.0  # the camera rate (30 Hz)
    heartbeats = relay.of("HEARTBEAT")
    assert all(m.type == mav.MAV_TYPE_ONBOARD_CONTROLLER for _, m in heartbeats)
    assert 0.7 <= _rate(heartbeats, heartbeats[0][0], heartbeats[-1][0] + 1e-3) <= 1.5
    assert relay.of("TIMESYNC"), "the companion sends TIMESYNC requests and answers"
    now_us = time.monotonic_ns() / 1000
    for _, m in targets:
        assert m.position_valid == 1 and m.type == mav.LANDING_TARGET_TYPE_VISION_FIDUCIAL
        if autopilot == "px4":
            # The deck's absolute position in the local frame; stamp on the companion's clock.
            assert m.frame == mav.MAV_FRAME_LOCAL_NED
            assert abs(m.x - 0.5) < 0.2 and abs(m.y - 0.2) < 0.2 and abs(m.z) < 0.3
            assert abs(m.time_usec - now_us) < 30e6
        else:
            # Relative to the vehicle in body FRD, distance the norm; stamp on the autopilot's
            # clock (it booted 10 s before its first step: far from the companion's).
            assert m.frame == mav.MAV_FRAME_BODY_FRD
            norm = (m.x**2 + m.y**2 + m.z**2) ** 0.5
            assert abs(m.distance - norm) < 1e-3 * max(1.0, norm)
            assert m.z > 0.0
            assert 9e6 < m.time_usec < 60e6
    modes = [m for _, m in relay.of("COMMAND_LONG") if m.command == mav.MAV_CMD_DO_SET_MODE]
    assert modes, "the companion asked for the landing mode"
    if autopilot == "px4":
        assert (modes[0].param2, modes[0].param3) == (4, 9)  # AUTO.PRECLAND
        assert ap["mode"] == "AUTO.PRECLAND"
    else:
        assert modes[0].param2 == 9  # LAND
        assert ap["mode"] == "LAND"
    assert ap["landing_targets_rejected"] == 0 and ap["landing_targets"] > 60
    # The emulated precision landing flew over the deck.
    assert abs(ap["position_m"][0] - 0.5) < 0.2 and abs(ap["position_m"][1] - 0.2) < 0.2
    print(f"\n{autopilot}: frame to LANDING_TARGET median {comp['frame_to_output']['median_ms']:.1f} ms, "
          f"p95 {comp['frame_to_output']['p95_ms']:.1f} ms (under load)")


@pytest.mark.parametrize("autopilot", ["px4", "ardupilot"])
def test_visual_servoing_stream(tmp_path: Path, autopilot: str) -> None:
    # The deck far away: the mission hovers, streaming (zero) set-points, engaged.
    relay, comp, ap = _run(tmp_path, autopilot, "servo", 4.0, ["--deck", "60", "60"])
    sps = relay.of("SET_POSITION_TARGET_LOCAL_NED")
    assert sps
    assert _rate(sps, sps[0][0] + 0.2, sps[-1][0]) >= 20.0
    gaps = [b[0] - a[0] for a, b in zip(sps, sps[1:])]
    assert max(gaps) < 0.1
    for _, m in sps:
        assert m.coordinate_frame == mav.MAV_FRAME_LOCAL_NED and m.type_mask == 0x05C7
        assert all(abs(v) <= 8.5 for v in (m.vx, m.vy, m.vz))
    modes = [m for _, m in relay.of("COMMAND_LONG") if m.command == mav.MAV_CMD_DO_SET_MODE]
    assert modes
    # Streaming started before the mode request (PX4 requires it).
    first_mode = next(t for t, m in relay.of("COMMAND_LONG") if m.command == mav.MAV_CMD_DO_SET_MODE)
    assert sps[0][0] < first_mode - 0.5
    assert ap["mode_changes"] >= 1
    assert ap["mode_changes_denied"] == 0 and ap["setpoints_rejected"] == 0
    # The telemetry the controllers run on, asked for at 100 Hz (SET_MESSAGE_INTERVAL, 10 ms).
    intervals = {int(m.param1): m.param2 for _, m in relay.of("COMMAND_LONG")
                 if m.command == mav.MAV_CMD_SET_MESSAGE_INTERVAL}
    assert intervals == {mav.MAVLINK_MSG_ID_ATTITUDE: 10000.0,
                         mav.MAVLINK_MSG_ID_LOCAL_POSITION_NED: 10000.0,
                         mav.MAVLINK_MSG_ID_GIMBAL_DEVICE_ATTITUDE_STATUS: 10000.0}, intervals
    # The emulator outlives the companion by about 2.5 s (more than the companion's start-up on a
    # loaded machine): PX4 fails safe from OFFBOARD to AUTO.LOITER once the set-points stop
    # (COM_OF_LOSS_T = 1 s); ArduPilot stays in GUIDED, its target zeroed.
    if autopilot == "px4":
        assert ap["mode"] == "AUTO.LOITER" and ap["failsafe"]
    else:
        assert ap["mode"] == "GUIDED"
    gimbal = relay.of("GIMBAL_MANAGER_SET_PITCHYAW")
    assert gimbal and all(-1.58 <= m.pitch <= 0.53 for _, m in gimbal)
    assert comp["state"] == "engaged"


def _hold_after(relay: Relay, t_event: float) -> float:
    texts = [t for t, m in relay.of("STATUSTEXT") if m.text.startswith("deck: hold") and t >= t_event - 0.05]
    assert texts, [m.text for _, m in relay.of("STATUSTEXT")]
    return texts[0] - t_event


def test_link_loss_holds_within_half_a_second(tmp_path: Path) -> None:
    relay, comp, ap = _run(tmp_path, "px4", "servo", 5.0, ["--deck", "60", "60", "--telemetry-stop", "3"])
    delay = _hold_after(relay, relay.last_ap_packet)
    assert comp["hold_reason"] == "telemetry lost"
    assert delay <= 0.5, delay
    # The hold request went out (AUTO.LOITER) and the stream turned to zero velocity.
    hold = [m for _, m in relay.of("COMMAND_LONG")
            if m.command == mav.MAV_CMD_DO_SET_MODE and (m.param2, m.param3) == (4, 3)]
    assert hold
    after = [m for t, m in relay.of("SET_POSITION_TARGET_LOCAL_NED") if t > relay.last_ap_packet + delay]
    assert all(m.vx == 0 and m.vy == 0 and m.vz == 0 for m in after)
    print(f"\nlink loss -> hold: {1e3 * delay:.0f} ms")


def test_camera_loss_holds_within_half_a_second(tmp_path: Path) -> None:
    relay, comp, ap = _run(tmp_path, "ardupilot", "precland", 5.0, ["--deck", "0.5", "0.2", "--camera-stop", "3"])
    targets = relay.of("LANDING_TARGET")
    assert targets
    delay = _hold_after(relay, targets[-1][0])
    assert comp["hold_reason"] == "camera lost"
    assert delay <= 0.5, delay
    assert ap["mode"] == "LOITER"
    print(f"\ncamera loss -> hold: {1e3 * delay:.0f} ms")
