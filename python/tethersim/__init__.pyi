"""Type stubs of the tethersim module (python/tethersim_module.cpp): robots
pulling a block through tethers (Bullet), stepped and commanded from Python.
World frame (x along the pulling direction, z up), SI units throughout.
python/tests/test_typing.py checks that these names are the module's."""
import os
from typing import Any, Callable, Dict, List, Literal, Mapping, Optional, Sequence, Tuple, TypedDict, Union

import numpy
import numpy.typing
from typing_extensions import NotRequired

__version__: str

FloatArray = numpy.typing.NDArray[numpy.float64]
# A robot or tether: its name, or its index in scenario order.
Name = Union[str, int]
PathLike = Union[str, bytes, os.PathLike[str], os.PathLike[bytes]]
SupportType = Literal["none", "vertex", "edge", "face"]


class BuildInfo(TypedDict):
    tethersim: str
    commit: str
    bullet: str
    bullet_precision: str
    glpk: str
    clp: str
    compiler: str


build_info: BuildInfo


class Error(Exception):
    """The base of the errors tethersim raises."""


class InputError(Error, ValueError):
    """Bad input: a scenario, a key, an override, or a command's argument."""


class SimulationFault(Error):
    """A simulation broke a limit; the message says which."""


class SchemaKey(TypedDict):
    path: str
    kind: str
    unit: str
    min: NotRequired[float]
    max: NotRequired[float]
    min_open: NotRequired[bool]
    max_open: NotRequired[bool]
    choices: NotRequired[List[str]]
    default: str
    description: str


class Motion(TypedDict):
    motion: str
    needed: bool
    feasible: bool
    margin: float
    unit: str
    limit: str


class Feasibility(TypedDict):
    feasible: bool
    reason: str
    motions: List[Motion]


class AttachmentChoice(TypedDict):
    p_B: List[float]
    azimuth_rad: float
    distance_m: float


class Plan(TypedDict):
    scenario: Scenario
    choices: List[AttachmentChoice]
    feasible: bool
    unbalanced: int
    margin_N: float
    weakest: str
    feasibility: Feasibility


class PlanReport(TypedDict):
    found: bool
    planned: Plan
    evenly_spaced: Plan
    surface_points: int
    candidates: int
    evaluations: int
    moment_arm_m: float


class State(TypedDict):
    """Simulation.state(): K ground contacts, T tethers, R robots."""
    time: float
    block_position: FloatArray
    block_quaternion: FloatArray
    block_angle: float
    block_rpy: FloatArray
    block_linear_velocity: FloatArray
    block_angular_velocity: FloatArray
    contact_points: FloatArray
    contact_normals: FloatArray
    contact_normal_forces: FloatArray
    contact_depths: FloatArray
    support_type: SupportType
    support_centroid: FloatArray
    tether_tension: FloatArray
    tether_block_end: FloatArray
    tether_far_end: FloatArray
    tether_stretch: FloatArray
    tether_winch_length: FloatArray
    tether_winch_speed: FloatArray
    tether_winch_torque: FloatArray
    tether_force_on_block: FloatArray
    tether_direction: FloatArray
    tether_block_attach: FloatArray
    tether_far_attach: FloatArray
    tether_links: FloatArray
    desired_tension: FloatArray
    robot_position: FloatArray
    robot_heading: FloatArray
    robot_forward_speed: FloatArray
    robot_yaw_rate: FloatArray
    robot_hitch: FloatArray
    robot_wheel_speeds: FloatArray
    robot_wheel_torques: FloatArray


class RunResult(TypedDict):
    """Simulation.run(): the keys from converged on only with control."""
    complete: bool
    steps: int
    simulated_s: float
    wall_s: float
    real_time_factor: float
    converged: NotRequired[bool]
    settle_time_s: NotRequired[Optional[float]]
    final_angle_error_rad: NotRequired[float]
    final_x_error_m: NotRequired[float]
    final_yaw_error_rad: NotRequired[float]
    final_position_error_m: NotRequired[FloatArray]


# What run() calls at each control step: controller(sim), or
# controller(time, state) when it takes two positional arguments.
Controller = Union[Callable[[Simulation], object], Callable[[float, State], object]]


class Scenario:
    """A validated scenario, immutable (tethersim.load)."""

    @property
    def name(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def overrides(self) -> List[str]: ...
    @property
    def robots(self) -> List[str]: ...
    @property
    def tethers(self) -> List[str]: ...
    @property
    def robot_model(self) -> Dict[str, Any]: ...
    def tracker(self, robot: Name) -> Dict[str, Any]: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def __getitem__(self, key: str) -> Any: ...
    def tether_robot(self, tether: Name) -> Optional[int]: ...


class Simulation:
    """One simulation of a scenario, with its own world."""

    def __init__(self, scenario: Scenario) -> None: ...
    def reset(self, seed: Optional[int] = None) -> None: ...
    @property
    def time(self) -> float: ...
    @property
    def steps(self) -> int: ...
    @property
    def time_step(self) -> float: ...
    @property
    def control_every(self) -> int: ...
    @property
    def robots(self) -> List[str]: ...
    @property
    def tethers(self) -> List[str]: ...
    def step(self, n: int = 1) -> None: ...
    def state(self) -> State: ...
    def row(self) -> Dict[str, float]: ...
    def set_wheel_speeds(self, robot: Name, left: float, right: float) -> None: ...
    def set_wheel_torques(self, robot: Name, left: float, right: float) -> None: ...
    def set_desired_tension(self, tether_or_robot: Name, tension: float) -> None: ...
    def use_builtin(self, robot: Name, on: bool = True) -> None: ...
    def uses_builtin(self, robot: Name) -> bool: ...
    def set_far_end_force(self, tether: Name, force: Sequence[float]) -> None: ...
    def set_far_end_position(self, tether: Name, position: Sequence[float]) -> None: ...
    def set_winch_torque(self, tether: Name, torque: float) -> None: ...
    def set_winch_speed(self, tether: Name, speed: float) -> None: ...
    def set_winch_brake(self, tether: Name, on: bool) -> None: ...
    def run(self, until: Optional[float] = None, out: Optional[PathLike] = None,
            controller: Optional[Controller] = None) -> RunResult: ...


def load(path_or_dict: Union[PathLike, Mapping[str, Any]], overrides: Sequence[str] = ...) -> Scenario: ...
def schema() -> List[SchemaKey]: ...
def analyze(scenario: Scenario) -> Feasibility: ...
def plan_attachments(scenario: Scenario) -> PlanReport: ...
