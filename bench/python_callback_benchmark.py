#!/usr/bin/python3
"""The cost of a Python controller at 100 Hz: the real-time factor of the
same run (scenarios/paper/rotate_velocity.yaml, 20 s simulated, 1 ms steps,
control at 100 Hz) without a Python callback, with one that does nothing,
with one that reads the state, and with the Python velocity tracker
(examples/velocity_tracker.py) driving both robots. One process; each case
run `--repeat` times, interleaved. Reported: the best wall and CPU seconds
of each case, the median over the repetitions of its CPU time over the
baseline's in the same repetition (so that a load that comes and goes on the
machine cancels out), and the time spent inside the callbacks' Python code,
measured around each call.

    /usr/bin/python3 bench/python_callback_benchmark.py [--duration 20] [--repeat 3]
"""
import argparse
import os
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "examples"))
import tethersim  # noqa: E402
import velocity_tracker  # noqa: E402


def case_none(scenario, sim):
    return None


def case_noop(scenario, sim):
    return lambda sim: None


def case_state(scenario, sim):
    return lambda sim: sim.state()


def case_tracker(scenario, sim):
    return velocity_tracker.make_controller(scenario, sim)


def timed(controller, spent):
    """controller with the seconds inside it added to spent[0]."""
    if controller is None:
        return None

    def wrapped(sim):
        t0 = time.perf_counter()
        controller(sim)
        spent[0] += time.perf_counter() - t0

    return wrapped


CASES = [("built-in controllers only", case_none), ("+ a Python callback that does nothing", case_noop),
         ("+ a callback that reads sim.state()", case_state), ("Python velocity trackers", case_tracker),
         ("the same, stepped by a Python loop", None)]


def loop_run(scenario, sim, spent):
    """The MuJoCo way: the user's loop calls the controller and sim.step(control_every)."""
    controller = case_tracker(scenario, sim)
    end = round(scenario["duration_s"] / sim.time_step)
    n = 0
    while sim.steps < end:
        t0 = time.perf_counter()
        controller(sim)
        spent[0] += time.perf_counter() - t0
        sim.step(min(sim.control_every, end - sim.steps))
        n += 1
    return {"steps": sim.steps, "calls": n}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duration", type=float, default=20.0)
    p.add_argument("--repeat", type=int, default=3)
    a = p.parse_args()
    path = os.path.join(HERE, "..", "scenarios", "paper", "rotate_velocity.yaml")
    scenario = tethersim.load(path, ["duration_s=%g" % a.duration])
    wall = {name: float("inf") for name, _ in CASES}
    cpu = dict(wall)
    inside = dict(wall)
    ratios = {name: [] for name, _ in CASES}
    calls = {}
    for _ in range(a.repeat):
        this = {}
        for name, make in CASES:
            sim = tethersim.Simulation(scenario)
            spent = [0.0]
            controller = timed(make(scenario, sim), spent) if make else None
            t0, c0 = time.perf_counter(), time.process_time()
            r = sim.run(controller=controller) if make else loop_run(scenario, sim, spent)
            wall[name] = min(wall[name], time.perf_counter() - t0)
            this[name] = time.process_time() - c0
            cpu[name] = min(cpu[name], this[name])
            inside[name] = min(inside[name], spent[0])
            calls[name] = r["calls"] if not make else 0 if controller is None else -(-r["steps"] // sim.control_every)
        for name, _ in CASES:
            ratios[name].append(this[name] / this[CASES[0][0]])
    base_wall = wall[CASES[0][0]]
    print("rotate_velocity, %g s simulated, control at %g Hz (%d calls), best of %d (tethersim %s)"
          % (a.duration, scenario["control.rate_hz"], max(calls.values()), a.repeat, tethersim.__version__))
    print("(in the Python loop the built-in grasp controller still runs inside step(); its trackers are off)")
    print("%-38s %7s %6s %6s %7s %9s %13s" % ("case", "wall s", "RTF", "ratio", "CPU s", "med ratio", "in Python us"))
    for name, _ in CASES:
        per_call = inside[name] / calls[name] * 1e6 if calls[name] else 0.0
        median = statistics.median(ratios[name])
        print("%-38s %7.2f %6.2f %6.3f %7.2f %9.3f %13.1f" % (name, wall[name], a.duration / wall[name],
              wall[name] / base_wall, cpu[name], median, per_call))


if __name__ == "__main__":
    main()
