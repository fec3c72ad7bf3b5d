"""pkm: parallel kinematic machines (Python bindings of the pkm Rust workspace).

Kinematics, stiffness, dynamics, design and path-placement evaluations of the thesis
mechanisms (S. Ur-Rehman, Nantes 2009) and of described leg-chain mechanisms, vectorized over
numpy arrays: every call takes all the rows at once, releases the GIL and evaluates them in
Rust (in parallel when the extension was built with its ``parallel`` feature, the default).

Units are SI (m, rad, kg, N, J, s). Errors are ``PkmError`` (a ``ValueError``) or one of its
subclasses, carrying the Rust error's message.

Failure policy of the vectorized calls: a row that cannot be evaluated (an unreachable pose, a
singular configuration, a placement whose path leaves the workspace) is not an exception: its
values are zero and a boolean mask (``ok``, ``assessed``, ...) says which rows hold results.
NaN never marks a failure. ``strict=True`` (kinematics, stiffness) raises for the first such
row instead. Wrong shapes and NaN or infinite inputs always raise ``InputError``. The dynamics
of a trajectory is evaluated whole: a sample that cannot be evaluated raises ``DynamicsError``.
"""

from ._pkm import (
    PARALLEL,
    DescribedFamily,
    DesignError,
    Dynamics,
    DynamicsError,
    InputError,
    KinematicsError,
    Mechanism,
    OrthoglidePlacement,
    PkmError,
    PlacementError,
    Prr3Stiffness,
    Prr3Study,
    StiffnessError,
)

__all__ = [
    "PARALLEL",
    "DescribedFamily",
    "DesignError",
    "Dynamics",
    "DynamicsError",
    "InputError",
    "KinematicsError",
    "Mechanism",
    "OrthoglidePlacement",
    "PkmError",
    "PlacementError",
    "Prr3Stiffness",
    "Prr3Study",
    "StiffnessError",
]
