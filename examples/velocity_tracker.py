#!/usr/bin/python3
"""The report's velocity tension tracker (thesis ch. 3.2; src/control/tension_tracker.cpp)
written in Python: each robot drives its wheels from its own tether's desired
tension (the built-in grasp controller's) and measured tension, steering to
keep its tether in line behind it. The built-in trackers are switched off.

    /usr/bin/python3 examples/velocity_tracker.py [SCENARIO] [--set key=value ...] [--out DIR]

prints the settle time; with the default scenario (scenarios/paper/rotate_velocity.yaml)
it converges as `tethersim run` does.
"""
from __future__ import annotations

import argparse
import math
import os
import sys
from typing import Any, Callable, List, Mapping, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt
import tethersim

HERE = os.path.dirname(os.path.abspath(__file__))
# The scenarios beside examples/, in the source tree and installed (share/tethersim/).
SCENARIOS = os.path.join(HERE, "..", "scenarios")
DEFAULT = os.path.join(SCENARIOS, "paper", "rotate_velocity.yaml")


def clamp(x: float, lo: float, hi: float) -> float:
    return min(max(x, lo), hi)


class VelocityTracker:
    """One robot's tracker: tension error -> chassis step -> wheel speed targets [rad/s]."""

    def __init__(self, cfg: Mapping[str, Any], robot_model: Mapping[str, Any], dt_s: float) -> None:
        self.cfg = cfg
        self.r: float = robot_model["wheel_radius_m"]
        self.half_track: float = 0.5 * robot_model["track_m"]
        self.max_speed: float = robot_model["max_wheel_speed_rad_s"]
        self.dt = dt_s
        self.filtered: Optional[float] = None   # low-passed measured tension [N]

    def update(self, desired_N: float, measured_N: float, heading_error_rad: float) -> Tuple[float, float]:
        c = self.cfg
        if self.filtered is None:
            self.filtered = measured_N
        else:
            a: float = self.dt / (c["error_filter_s"] + self.dt) if c["error_filter_s"] > 0 else 1.0
            self.filtered += a * (measured_N - self.filtered)
        e = desired_N - self.filtered
        step: float = 0.0 if abs(e) <= c["tension_tolerance_N"] else c["step_gain_m_N"] * e
        if e < 0:
            step *= c["overshoot_scale"]
        value = clamp(c["position_gain_1_s"] * step / self.r, -self.max_speed, self.max_speed)
        steer = c["steer_gain_1_s"] * heading_error_rad * self.half_track / self.r
        return (clamp(value - steer, -self.max_speed, self.max_speed),
                clamp(value + steer, -self.max_speed, self.max_speed))


def heading_error(heading: float, attach: npt.NDArray[np.float64], hitch: npt.NDArray[np.float64]) -> float:
    """The heading from the block attachment to the hitch, minus the robot's, wrapped to [-pi, pi]."""
    dx, dy = hitch[0] - attach[0], hitch[1] - attach[1]
    if math.hypot(dx, dy) < 1e-9:
        return 0.0
    return math.remainder(math.atan2(dy, dx) - heading, 2.0 * math.pi)


def make_controller(scenario: tethersim.Scenario, sim: tethersim.Simulation) -> Callable[[tethersim.Simulation], None]:
    """The controller for sim.run: a Python tracker per robot that holds a tether."""
    dt = sim.control_every * sim.time_step
    pairs: List[Tuple[int, int, VelocityTracker]] = []   # (tether index, robot index, tracker)
    for t in range(len(scenario.tethers)):
        r = scenario.tether_robot(t)
        if r is not None:
            pairs.append((t, r, VelocityTracker(scenario.tracker(r), scenario.robot_model, dt)))
            sim.use_builtin(r, False)

    def control(sim: tethersim.Simulation) -> None:
        s = sim.state()
        measured = s["tether_block_end"] if scenario["control.measured_tension"] == "block_end" else s["tether_tension"]
        for t, r, tracker in pairs:
            he = heading_error(s["robot_heading"][r], s["tether_block_attach"][t], s["robot_hitch"][r])
            left, right = tracker.update(s["desired_tension"][t], measured[t], he)
            sim.set_wheel_speeds(r, left, right)

    return control


def run(path: str = DEFAULT, overrides: Sequence[str] = (), out: Optional[str] = None) -> tethersim.RunResult:
    scenario = tethersim.load(path, list(overrides))
    sim = tethersim.Simulation(scenario)
    return sim.run(out=out, controller=make_controller(scenario, sim))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenario", nargs="?", default=DEFAULT)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--out")
    a = p.parse_args()
    r = run(a.scenario, a.set, a.out)
    settle_time_s = r["settle_time_s"]   # None exactly when not converged
    if r["converged"] and settle_time_s is not None:
        print("converged: inside the tolerances from t = %.3f s (angle error %+.4f rad, x error %+.4f m), %.1fx real time"
              % (settle_time_s, r["final_angle_error_rad"], r["final_x_error_m"], r["real_time_factor"]))
    else:
        print("NOT converged after %.1f s" % r["simulated_s"])
        sys.exit(1)


if __name__ == "__main__":
    main()
