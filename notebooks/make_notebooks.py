"""Writes the notebooks of this folder (cells only, no outputs): .venv/bin/python notebooks/make_notebooks.py"""
from pathlib import Path

import nbformat as nbf

HERE = Path(__file__).resolve().parent

def nb(cells, path):
    n = nbf.v4.new_notebook()
    n.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    n.cells = [nbf.v4.new_markdown_cell(c[3:]) if c.startswith("md:") else nbf.v4.new_code_cell(c) for c in cells]
    nbf.write(n, path)

nb([
"""md:# Deck detection on the MBZIRC frames

Loads the annotated frames (folder from `DECK_DATASET_DIR`, default `../shared/datasets/mbzirc`
relative to the repository root), runs `deck.DeckDetector` on every frame, draws detections
(red) against the annotations (green), and plots the latency histogram and the per-sequence F1
with the authors' matching rule. `DECK_NB_STEP=n` keeps every n-th frame for a quicker run.""",
"""import os
import numpy as np
import matplotlib
import matplotlib.pyplot as plt
import deck

data_dir = deck.datasets.default_dataset_dir()
step = int(os.environ.get("DECK_NB_STEP", "1"))
print("deck", deck.__version__, "| data:", data_dir, "| step:", step)
dataset = deck.load_dataset(data_dir)
for p in dataset.problems:
    print("problem:", p)
print(len(dataset.sequences), "sequences,", sum(len(s) for s in dataset.sequences), "frames")""",
"""detector = deck.DeckDetector(deck.DeckDetectorParams())   # MBZIRC defaults
results = deck.datasets.evaluate(dataset.sequences, detector, step=step)
def fmt(v):  # a ratio without a denominator is None (n/a), never 0 or 1
    return "   n/a" if v is None else f"{v:6.3f}"
print(f"{'sequence':34s} {'frames':>6s} {'P':>6s} {'R':>6s} {'F1':>6s} {'p99 ms':>7s}")
for r in results:
    m = r.metrics
    print(f"{r.name:34s} {m.frames:6d} {fmt(m.precision)} {fmt(m.recall)} {fmt(m.f1)} {m.latency_ms.p99:7.2f}")
total = deck.MetricsAccumulator()
for r in results:
    total.merge(r.accumulator)
overall = total.compute()
print("overall:", {k: overall.to_dict()[k] for k in ("tp", "fp", "fn", "tn", "precision", "recall", "f1")})""",
"""md:## Overlays
A few positive frames from different sequences: annotation (green) and detection (red).""",
"""picks = []
for r in results:
    pos = [f for f in r.frames if f.entry.truth == deck.Truth.POSITIVE]
    if pos:
        picks.append(pos[len(pos) // 2])
picks = picks[:6]
fig, axes = plt.subplots(2, 3, figsize=(15, 6))
for ax, f in zip(axes.flat, picks):
    img = deck.imread(f.entry.path)
    ax.imshow(img, cmap="gray", vmin=0, vmax=255)
    t = f.entry.ellipse.to_ellipse().points(200)
    ax.plot(*np.vstack([t, t[:1]]).T, "g-", lw=1.5, label="truth")
    if f.detection is not None:
        d = f.detection.ellipse.points(200)
        ax.plot(*np.vstack([d, d[:1]]).T, "r--", lw=1.5, label="detection")
    ok = "match" if f.outcome.match.match else ("miss" if f.detection is None else "no match")
    ax.set_title(f"{f.entry.name} ({ok})", fontsize=9)
    ax.set_xlim(0, img.shape[1]); ax.set_ylim(img.shape[0], 0); ax.axis("off")
for ax in list(axes.flat)[len(picks):]:
    ax.axis("off")
axes.flat[0].legend(loc="lower left", fontsize=8)
plt.tight_layout()
plt.show()""",
"""md:## Latency and per-sequence F1
Latency is the wall time of `detect` seen from Python (numpy in, no copy, GIL released).""",
"""lat = np.array([f.latency_ms for r in results for f in r.frames if not f.outcome.failed])
fig, (a1, a2) = plt.subplots(1, 2, figsize=(14, 4))
a1.hist(lat, bins=60, color="tab:blue")
s = deck.summarize_latency(lat)
for v, name in ((s.median, "median"), (s.p99, "p99")):
    a1.axvline(v, color="k", ls="--", lw=1)
    a1.text(v, a1.get_ylim()[1] * 0.9, f" {name} {v:.2f} ms", fontsize=8)
a1.set_xlabel("detect() latency, ms"); a1.set_ylabel("frames"); a1.set_title("Latency")
names = [r.name for r in results]
a2.barh(names, [r.metrics.f1 or 0.0 for r in results], color="tab:green")
a2.set_xlim(0, 1); a2.set_xlabel("F1"); a2.set_title(f"Per-sequence F1 (overall {overall.f1:.3f})")
a2.invert_yaxis()
plt.tight_layout()
plt.show()
print(s)""",
], str(HERE / "detect_mbzirc.ipynb"))

nb([
"""md:# IBVS on a moving deck: a kinematic loop

A synthetic truck carries the deck forward at constant speed; the UAV is a pure velocity
integrator (the command is its velocity, no dynamics, no delay) with the camera on a gimbal
looking straight down. Each step projects the deck's outer ring circle into the camera
(`deck.servo.project_circle`), feeds the ellipse and the truck's velocity (feed-forward) to
`deck.servo.Ibvs`, and integrates the saturated command. Frames: levelled body frame FRD (x
forward, y right, z down), here with zero yaw so the body and world axes coincide.""",
"""import numpy as np
import matplotlib.pyplot as plt
import deck
from deck import servo

K = deck.CameraIntrinsics(380.0, 380.0, 320.0, 180.0, 640, 360)
params = servo.IbvsParams(deck_radius_m=0.6, landing_height_m=0.5, lam=2.0)  # gain 1/s
ibvs = servo.Ibvs(params, K)
gimbal = params.landing_gimbal                  # looking down, held fixed here
T_body_cam = servo.body_from_camera(gimbal, params.t_body_cam_m).matrix()
print("s* ellipse:", ibvs.desired_ellipse(), "Z* =", round(ibvs.desired_depth_m(), 3), "m")""",
"""dt, v_truck = 1 / 30, np.array([3.0, 0.0, 0.0])   # m/s along world x
p_uav = np.array([-1.5, 0.6, -4.0])               # world, z down: 4 m above the deck plane
p_deck0 = np.array([0.0, 0.0, 0.0])
log = []
for k in range(int(12 / dt)):
    t = k * dt
    p_deck = p_deck0 + v_truck * t
    T_world_body = np.eye(4); T_world_body[:3, 3] = p_uav
    T_world_deck = np.eye(4); T_world_deck[:3, 3] = p_deck
    T_cam_deck = np.linalg.inv(T_world_body @ T_body_cam) @ T_world_deck
    e = servo.project_circle(K, servo.Pose3.from_matrix(T_cam_deck), params.deck_radius_m)
    if e is None:
        print(f"t={t:.2f} s: deck not imaged"); break
    cmd = ibvs.compute(servo.IbvsInput(deck_px=e, gimbal=gimbal, v_ff_body_m_s=list(v_truck)))
    if not cmd.ok():
        print("servo:", cmd.status); break
    v = np.array(cmd.cmd.v_body_m_s)
    rel = p_uav - p_deck
    log.append((t, *rel, *v, cmd.error_norm, e.cx, e.cy, e.a))
    if cmd.error_norm < 1e-3:
        break
    p_uav = p_uav + v * dt
log = np.array(log)
print(f"{len(log)} steps, final error {log[-1, 7]:.4f}, UAV relative to the deck (m): {np.round(log[-1, 1:4], 3)}")""",
"""t = log[:, 0]
fig, ax = plt.subplots(1, 3, figsize=(16, 4))
ax[0].plot(t, log[:, 1], label="x rel (fwd)"); ax[0].plot(t, log[:, 2], label="y rel (right)")
ax[0].plot(t, -log[:, 3], label="height above deck")
ax[0].set_xlabel("t, s"); ax[0].set_ylabel("m"); ax[0].legend(); ax[0].set_title("UAV relative to the deck")
ax[1].plot(t, log[:, 4], label="vx"); ax[1].plot(t, log[:, 5], label="vy"); ax[1].plot(t, log[:, 6], label="vz (down)")
ax[1].axhline(v_truck[0], color="k", ls=":", lw=1)
ax[1].set_xlabel("t, s"); ax[1].set_ylabel("m/s"); ax[1].legend(); ax[1].set_title("Command (body FRD)")
ax[2].semilogy(t, log[:, 7]); ax[2].set_xlabel("t, s"); ax[2].set_title("|s - s*|")
plt.tight_layout(); plt.show()""",
"""fig, ax = plt.subplots(figsize=(6, 3.6))
ax.plot(log[:, 8], log[:, 9], "b-", lw=1)
s_star = ibvs.desired_ellipse()
ax.plot(log[0, 8], log[0, 9], "bo", label="start")
ax.plot(s_star.cx, s_star.cy, "r+", ms=12, label="s* centre")
ax.set_xlim(0, K.width); ax.set_ylim(K.height, 0); ax.set_aspect("equal"); ax.legend()
ax.set_title("Deck centre in the image")
plt.show()""",
], str(HERE / "ibvs_moving_deck.ipynb"))

nb([
"""md:# A simulated truck pass at 15 km/h

`deck.sim` runs the closed loop of the C++ library on rendered frames: a UAV hovers over a
straight road, the truck with the deck passes under it, the lasers trigger the mission, and
tracker -> IBVS + gimbal law -> mission drive the UAV until touchdown: by default a rigid-body
quadrotor whose PX4-like inner loops follow the velocity set-point (it tilts to accelerate;
the camera on its pitch-only gimbal rolls with it). A run depends only on (params, seed).
World frame: x along the road, y to the right, z down (m).""",
"""import numpy as np
import matplotlib.pyplot as plt
import deck
from deck import sim

params = sim.ScenarioParams.for_speed(15.0)
result, trace = sim.run_truck_pass_traced(params, seed=7, sample_every=10)
print(result.outcome, "|", result.detail, "| trigger:", result.trigger)
print(f"time to land {result.time_to_land_s:.2f} s, touchdown error {result.touchdown_error_m:.3f} m, "
      f"v_rel {result.v_rel_horizontal_m_s:.2f} m/s horizontal, {result.v_rel_vertical_m_s:.2f} m/s vertical, "
      f"detection rate {result.detection_rate:.2f}")
print(f"vehicle {result.vehicle}, tilt at contact {np.degrees(result.contact_tilt_rad):.1f} deg, "
      f"max roll in flight {np.degrees(np.abs(trace.roll_rad).max()):.1f} deg")
print(trace)""",
"""md:## Trajectories (top view), position error and altitude
The error is the horizontal distance between the UAV's body origin and the deck centre (true
states); the dotted line marks the mission trigger.""",
"""t, uav, dk = trace.t_s, trace.uav_w, trace.deck_w
err = np.hypot(*(uav[:, :2] - dk[:, :2]).T)
fig, ax = plt.subplots(1, 3, figsize=(17, 4.2))
ax[0].plot(dk[:, 0], dk[:, 1], "tab:orange", lw=2, label="deck")
ax[0].plot(uav[:, 0], uav[:, 1], "tab:blue", lw=1.5, label="UAV")
ax[0].plot(uav[0, 0], uav[0, 1], "bo", label="UAV start")
ax[0].plot(uav[-1, 0], uav[-1, 1], "kx", ms=10, label="end")
ax[0].set_xlabel("x along the road, m"); ax[0].set_ylabel("y (right), m"); ax[0].invert_yaxis()
ax[0].legend(fontsize=8); ax[0].set_title("Top view")
ax[1].plot(t, err, "tab:red")
ax[1].set_xlabel("t, s"); ax[1].set_ylabel("m"); ax[1].set_title("Horizontal UAV - deck distance")
ax[2].plot(t, -uav[:, 2], "tab:blue", label="UAV")
ax[2].plot(t, -dk[:, 2], "tab:orange", label="deck")
ax[2].set_xlabel("t, s"); ax[2].set_ylabel("altitude above ground, m"); ax[2].legend(); ax[2].set_title("Altitude")
for a in ax[1:]:
    if result.t_trigger_s >= 0:
        a.axvline(result.t_trigger_s, color="k", ls=":", lw=1)
plt.tight_layout(); plt.show()""",
"""md:## What the pipeline saw
Per processed frame: the UAV's position in the deck frame (truth) and whether the tracker
detected the deck.""",
"""ft = trace.frame_t_s
detected = trace.track_status == int(deck.TrackStatus.DETECTED)
fig, ax = plt.subplots(figsize=(10, 3.6))
for i, name in enumerate(("x (forward)", "y (right)", "z (down)")):
    ax.plot(ft, trace.uav_in_deck_m[:, i], label=name)
ax.plot(ft[detected], np.zeros(detected.sum()), "g|", ms=8, label="deck detected")
ax.set_xlabel("t, s"); ax.set_ylabel("m"); ax.legend(fontsize=8); ax.set_title("UAV in the deck frame")
plt.tight_layout(); plt.show()""",
], str(HERE / "sim_truck_pass.ipynb"))
