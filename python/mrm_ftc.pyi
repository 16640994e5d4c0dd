"""Type stubs for mrm_ftc, the Python module of the mrm C++ library (docs/python.md).

SI units: rad, rad/s, s, N m. Torques are MOTOR side unless named tau_s (JOINT side).
"""
from os import PathLike
from typing import Any, Mapping, Protocol, Sequence, Union

import numpy as np
import numpy.typing as npt

ScenarioArg = Union[str, PathLike[str], dict[str, Any]]
FloatArray = npt.NDArray[np.float64]
ArrayLike = Union[Sequence[float], npt.NDArray[Any]]

class InputError(ValueError):
    """Bad input; str(e) is the CLI's one-line message "FILE:LINE: KEY: EXPECTED[; got WHAT]"."""
    file: str
    """The file (or label) the value came from; "" when unknown."""
    line: int
    """1-based line in that file; 0 when unknown."""
    key: str
    """Dotted key path, e.g. "controller.gains.lambda"; "" when unknown."""
    expected: str
    """What was expected (the message's last part)."""
    def __init__(self, message: str, file: str = ..., line: int = ..., key: str = ..., expected: str = ...) -> None: ...

class SimulationResult:
    """The outcome of simulate()."""
    @property
    def summary(self) -> dict[str, Any]:
        """The content of summary.json (torques MOTOR side, N m; errors rad)."""
    @property
    def trajectory(self) -> dict[str, FloatArray]:
        """The trajectory.csv columns as 1-D float64 arrays (t in s; q rad; dq rad/s; u, tau, d MOTOR side N m;
        tau_s JOINT side N m; q_ref rad, dq_ref rad/s, e rad; controller diagnostics)."""

__version__: str

class JointSignals:
    """What one module's Python controller sees in reset(signals) and update(signals, dt): read-only, the
    same object every call, rewritten in place (copy a value to keep it). docs/python.md."""
    @property
    def t(self) -> float: """s, the module's clock."""
    @property
    def q(self) -> float: """rad, own encoder."""
    @property
    def dq(self) -> float: """rad/s, own velocity estimate."""
    @property
    def tau_s(self) -> float: """N m, JOINT side: own torque sensor."""
    @property
    def q_ref(self) -> float: """rad."""
    @property
    def dq_ref(self) -> float: """rad/s."""
    @property
    def ddq_ref(self) -> float: """rad/s^2."""
    @property
    def u_prev(self) -> float: """N m, MOTOR side: the command issued last period."""

class _PythonController(Protocol):
    """A Python controller class (docs/python.md): Class(joint, **gains) per module (joint 0-based; gains =
    the keyword parameters with int/float defaults), reset(signals) optional, update(signals, dt) -> u the
    MOTOR-side command in N m."""
    def __init__(self, joint: int, **gains: float) -> None: ...
    def update(self, signals: JointSignals, dt: float) -> float: ...

def simulate(scenario: ScenarioArg, controller: str | type[_PythonController] | None = None) -> SimulationResult:
    """Run a scenario as `mrm-ftc simulate` does (bitwise the same numbers), without writing files.
    controller: None = the scenario's, a type from controller_types() with its default gains, or a Python
    controller class (its defaults, or the gains of the scenario's `type: python` block).
    Raises InputError. Releases the GIL while running (a Python controller takes it for each call)."""

def campaign(file: str | PathLike[str], workers: int | None = None, out: str | PathLike[str] | None = None,
             resume: bool = False, figures: bool = True,
             controllers: dict[str, type[_PythonController]] | None = None,
             lanes: int | None = None) -> dict[str, Any]:
    """Run a campaign file (docs/campaigns.md); its episode table as a dict of columns in the order of the
    CLI's episodes.csv, ready for pandas.DataFrame: 'episode' (int64 array), 'controller' (list of str), one
    column per grid/vary key path (float64 array, or list of str for words), then per joint j rmse{j},
    max_abs_e{j} (rad), max_abs_tau{j} (applied, MOTOR side, N m), saturated_fraction{j},
    u_total_variation{j} (MOTOR side, N m), rmse_after_fault{j} (rad), peak_e_after_fault{j} (rad),
    recovery_time_s{j} (s, inf = never), control_effort{j} (N^2 m^2 s), and rmse_total (rad), diverged (0/1),
    diverged_at_s (s), diverged_cause (list of str: the cause's word, "" when not diverged); NaN where not
    applicable. workers: threads (None = all cores); the same table for any
    number. Without out, writes no files; with out, does what `mrm-ftc campaign FILE --out OUT [--resume]
    [--no-figures]` does (the same files in OUT, one transaction) and returns the same table. Raises
    InputError before anything is written. Releases the GIL while running.
    controllers: {name: Class} of Python controllers: the file's `type: python` entry of that name runs Class
    with its gains; other classes run beside the file's controllers on the same draws (rows named `name`).
    With them, workers is None or 1 (one thread: the GIL); another number is a ValueError.
    lanes: episodes stepped together per thread, 1 to 256 (None = the processor's SIMD width, as the CLI's
    --lanes; 1 = one at a time); the same table and files for any value."""

def tune(file: str | PathLike[str], out: str | PathLike[str], workers: int | None = None,
         figures: bool = True, controllers: dict[str, type[_PythonController]] | None = None,
         lanes: int | None = None) -> dict[str, Any]:
    """Tune as `mrm-ftc tune FILE --out OUT [--no-figures]` does (docs/tuning.md; the same files in OUT).
    Returns {'file', 'out', 'controllers': {name: {'gains': {gain: value}, 'objectives': [float, ...],
    'evaluations': int}}, 'figures': bool}. workers: threads (None = all cores). Raises InputError before
    anything runs. Releases the GIL while running. controllers: {name: Class}, each bound to the file's
    `type: python` entry of that name (its tune ranges name the class's keyword gains); workers None or 1.
    lanes: (candidate, episode) runs stepped together per thread (None = the SIMD width; 1 = one at a time)."""

def benchmark(controller: str | PathLike[str] | type[_PythonController], out: str | PathLike[str],
              suite: str = "standard", workers: int | None = None, figures: bool = True,
              name: str | None = None, lanes: int | None = None) -> dict[str, Any]:
    """What `mrm-ftc benchmark --controller SPEC --suite SUITE --out OUT` does (docs/benchmark.md): the
    submitted controller on every entry of the suite, on the committed reference rows' draws, paired with the
    shipped controllers; writes OUT/scorecard.md, scorecard.json, episodes/ and figures/. controller: a
    Python controller class (its keyword defaults; workers None or 1: the GIL) or a SPEC as the command line
    takes it (a built-in type, a plugin .so, a controller file). name: the rows' controller name. Returns
    {'suite', 'out', 'submitted', 'runs', 'diverged_runs', 'figures'}. Raises InputError before anything is
    written. Releases the GIL while running. lanes: episodes stepped together per thread (None = the SIMD
    width; 1 = one at a time); the same rows for any value."""

def reproduce(out: str | PathLike[str], study: str | PathLike[str] | None = None,
              workers: int | None = None) -> dict[str, Any]:
    """Rerun a study as `mrm-ftc reproduce --out OUT [--study STUDY]` does (the same files; by default the paper's,
    scenarios/paper_study.yaml). Returns {'study', 'out', 'runs': [{'scenario', 'controller', 'rmse_rad' (rad,
    per joint), 'diverged'}], 'figures': bool (False when no Python with matplotlib, numpy and yaml was found)}.
    workers: threads (None = all cores). Bad input raises InputError before anything is written.
    Releases the GIL while running."""

def controller_types() -> list[str]:
    """The controller type names the factory knows."""

class Simulator:
    """A scenario's plant stepped one control period at a time with motor-side torques from the caller."""
    def __init__(self, scenario: ScenarioArg) -> None:
        """scenario: a path or a dict (as for simulate()). Starts reset(). Raises InputError."""
    def reset(self) -> None:
        """Back to t = 0 in the scenario's initial state (sensor noise restarted from its seed)."""
    def step(self, u: ArrayLike) -> None:
        """One control period with u (n values, MOTOR side, N m) held; then the sensors are sampled at the new t.
        Raises RuntimeError if the integrator fails. Releases the GIL."""
    @property
    def n(self) -> int:
        """Number of joints."""
    @property
    def t(self) -> float:
        """Time t_k, s."""
    @property
    def k(self) -> int:
        """Control periods stepped since reset()."""
    @property
    def control_period(self) -> float:
        """The scenario's control period, s."""
    @property
    def q(self) -> FloatArray:
        """Joint positions at t, rad (true)."""
    @property
    def dq(self) -> FloatArray:
        """Joint velocities at t, rad/s (true)."""
    @property
    def tau_s(self) -> FloatArray:
        """Torque-sensor torques at t, JOINT side, N m (true)."""
    @property
    def q_meas(self) -> FloatArray:
        """Encoder positions as a controller sees them, rad."""
    @property
    def dq_meas(self) -> FloatArray:
        """Measured joint velocities, rad/s."""
    @property
    def tau_s_meas(self) -> FloatArray:
        """Measured torque-sensor torques, JOINT side, N m."""
    @property
    def has_reference(self) -> bool:
        """Whether the scenario gives a reference."""
    @property
    def q_ref(self) -> FloatArray:
        """Reference at t, rad."""
    @property
    def dq_ref(self) -> FloatArray:
        """Reference velocity at t, rad/s."""
    @property
    def ddq_ref(self) -> FloatArray:
        """Reference acceleration at t, rad/s^2."""

class _Controller:
    """The part JointController and ArmController share."""
    def reset(self, signals: Mapping[str, Any]) -> None:
        """Restart from these signals (numbers, or arrays of n: t s, q rad, dq rad/s, tau_s JOINT side N m,
        q_ref, dq_ref, ddq_ref)."""
    @property
    def type(self) -> str:
        """The controller type."""
    @property
    def status(self) -> str:
        """The last update's status: "ok" or "non_finite"."""
    @property
    def control_period(self) -> float:
        """The control period, s."""

class JointController(_Controller):
    """One joint module's (decentralized) controller; update() once per control period, u MOTOR side N m."""
    def __init__(self, type: str, motor: Mapping[str, Any], gains: Mapping[str, float] | None = None,
                 options: Mapping[str, bool | str] | None = None, control_period: float = 1e-4) -> None:
        """motor: rotor_inertia (kg m^2, MOTOR side), gear_ratio, optional torque_limits [min, max] (N m, MOTOR side).
        Raises InputError."""
    def update(self, signals: Mapping[str, float], dt: float) -> float:
        """One control period (dt s > 0); returns u, MOTOR side, N m."""
    @property
    def u(self) -> float:
        """The last command, MOTOR side, N m."""
    @property
    def diagnostics(self) -> dict[str, float]:
        """Internal signals after the last update (e.g. s; omega_hat rad/s)."""

class ArmController(_Controller):
    """A controller for the whole arm (any type, centralized ones included)."""
    def __init__(self, type: str, robot: str, gains: Mapping[str, float | Sequence[float]] | None = None,
                 options: Mapping[str, bool | str] | None = None, control_period: float = 1e-4) -> None:
        """robot: a robot file's path or a shipped model's name. Raises InputError."""
    def update(self, signals: Mapping[str, Any], dt: float) -> FloatArray:
        """One control period (dt s > 0); returns u (n,), MOTOR side, N m."""
    @property
    def n(self) -> int:
        """Number of joints."""
    @property
    def decentralized(self) -> bool:
        """Whether each joint's command depends only on its own module's signals."""
    @property
    def u(self) -> FloatArray:
        """The last command (n,), MOTOR side, N m."""
    @property
    def diagnostics(self) -> dict[str, FloatArray]:
        """Per-joint internal signals after the last update."""
