"""Benchmark: the gait engine's evaluations per second against plain MuJoCo's (``roombots bench eval``).

Both sides run on the very same compiled model (``engine.robot.model``), with the same steps per
evaluation and the same threads. The engine's side is :meth:`GaitEngine.evaluate` on random gaits
(CPG, slew limit, rollout, analysis); plain MuJoCo's is one ``mujoco.rollout`` of the same batch
with the controls computed beforehand (no Python per step). The two alternate ``repeats``
times (in ABBA order) and the reported ratio is the median of the per-pair wall-clock ratios;
``cpu_ratio`` is the same in process CPU time (all threads), which other load on the machine
hardly moves: it tells the engine's own overhead.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from typing import Any

from roombots.errors import RoombotsError
from roombots.robot.loader import load_robot


def measure_eval(robot: str, *, gaits: int = 16, repeats: int = 5, duration_s: float = 4.0,
                 threads: int = 0, seed: int = 0,
                 on_pass: Callable[[int, int], None] | None = None) -> dict[str, Any]:
    """Engine and raw MuJoCo evaluations per second, alternating; the median ratio engine/raw.
    ``on_pass(done, total)`` after each batch (2 warm-ups, then 2 per repeat: progress)."""
    import mujoco
    import numpy as np
    from mujoco import rollout

    from roombots.sim.engine import GaitEngine
    from roombots.sim.random_gaits import random_gaits
    from roombots.sim.settings import EvaluationSettings

    if gaits < 1 or repeats < 1 or not duration_s > 0 or threads < 0:
        raise RoombotsError(f"bench eval: need --gaits >= 1, --repeats >= 1, --duration > 0, --threads >= 0; "
                            f"got {gaits}, {repeats}, {duration_s}, {threads}")
    desc = load_robot(robot)
    settings = EvaluationSettings(duration_s=duration_s, settle_s=min(2.0, duration_s / 2))
    engine = GaitEngine.build(desc, settings, threads=threads or None, chunk=max(32, gaits))
    batch = random_gaits(engine.controller, gaits, seed)
    m = engine.robot.model
    controls = np.ascontiguousarray(engine.controller.controls(batch))
    init = np.tile(engine.initial_state(), (gaits, 1))
    pool = rollout.Rollout(nthread=engine.threads)
    datas = [mujoco.MjData(m) for _ in range(engine.threads)]

    def timed(run: Callable[[], None]) -> tuple[float, float]:
        """Evaluations per second of ``run()`` in wall-clock time and in CPU time (all threads)."""
        t0, c0 = time.perf_counter(), time.process_time()
        run()
        return gaits / (time.perf_counter() - t0), gaits / max(time.process_time() - c0, 1e-9)

    passes = [0]

    def tick() -> None:
        passes[0] += 1
        if on_pass is not None:
            on_pass(passes[0], 2 + 2 * repeats)

    def run_engine() -> None:
        engine.evaluate(batch)
        tick()

    def run_raw() -> None:
        pool.rollout(m, datas, init, controls)
        tick()

    try:
        run_engine()  # warm-up: thread pools, caches
        run_raw()
        eng, raw = [], []
        for k in range(repeats):  # pairs in alternating order (ABBA...), so that a trend in load cancels
            if k % 2 == 0:
                eng.append(timed(run_engine))
                raw.append(timed(run_raw))
            else:
                raw.append(timed(run_raw))
                eng.append(timed(run_engine))
    finally:
        pool.close()
        engine.close()
    ratios = [e[0] / r[0] for e, r in zip(eng, raw, strict=True)]
    cpu_ratios = [e[1] / r[1] for e, r in zip(eng, raw, strict=True)]
    return {"robot": desc.name, "engine_evals_per_s": statistics.median(e[0] for e in eng),
            "raw_evals_per_s": statistics.median(r[0] for r in raw), "ratio": statistics.median(ratios),
            "ratios": ratios, "cpu_ratio": statistics.median(cpu_ratios), "cpu_ratios": cpu_ratios,
            "threads": engine.threads, "gaits": gaits, "repeats": repeats,
            "steps_per_eval": settings.steps, "timestep": settings.timestep_s,
            "model_sha256": engine.robot.sha256}
