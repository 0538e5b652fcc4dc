"""How much of a gait's speed is the gait and how much the contact model (``gait eval --robustness``).

The gait is re-evaluated under its stored settings and under perturbed contact and integration
settings: floor friction 0.6 / 0.8 / 1.2, the other friction cone (pyramidal instead of the
model's elliptic one, or the reverse), a quarter of the timestep. A gait whose speed survives
these is a gait; one whose speed depends on them exploits the contact model. The foot slip speed
tells whether the robot walks or scrapes: the mean horizontal speed of its floor contact points,
weighted by their normal force, over the evaluation window (a walking or rolling robot's loaded
contacts hardly slip; a scraping one's slip at about the speed of its centre of mass).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import mujoco
import numpy as np

from roombots.physics.model import RobotModel
from roombots.physics.options import PHYSICS_MODEL_VERSION
from roombots.robot.description import RobotDescription
from roombots.sim.controller import GaitController
from roombots.sim.engine import GaitEngine, default_threads
from roombots.sim.gait import Gait
from roombots.sim.settings import EvaluationSettings


@dataclass(frozen=True, kw_only=True)
class RobustnessOptions:
    """Which perturbations the report evaluates."""

    frictions: tuple[float, ...] = (0.6, 0.8, 1.2)
    """Floor friction coefficients to re-evaluate at."""
    timestep_divisor: int = 4
    """The fine re-evaluation uses timestep / this."""
    min_contact_force_n: float = 1.0
    """Floor contacts with a smaller normal force (N) do not count as feet for the slip speed."""


@dataclass(frozen=True, kw_only=True)
class Variant:
    """One re-evaluation."""

    label: str
    speed_m_s: float
    status: str
    ratio: float
    """speed / the speed under the stored settings (nan when that is 0)."""

    def to_json(self) -> dict[str, object]:
        """JSON form."""
        return {"label": self.label, "speed_m_s": self.speed_m_s, "speed_cm_s": 100 * self.speed_m_s,
                "status": self.status, "ratio": self.ratio}


@dataclass(frozen=True, kw_only=True)
class RobustnessReport:
    """Speed of one gait under perturbed contact and integration settings, and its foot slip."""

    robot: str
    stored: Variant
    variants: tuple[Variant, ...]
    foot_slip_m_s: float
    """Normal-force-weighted mean horizontal speed of the loaded floor contact points (m/s)."""
    loaded_contact_share: float
    """Share of evaluation steps with at least one loaded floor contact."""

    @property
    def worst_ratio(self) -> float:
        """The smallest speed ratio over the perturbations."""
        return min(v.ratio for v in self.variants)

    def to_json(self) -> dict[str, object]:
        """JSON form (one object of ``gait eval --robustness --json``)."""
        return {"robot": self.robot, "physics_model_version": PHYSICS_MODEL_VERSION,
                "stored": self.stored.to_json(), "variants": [v.to_json() for v in self.variants],
                "worst_ratio": self.worst_ratio, "foot_slip_m_s": self.foot_slip_m_s,
                "foot_slip_cm_s": 100 * self.foot_slip_m_s,
                "slip_to_speed": _ratio(self.foot_slip_m_s, self.stored.speed_m_s),
                "loaded_contact_share": self.loaded_contact_share}

    def table(self) -> str:
        """The report as a plain-text table."""
        rows = [f"{'setting':30s} {'cm/s':>7s} {'ratio':>6s}  status",
                f"{self.stored.label:30s} {100 * self.stored.speed_m_s:7.2f} {1.0:6.2f}  {self.stored.status}"]
        rows += [f"{v.label:30s} {100 * v.speed_m_s:7.2f} {v.ratio:6.2f}  {v.status}" for v in self.variants]
        rows.append(f"{'foot slip (loaded contacts)':30s} {100 * self.foot_slip_m_s:7.2f} "
                    f"{_ratio(self.foot_slip_m_s, self.stored.speed_m_s):6.2f}  x speed")
        return "\n".join(rows)


def _ratio(a: float, b: float) -> float:
    return a / b if b > 0 else float("nan")


def _evaluate(engine: GaitEngine, gait: Gait) -> tuple[float, str]:
    try:
        result = engine.evaluate([gait])[0]
    finally:
        engine.close()
    return result.fitness, result.status


def other_cone(cone: str) -> str:
    """The friction cone the report compares with: pyramidal for the default elliptic one."""
    return "pyramidal" if cone == "elliptic" else "elliptic"


def perturbed_engines(description: RobotDescription, settings: EvaluationSettings,
                      options: RobustnessOptions, *, threads: int | None = None) -> list[tuple[str, GaitEngine]]:
    """The engines of the perturbations, labelled, in report order."""
    out = []
    for mu in options.frictions:
        out.append((f"floor friction {mu:g}",
                    GaitEngine.build(description, replace(settings, floor_friction=mu), threads=threads)))
    cone = other_cone(settings.physics().cone)
    swapped = RobotModel.build(description, replace(settings.physics(), cone=cone))
    controller = GaitController.build(description, settings)
    out.append((f"{cone} friction cone", GaitEngine(robot=swapped, controller=controller,
                                                    threads=threads or default_threads())))
    fine = replace(settings, timestep_s=settings.timestep_s / options.timestep_divisor)
    out.append((f"timestep / {options.timestep_divisor} ({1000 * fine.timestep_s:g} ms)",
                GaitEngine.build(description, fine, threads=threads)))
    return out


def foot_slip(engine: GaitEngine, gait: Gait, options: RobustnessOptions) -> tuple[float, float]:
    """(slip speed m/s, share of window steps with a loaded floor contact), stepping the gait.

    Per step of the evaluation window, every floor contact with normal force f_n above the
    threshold contributes the horizontal speed |v_xy| of the robot's material point at the contact
    (mj_objectVelocity of its body, moved to the contact point) with weight f_n.
    """
    m = engine.robot.model
    d = mujoco.MjData(m)
    mujoco.mj_setState(m, d, engine.initial_state(), mujoco.mjtState.mjSTATE_FULLPHYSICS)
    controls = engine.controller.controls([gait])[0]
    floor = m.geom("floor").id
    force, vel = np.zeros(6), np.zeros(6)
    weighted, weight, loaded = 0.0, 0.0, 0
    start = engine.settings.settle_steps
    for k in range(engine.settings.steps):
        d.ctrl[:] = controls[k]
        mujoco.mj_step(m, d)
        if k < start:
            continue
        any_loaded = False
        for i in range(d.ncon):
            c = d.contact[i]
            if floor not in (c.geom1, c.geom2):
                continue
            mujoco.mj_contactForce(m, d, i, force)
            if force[0] < options.min_contact_force_n:
                continue
            body = int(m.geom_bodyid[c.geom2 if c.geom1 == floor else c.geom1])
            mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_BODY, body, vel, 0)
            point = vel[3:] + np.cross(vel[:3], c.pos - d.xpos[body])
            weighted += force[0] * float(np.hypot(point[0], point[1]))
            weight += force[0]
            any_loaded = True
        loaded += any_loaded
    window = engine.settings.steps - start
    return (float(weighted / weight) if weight > 0 else 0.0), loaded / max(window, 1)


def robustness_report(description: RobotDescription, gait: Gait, settings: EvaluationSettings,
                      options: RobustnessOptions | None = None, *, threads: int | None = None) -> RobustnessReport:
    """Re-evaluate ``gait`` under its settings and the perturbations; measure its foot slip."""
    opt = options or RobustnessOptions()
    base = GaitEngine.build(description, settings, threads=threads)
    base.controller.check(gait)
    speed, status = _evaluate(base, gait)
    slip, share = foot_slip(base, gait, opt)
    variants: list[Variant] = []
    for label, engine in perturbed_engines(description, settings, opt, threads=threads):
        v_speed, v_status = _evaluate(engine, gait)
        variants.append(Variant(label=label, speed_m_s=v_speed, status=v_status, ratio=_ratio(v_speed, speed)))
    label = f"stored: {settings.physics().cone}, mu {settings.floor_friction:g}, {settings.timestep_s * 1000:g} ms"
    stored = Variant(label=label,
                     speed_m_s=speed, status=status, ratio=1.0 if speed > 0 else float("nan"))
    return RobustnessReport(robot=description.name, stored=stored, variants=tuple(variants),
                            foot_slip_m_s=slip, loaded_contact_share=share)
