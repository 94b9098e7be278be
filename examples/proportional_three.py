#!/usr/bin/python3
"""A tension controller written from scratch: three robots turn the block 90
degrees in place (scenarios/spatial/turn_three_velocity.yaml). The built-in
grasp controller says which tension each tether should carry; each robot
drives forward in proportion to its tension error and steers to keep its
tether straight behind it.

    /usr/bin/python3 examples/proportional_three.py [--gain M_S_PER_N] [--set key=value ...] [--out DIR]
"""
from __future__ import annotations

import argparse
import math
import os
from typing import Callable, List, Optional, Sequence

import numpy as np
import tethersim

HERE = os.path.dirname(os.path.abspath(__file__))
# The scenarios beside examples/, in the source tree and installed (share/tethersim/).
SCENARIOS = os.path.join(HERE, "..", "scenarios")
SCENE = os.path.join(SCENARIOS, "spatial", "turn_three_velocity.yaml")


def proportional_controller(sim: tethersim.Simulation, robots: List[int], tethers: List[int], gain_m_s_N: float = 0.5,
                            steer_1_s: float = 2.0, wheel_radius_m: float = 0.025, half_track_m: float = 0.065,
                            max_rad_s: float = 8.0) -> Callable[[tethersim.Simulation], None]:
    """controller(sim) for sim.run: robot robots[k] pulls tether tethers[k]."""
    for r in robots:
        sim.use_builtin(r, False)

    def control(sim: tethersim.Simulation) -> None:
        s = sim.state()
        error_N = s["desired_tension"][tethers] - s["tether_tension"][tethers]
        forward = np.clip(gain_m_s_N * error_N / wheel_radius_m, -max_rad_s, max_rad_s)
        away = s["robot_hitch"][robots, :2] - s["tether_block_attach"][tethers, :2]
        heading_error = np.arctan2(away[:, 1], away[:, 0]) - s["robot_heading"][robots]
        heading_error = (heading_error + math.pi) % (2 * math.pi) - math.pi
        steer = steer_1_s * heading_error * half_track_m / wheel_radius_m
        for k, r in enumerate(robots):
            sim.set_wheel_speeds(r, np.clip(forward[k] - steer[k], -max_rad_s, max_rad_s),
                                 np.clip(forward[k] + steer[k], -max_rad_s, max_rad_s))

    return control


def run(overrides: Sequence[str] = (), gain_m_s_N: float = 0.5, out: Optional[str] = None) -> tethersim.RunResult:
    scenario = tethersim.load(SCENE, list(overrides))
    sim = tethersim.Simulation(scenario)
    robots: List[int] = []
    for t in range(len(scenario.tethers)):
        r = scenario.tether_robot(t)
        if r is None:
            raise ValueError("%s: tether %s holds no robot" % (SCENE, scenario.tethers[t]))
        robots.append(r)
    m = scenario.robot_model
    control = proportional_controller(sim, robots, list(range(len(robots))), gain_m_s_N,
                                      wheel_radius_m=m["wheel_radius_m"], half_track_m=0.5 * m["track_m"],
                                      max_rad_s=m["max_wheel_speed_rad_s"])
    return sim.run(out=out, controller=control)


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--gain", type=float, default=0.5, help="forward speed per N of tension error [m/s/N]")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--out")
    a = p.parse_args()
    r = run(a.set, a.gain, a.out)
    print("converged: %s, settle time %s s, final yaw error %+.4f rad, %.1f s simulated at %.1fx real time"
          % (r["converged"], r["settle_time_s"], r["final_yaw_error_rad"], r["simulated_s"], r["real_time_factor"]))
