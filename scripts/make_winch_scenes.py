#!/usr/bin/env python3
"""Writes scenarios/winch/: the report's ten experiments of scenarios/paper/
done with two fixed winches where the robots' hitches start, each task with
the winches' torque tracker (a direct force source) and their speed tracker.
The geometry and the targets are the paper scenes'; run from the repository
root. Standard library only."""
import math
import os

# The paper scenes' robots (x, heading) and the robot model's hitch (config/robot.yaml).
HITCH_X, WHEEL_R = -0.10, 0.025
ROBOTS = [(-0.75, math.pi), (0.80, 0.0)]
TASKS = [  # name, thesis section's words, target angle, target dx
    ("rotate", "-0.5 rad", -0.5, 0.0),
    ("translate", "0.3 m with -0.08 rad", -0.08, 0.3),
    ("rotate_translate_04", "-0.4 rad and 0.3 m", -0.4, 0.3),
    ("rotate_translate_05", "-0.5 rad and 0.3 m", -0.5, 0.3),
    ("rotate_translate_06", "-0.6 rad and 0.3 m", -0.6, 0.3),
]
TRACKERS = {"torque": "drum torque = desired tension x drum radius (a direct force source)",
            "speed": "drum speed proportional to the tension error"}


def drum(x, heading):
    return (x + HITCH_X * math.cos(heading), HITCH_X * math.sin(heading) + 0.0, WHEEL_R)


def scene(task, words, angle, dx, tracker):
    d1, d2 = drum(*ROBOTS[0]), drum(*ROBOTS[1])
    fmt = lambda p: "[%.4f, %.4f, %.4f]" % (p[0], abs(p[1]) if abs(p[1]) < 1e-12 else p[1], p[2])
    return f"""# Thesis section 4.2, {words}, with two fixed winches where the paper
# scene's robots hitch their tethers, and the winches' {tracker} tracker:
# {TRACKERS[tracker]}. Written by scripts/make_winch_scenes.py.
name: {task}_{tracker}
# 120 s, not the paper scenes' 200: the slowest of these settles in 46.2 s
# at the tightened tolerances, and 73 s more show that it stays (docs/winches.md).
duration_s: 120.0
tethers:
  - name: tether1
    length_m: 0.7419
    block_point_m: [-0.15, 0.0, 0.25]
    end: {{type: winch, point_m: {fmt(d1)}, winch: {{reel_in_max_m: 0.3}}}}
  - name: tether2
    length_m: 0.5527
    block_point_m: [0.15, 0.0, -0.25]
    end: {{type: winch, point_m: {fmt(d2)}, winch: {{reel_in_max_m: 0.36}}}}
control:
  enabled: true
  target_angle_rad: {angle}
  target_dx_m: {dx}
  winch_tracker: {{type: {tracker}}}
  # Winches deliver the asked tensions, so nothing but the rule moves the
  # block: integral action on x over a wide window takes it the last way
  # against the friction the allocation's model misses (docs/winches.md).
  x_integral_N_m_s: 0.5
  integral_window_m: 0.5
"""


def main():
    os.makedirs("scenarios/winch", exist_ok=True)
    for task, words, angle, dx in TASKS:
        for tracker in TRACKERS:
            with open(f"scenarios/winch/{task}_{tracker}.yaml", "w") as f:
                f.write(scene(task, words, angle, dx, tracker))


if __name__ == "__main__":
    main()
