"""Central pattern generator: coupled phase oscillators of the paper's eqs. 3-5 (docs/cpg.md).

The model (network, equations, feedback, modulation schedule, topology, network files) and the
reference integrator live here; the fast fixed-step path that the integrator uses for
feedback-free networks is :mod:`roombots.cpg.fast`.

- :func:`cpg_topology` -- oscillators and coupling edges from a robot's joint tree
- :func:`gait_network` -- a batch of gait networks from modes, R, X and one psi per edge
- :class:`Network`, :func:`make_network` -- a batch of networks, parameters as arrays
- :func:`simulate` -- whole trajectories, theta/phi/r of shape (batch, steps+1, n_osc)
- :class:`CpgRunner` -- stepwise controller, ``step(dt, sensors) -> theta``
- :class:`Sensors`, :class:`Feedback`, :class:`ContactPhaseReset` -- sensory feedback
- :func:`load_network`, :func:`save_network` -- JSON network files

This face imports its modules directly: they need only numpy and pydantic (numba is imported by
:mod:`roombots.cpg.fast.jit` only when a kernel is first compiled).
"""

from roombots.cpg.arrays import FloatArray, IntArray
from roombots.cpg.feedback import ContactPhaseReset, Feedback, NoFeedback, Sensors
from roombots.cpg.files import NETWORK_FORMAT, load_network, network_to_json, parse_network, save_network
from roombots.cpg.gait_network import DEFAULT_A, DEFAULT_NU_HZ, DEFAULT_W, gait_network, mode_codes
from roombots.cpg.integrate import (
    METHODS,
    CpgState,
    Method,
    Trajectory,
    advance,
    initial_state,
    outputs,
    simulate,
    step_count,
)
from roombots.cpg.network import Mode, Modulation, Network, make_network, stack_networks
from roombots.cpg.runner import CpgRunner
from roombots.cpg.topology import (
    CpgTopology,
    coupling_mask,
    cpg_topology,
    lag_inconsistency,
    lag_matrix,
    locked_phases,
    weight_matrix,
)
from roombots.cpg.trajectory_csv import write_trajectory_csv

__all__ = [
    "ContactPhaseReset",
    "CpgRunner",
    "CpgState",
    "CpgTopology",
    "DEFAULT_A",
    "DEFAULT_NU_HZ",
    "DEFAULT_W",
    "Feedback",
    "FloatArray",
    "IntArray",
    "METHODS",
    "Method",
    "Mode",
    "Modulation",
    "NETWORK_FORMAT",
    "Network",
    "NoFeedback",
    "Sensors",
    "Trajectory",
    "advance",
    "coupling_mask",
    "cpg_topology",
    "gait_network",
    "initial_state",
    "lag_inconsistency",
    "lag_matrix",
    "load_network",
    "locked_phases",
    "make_network",
    "mode_codes",
    "network_to_json",
    "outputs",
    "parse_network",
    "save_network",
    "simulate",
    "stack_networks",
    "step_count",
    "weight_matrix",
    "write_trajectory_csv",
]
