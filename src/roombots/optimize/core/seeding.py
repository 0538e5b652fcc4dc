"""All randomness from one root seed: one numpy Generator per purpose.

Stream ``name`` is ``Generator(PCG64(SeedSequence(seed, spawn_key=(PURPOSES.index(name),))))``,
i.e. child ``PURPOSES.index(name)`` of ``SeedSequence(seed).spawn(...)``. The purposes have fixed
indices, so adding a purpose never changes another stream.
"""

from __future__ import annotations

from typing import Any

import numpy as np

PURPOSES: tuple[str, ...] = (
    "init",  # initial swarm: types, positions, velocities
    "mutation",  # outer layer: the uniform draws u and the choice among other types
    "velocity",  # inner layer: r1 and r2 of eq. 6
    "carry",  # values and velocities of parameters a particle gains on changing combination
    "cma",  # seed of the CatCMAwM baseline's own RandomState
    "random",  # random-search baseline
)


def seed_sequence(seed: int, purpose: str) -> np.random.SeedSequence:
    """The SeedSequence of one purpose under the root ``seed``."""
    return np.random.SeedSequence(seed, spawn_key=(PURPOSES.index(purpose),))


def generator(seed: int, purpose: str) -> np.random.Generator:
    """A PCG64 Generator for one purpose."""
    return np.random.Generator(np.random.PCG64(seed_sequence(seed, purpose)))


def int_seed(seed: int, purpose: str) -> int:
    """A 32-bit integer seed for libraries that want one (cmaes' RandomState)."""
    return int(seed_sequence(seed, purpose).generate_state(1, dtype=np.uint32)[0])


def generator_state(rng: np.random.Generator) -> dict[str, Any]:
    """JSON-serialisable state of a Generator (PCG64 state has 128-bit Python ints)."""
    return dict(rng.bit_generator.state)


def restore_generator(state: dict[str, Any]) -> np.random.Generator:
    """A Generator in exactly the given state."""
    bit = np.random.PCG64()
    bit.state = state  # type: ignore[assignment]
    return np.random.Generator(bit)
