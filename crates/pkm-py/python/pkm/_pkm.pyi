"""Type stubs of the native module pkm._pkm (units SI: m, rad, kg, N, J, s)."""

from os import PathLike
from typing import Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]

PARALLEL: bool
"""Whether the extension spreads the rows of a call over threads (feature ``parallel``)."""

class PkmError(ValueError):
    """Base class of every pkm error; the message is the Rust error's."""

class InputError(PkmError):
    """An input array of the wrong shape, or with a NaN or infinite entry."""

class KinematicsError(PkmError):
    """Unreachable pose, singularity, invalid mode or description (pkm-kinematics)."""

class StiffnessError(PkmError):
    """An error of pkm-stiffness."""

class DynamicsError(PkmError):
    """An error of pkm-dynamics."""

class DesignError(PkmError):
    """An error of pkm-design (e.g. invalid study parameters)."""

class PlacementError(PkmError):
    """An error of pkm-pathplace."""

class Mechanism:
    """A thesis preset or a described mechanism; poses are rows of an ``(n, dof)`` array."""

    @staticmethod
    def prr3(
        base_radius: float = 1.412, platform_radius: float = 0.319, bar_length: float = 0.620
    ) -> Mechanism:
        """The 3-PRR (m); defaults: design I of Table 2.4. Poses ``(x_P, y_P, phi)``."""
    @staticmethod
    def orthoglide_3axis() -> Mechanism:
        """The Orthoglide 3-axis of Table 4.1; poses ``(x, y, z)`` (m)."""
    @staticmethod
    def wrist() -> Mechanism:
        """The spherical wrist of the Orthoglide 5-axis; poses ``(pan, tilt)`` (rad)."""
    @staticmethod
    def from_file(path: Union[str, PathLike[str]]) -> Mechanism:
        """A TOML description with 2, 3 or 6 operational coordinates."""
    @property
    def dof(self) -> int: ...
    @property
    def working_mode_count(self) -> int: ...
    @property
    def characteristic_length(self) -> float:
        """``l_ch`` (m) of the normalized Jacobian (eq. 2.31)."""
    @property
    def name(self) -> str: ...
    def inverse_kinematics(
        self, poses: ArrayLike, mode: int = 0, strict: bool = False
    ) -> Tuple[FloatArray, BoolArray]:
        """``(q (n, dof), ok (n,))``: joint positions (m or rad) and the reachable rows."""
    def jacobian(
        self, poses: ArrayLike, mode: int = 0, strict: bool = False
    ) -> Tuple[FloatArray, BoolArray]:
        """``(J (n, dof, dof), ok)``: ``J = B^-1 A`` (eq. 2.29), ``qdot = J xdot``."""
    def inverse_condition(
        self, poses: ArrayLike, mode: int = 0, strict: bool = False
    ) -> Tuple[FloatArray, BoolArray]:
        """``(1/kappa (n,), ok)`` of the normalized Jacobian (eq. 2.31, 2.3)."""
    def kinematics(
        self, poses: ArrayLike, mode: int = 0, strict: bool = False
    ) -> Dict[str, npt.NDArray[np.generic]]:
        """``q``, ``jacobian``, ``inverse_condition`` and ``ok`` in one pass."""

class Prr3Stiffness:
    """The thesis' 3-PRR stiffness model (steel, solid circular bars, rigid actuators)."""

    def __init__(
        self,
        base_radius: float = 1.412,
        platform_radius: float = 0.319,
        bar_length: float = 0.620,
        leg_radius: float = 0.026,
        platform_bar_radius: float = 0.023,
    ) -> None: ...
    def stiffness(
        self, poses: ArrayLike, mode: int = 0, strict: bool = False
    ) -> Tuple[FloatArray, BoolArray]:
        """``(K (n, 6, 6), ok)``: eq. (2.37) at ``P``, rows and columns ``(rot_x, rot_y, rot_z, x, y, z)`` (angular first), N m/rad, N/rad, N/m."""
    def accuracy(
        self, poses: ArrayLike, mode: int = 0, strict: bool = False
    ) -> Dict[str, npt.NDArray[np.generic]]:
        """``k_xy_min`` (N/m), ``k_z`` (N/m), ``k_phi_z`` (N m/rad), ``ok``: eq. (2.54)."""

class Dynamics:
    """Rigid-body model of the 3-PRR or the Orthoglide 3-axis."""

    @staticmethod
    def prr3(
        base_radius: float = 1.412,
        platform_radius: float = 0.319,
        bar_length: float = 0.620,
        leg_radius: float = 0.026,
        platform_bar_radius: float = 0.023,
        density: float = 7850.0,
        slider_mass: float = 0.34,
        gravity: Optional[Sequence[float]] = None,
    ) -> Dynamics: ...
    @staticmethod
    def orthoglide_3axis(gravity: Optional[Sequence[float]] = None) -> Dynamics: ...
    def inverse_dynamics(
        self, x: ArrayLike, xdot: ArrayLike, xddot: ArrayLike, mode: int = 0
    ) -> Dict[str, FloatArray]:
        """``q, qdot, qddot, actuator_forces (N), shaking_force (N), linear_momentum`` (n, 3);
        ``kinetic_energy, potential_energy`` (J), ``energy_rate, external_power,
        actuator_power`` (W) (n,)."""

class Prr3Study:
    """The 3-PRR synthesis study (2.55); ``params_json`` overrides default parameters."""

    def __init__(self, params_json: Optional[str] = None) -> None: ...
    @property
    def dimension(self) -> int: ...
    @property
    def bounds(self) -> Tuple[FloatArray, FloatArray]: ...
    @property
    def objectives(self) -> List[Tuple[str, str, str]]:
        """``(name, unit, "minimize" | "maximize")`` per objective."""
    @property
    def constraint_names(self) -> List[str]: ...
    def evaluate(self, population: ArrayLike) -> Dict[str, object]:
        """Physical values: ``moving_mass`` (kg), ``workspace_radius`` (m), ``home``, masks."""
    def assess(self, population: ArrayLike, strict: bool = False) -> Dict[str, object]:
        """``objectives (n, m)``, ``constraints (n, k)``, ``assessed``, ``feasible``;
        ``strict=True`` raises ``DesignError`` for the first unassessed row."""
    def run_nsga2(self, pop_size: int, generations: int, seed: int) -> Dict[str, object]:
        """pkm-moo's NSGA-II: ``front_x``, ``front_objectives`` (physical), ``front_constraints``,
        ``n_evaluations``, ``n_failed``."""

DesignParameterSpec = Union[Tuple[str, float, float], Sequence[Union[str, float]]]
"""``(name, lower, upper)``, a tuple or a list (as JSON gives it)."""

class DescribedFamily:
    """The synthesis of a described mechanism over named parameters of its description:
    objectives ``mass`` (kg, minimized) and ``k_t_min`` (N/m, maximized: the worst
    translational stiffness over ``poses``), constraint ``poses_reached`` (share of unreached
    poses, ``g <= 0``). ``parameters``: ``(name, lower, upper)`` in the parameters' units;
    ``poses``: ``(n, dof)`` operational coordinates (SI)."""

    def __init__(
        self,
        path: Union[str, PathLike[str]],
        parameters: Sequence[DesignParameterSpec],
        poses: ArrayLike,
        mode: int = 0,
    ) -> None:
        """The family of a TOML description file with 2, 3 or 6 operational coordinates."""
    @staticmethod
    def from_toml(
        text: str,
        parameters: Sequence[DesignParameterSpec],
        poses: ArrayLike,
        mode: int = 0,
    ) -> DescribedFamily:
        """The family of the text of a TOML description (at most 1 MiB)."""
    @property
    def name(self) -> str:
        """The file's path, or the description's name for ``from_toml``."""
    @property
    def dof(self) -> int: ...
    @property
    def dimension(self) -> int: ...
    @property
    def parameter_names(self) -> List[str]: ...
    @property
    def description_values(self) -> FloatArray:
        """The description's values of the design parameters (the shipped design)."""
    @property
    def bounds(self) -> Tuple[FloatArray, FloatArray]: ...
    @property
    def objectives(self) -> List[Tuple[str, str, str]]:
        """``[("mass", "kg", "minimize"), ("k_t_min", "N/m", "maximize")]``."""
    @property
    def constraint_names(self) -> List[str]: ...
    def evaluate(self, population: ArrayLike, strict: bool = False) -> Dict[str, object]:
        """``objectives (n, 2)`` (kg, N/m), ``unreached (n,)`` (poses), ``ok``, ``errors``;
        ``strict=True`` raises ``DesignError`` for the first failed row."""
    def assess(self, population: ArrayLike, strict: bool = False) -> Dict[str, object]:
        """``objectives (n, 2)``, ``constraints (n, 1)``, ``assessed``, ``feasible``,
        ``infeasibility``."""
    def run_nsga2(self, pop_size: int, generations: int, seed: int) -> Dict[str, object]:
        """pkm-moo's NSGA-II: ``front_x``, ``front_objectives`` (kg, N/m),
        ``front_constraints``, ``n_evaluations``, ``n_failed``."""

class OrthoglidePlacement:
    """The Orthoglide 3-axis placement of a rectangle (sec. 4.3.2)."""

    def __init__(self, width: float = 0.03, length: float = 0.06, speed: float = 0.66) -> None: ...
    @property
    def dimension(self) -> int: ...
    @property
    def bounds(self) -> Tuple[FloatArray, FloatArray]: ...
    @property
    def constraint_count(self) -> int: ...
    def evaluate(self, population: ArrayLike) -> Dict[str, object]:
        """``objectives (n, 4)`` = E_t (J), I_delta_f (N), I_f (N), tau_max (N m);
        ``constraints (n, 12)``, ``placement (n, 6)``, ``ok``, ``feasible``, ``errors``."""
