"""Execute a lattice trace in MuJoCo: every move driven through the servos, joint by joint along
its legs, latching and unlatching at its ends (docs/assembly.md).

Scheduling keeps the trace's causality: a move starts when its metamodule is idle, not before
its trace time, and only once every move (of any metamodule) that had ended in the trace before
it started has ended in physics too. A failed move stops its metamodule (its later moves are
skipped and reported as such); the others go on.
"""

from __future__ import annotations

import bisect
import math
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

import mujoco
import numpy as np

from roombots.assembly import latch as acm
from roombots.assembly.contacts import ContactMonitor
from roombots.assembly.control import (
    JOINT_SPEED_LIMIT,
    JOINT_TORQUE_LIMIT,
    OUTER,
    SLEW_FRACTION,
    JointControl,
    gravity_torque,
)
from roombots.assembly.frames import END_BODY, LatticeState, point_m
from roombots.assembly.load import hold_load
from roombots.assembly.plan import ExecutionPlan, PlannedMove
from roombots.assembly.report import ExecutionResult, HoldRecord, LatchEvent, MoveRecord
from roombots.assembly.world import WORLD, build_world
from roombots.lattice.transform import LatticeTransform
from roombots.physics.options import PhysicsOptions
from roombots.reconfig.grid.ports import Site, site_of_frame
from roombots.robot.metamodule import METAMODULE_JOINTS, head_frame

TICK_STEPS = 5
"""Physics steps per control tick (10 ms at the 2 ms step)."""
SETTLE_TOLERANCE_RAD = math.radians(0.3)
"""A leg has ended when every joint of the metamodule is within this of its reference ..."""
SETTLE_SPEED_RAD_S = 0.02
"""... and turns slower than this."""
SETTLE_TIMEOUT_S = 3.0
"""A leg that has not settled this long after its reference stopped fails."""
LIMIT_SHARE = 0.98
"""A stalled joint whose servo delivers at least this share of its limit failed on the torque limit."""

Ticks = Iterator[None]


@dataclass(frozen=True, kw_only=True)
class ExecutionOptions:
    """Settings of a physical execution."""

    physics: PhysicsOptions = field(default_factory=PhysicsOptions)
    hold_s: float = 0.0
    """After the last move, let the piece stand this long under gravity (s); 0: no hold."""
    load_n: float = 0.0
    """After the hold, spread this load (N) on the seat cells of the finished piece; 0: none."""
    load_s: float = 5.0
    """Hold the load this long after its ramp (s)."""
    frame_period_s: float | None = None
    """Call ``on_frame`` every this many simulated seconds (video)."""
    added_mass_kg: tuple[tuple[int, str, float], ...] = ()
    """(metamodule, hemisphere, kg) loads added to bodies (tests: a move beyond the torque limit)."""
    encoder_offsets_rad: tuple[tuple[int, int, float], ...] = ()
    """(metamodule, physical joint 0..5, rad) encoder calibration errors (tests: a misaligned latch)."""
    extra_time_s: float = 600.0
    """Give up this long after the trace's last move would have ended (s)."""


class Executor:
    """One simulation of all metamodules of a plan."""

    def __init__(self, plan: ExecutionPlan, options: ExecutionOptions | None = None) -> None:
        self.plan, self.opt = plan, options or ExecutionOptions()
        plates = sorted({m.latch.cell for ms in plan.moves for m in ms if m.latch and m.latch.normal == (0, 0, -1)}
                        | {_foot_site(s).cell for s in plan.placed})
        self.am = build_world(plan.world, plan.kind, plan.count, options=self.opt.physics, plates=plates)
        m = self.am.model
        for i, hemi, kg in self.opt.added_mass_kg:
            b = self.am.body(i, hemi)
            m.body_inertia[b] *= (m.body_mass[b] + kg) / m.body_mass[b]
            m.body_mass[b] += kg
        self.data = mujoco.MjData(m)
        self.state = list(plan.placed)
        self.latched: list[dict[str, tuple[int, str]]] = [{} for _ in plan.placed]
        for i, s in enumerate(plan.placed):
            self.am.place(self.data, i, s)
        mujoco.mj_forward(m, self.data)
        for i, s in enumerate(plan.placed):
            site = _foot_site(s)
            target, tgt = self._target(i, site)
            if target is None:
                raise ValueError(f"metamodule {i} is not placed on a plate or socket ({site})")
            end = s.poses()[END_BODY[s.foot_connector]]
            a = acm.align(self.am, self.data, i, s.foot_connector, target, end, tgt)
            eq = self.am.latches[(i, s.foot_connector, target)]
            acm.close(self.am, self.data, eq, a)
            self.latched[i][s.foot_connector] = (eq, target)
        self.ctrl = JointControl(self.am, self.data)
        for i, k, rad in self.opt.encoder_offsets_rad:
            self.ctrl.offset[i, k] = rad
        self.monitor = ContactMonitor(am=self.am)
        self.peak = np.zeros((plan.count, 6))
        self._servo_flat = self.am.servo.reshape(-1)
        self._buf = np.zeros(self._servo_flat.size)
        self.global_peak = np.zeros((plan.count, 6))
        self.tick_s = TICK_STEPS * m.opt.timestep
        self.time_s = 0.0

    # -- geometry ---------------------------------------------------------------------------
    def _target(self, i: int, site: Site) -> tuple[str | None, LatticeTransform | None]:
        """What a connector at ``site`` latches into: the world's plate or another's socket."""
        if self.plan.world.static_site(site):
            return WORLD, None
        outward = (-site.normal[0], -site.normal[1], -site.normal[2])
        for j, s in enumerate(self.state):
            hemi = s.socket_owner(site.port_cell, outward) if j != i else None
            if hemi is not None:
                return f"m{j}:{hemi}", s.poses()[hemi]
        return None, None

    def cell_error(self, i: int, state: LatticeState) -> float:
        """Largest distance of metamodule ``i``'s cube centres from the cells of ``state`` (m)."""
        want = np.array([point_m(c) for c in state.cube_cells()])
        return float(np.linalg.norm(self.data.site_xpos[self.am.cube_sites[i]] - want, axis=1).max())

    # -- one move ---------------------------------------------------------------------------
    def _wait(self, seconds: float) -> Ticks:
        for _ in range(max(1, round(seconds / self.tick_s))):
            yield

    def _turn(self, i: int, p: int, angle: float, rec: MoveRecord, label: str) -> Iterator[None]:
        """Slew joint ``p``'s reference by ``angle`` (rad), then wait until the metamodule settles."""
        c, speed = self.ctrl, SLEW_FRACTION * JOINT_SPEED_LIMIT[p] * self.tick_s
        target = c.ref[i, p] + angle
        c.hold[i, p] = False
        while abs(target - c.ref[i, p]) > 1e-12:
            c.ref[i, p] += float(np.clip(target - c.ref[i, p], -speed, speed))
            rec.max_tracking_error_rad = max(rec.max_tracking_error_rad, float(np.abs(c.error(self.data, i)).max()))
            yield
        c.hold[i, p] = True
        waited = 0.0
        while True:
            err = c.error(self.data, i)
            rec.max_tracking_error_rad = max(rec.max_tracking_error_rad, float(np.abs(err).max()))
            speed = np.abs(self.data.qvel[self.am.dof_adr[i]]).max()
            if np.abs(err).max() < SETTLE_TOLERANCE_RAD and speed < SETTLE_SPEED_RAD_S:
                return
            if waited > SETTLE_TIMEOUT_S:
                k = int(np.abs(err).argmax())
                tau = float(self.peak[i, k])
                why = "torque limit" if tau >= LIMIT_SHARE * JOINT_TORQUE_LIMIT[k] else "did not settle"
                blockers = self._blockers(i)
                if blockers:
                    why = f"{why}, blocked by {blockers}"
                need = gravity_torque(self.am, self.data, i, k, self.state[i].foot_end)
                rec.success = False
                rec.reason = (f"{label}: joint {METAMODULE_JOINTS[k]} stalled {math.degrees(abs(err[k])):.1f} deg "
                              f"from its reference, servo peak {tau:.2f} of {JOINT_TORQUE_LIMIT[k]:.0f} Nm ({why}); "
                              f"holding the far side against gravity there needs {need:.2f} Nm"
                              + self._touching(i))
                return
            waited += self.tick_s
            yield

    def _blockers(self, i: int) -> str:
        """``self-contact`` and/or ``metamodule j`` when robot parts touch metamodule ``i`` now."""
        n = self.data.ncon
        geom = np.asarray(self.data.contact.geom[:n])
        o1, o2 = self.am.geom_owner[geom[:, 0]], self.am.geom_owner[geom[:, 1]]
        mine = ((o1 == i) & (o2 >= 0)) | ((o2 == i) & (o1 >= 0))
        others = sorted({int(b if a == i else a) for a, b in zip(o1[mine], o2[mine], strict=True)})
        return " and ".join("self-contact" if j == i else f"metamodule {j}" for j in others)

    def _touching(self, i: int) -> str:
        """What metamodule ``i`` touches now, for a failure report."""
        n = self.data.ncon
        geom = np.asarray(self.data.contact.geom[:n])
        own = self.am.geom_owner
        pairs = sorted({(self.am.model.geom(int(a)).name or "environment", self.am.model.geom(int(b)).name or "floor")
                        for a, b in geom if own[a] == i or own[b] == i})
        return f"; touching {', '.join(f'{a}-{b}' for a, b in pairs)}" if pairs else ""

    def _latch(self, i: int, conn: str, site: Site, end: LatticeTransform, rec: MoveRecord) -> Iterator[None]:
        target, tgt = self._target(i, site)
        if target is None:
            rec.latch_events.append(LatchEvent(time_s=self.time_s, event="refused", connector=conn, target="none"))
            rec.success, rec.reason = False, f"latch {conn}: no plate or socket at {site}"
            return
        for check in (0, 1):  # aligned when the fingers start, and still when they have closed
            a = acm.align(self.am, self.data, i, conn, target, end, tgt)
            if not a.ok:
                rec.latch_events.append(LatchEvent(time_s=self.time_s, event="refused", connector=conn, target=target,
                                                   position_error_m=a.position_error_m,
                                                   angle_error_rad=a.angle_error_rad))
                rec.success = False
                rec.reason = (f"latch {conn} -> {target} refused: {1000 * a.position_error_m:.1f} mm, "
                              f"{math.degrees(a.angle_error_rad):.1f} deg")
                return
            if check == 0:
                yield from self._wait(acm.LATCH_TIME_S)
        eq = self.am.latches[(i, conn, target)]
        acm.close(self.am, self.data, eq, a)
        self.latched[i][conn] = (eq, target)
        rec.latch_events.append(LatchEvent(time_s=self.time_s, event="close", connector=conn, target=target,
                                           position_error_m=a.position_error_m, angle_error_rad=a.angle_error_rad))

    def _unlatch(self, i: int, conn: str, rec: MoveRecord) -> Iterator[None]:
        if len(self.latched[i]) < 2:  # never leave a metamodule without a latch
            rec.success, rec.reason = False, f"unlatch {conn} refused: it is the only latch"
            return
        yield from self._wait(acm.UNLATCH_TIME_S)
        eq, target = self.latched[i].pop(conn)
        acm.open_latch(self.data, eq)
        rec.latch_events.append(LatchEvent(time_s=self.time_s, event="open", connector=conn, target=target))

    def _move(self, mv: PlannedMove, rec: MoveRecord) -> Iterator[None]:
        i = mv.ident
        self.ctrl.set_lattice(i, mv.start.physical.angles)
        for k, (p, angle) in enumerate(_pieces(mv)):
            yield from self._turn(i, p, angle, rec, f"leg {k} ({METAMODULE_JOINTS[p]} {math.degrees(angle):+.0f} deg)")
            if not rec.success:
                return
        if mv.latch is not None:
            conn = "X1" if mv.start.foot_end == "A" else "X0"
            yield from self._latch(i, conn, mv.latch, mv.end.poses()[END_BODY[conn]], rec)
            if not rec.success:
                return
            yield from self._unlatch(i, mv.start.foot_connector, rec)
            if not rec.success:
                return
        self.state[i] = mv.end
        rec.cell_error_m = self.cell_error(i, mv.end)

    # -- the run ----------------------------------------------------------------------------
    def _step(self) -> None:
        """One control tick: targets, then TICK_STEPS physics steps, servo torques sampled at each."""
        self.ctrl.apply(self.data, self.tick_s)
        m, d, idx, buf, peak = self.am.model, self.data, self._servo_flat, self._buf, self.peak.reshape(-1)
        for _ in range(TICK_STEPS):
            mujoco.mj_step(m, d)
            np.take(d.actuator_force, idx, out=buf)
            np.abs(buf, out=buf)
            np.maximum(peak, buf, out=peak)
        self.time_s += self.tick_s

    def run(self, on_frame: Callable[[mujoco.MjData], None] | None = None,
            on_progress: Callable[[int, int, float], None] | None = None) -> ExecutionResult:
        """Execute every move; the result of the whole run."""
        wall0 = time.perf_counter()
        plan, n = self.plan, self.plan.count
        queue = [list(ms) for ms in plan.moves]
        everything = sorted((m for ms in plan.moves for m in ms), key=lambda m: m.end_s)
        ends = [m.end_s for m in everything]
        finished: set[tuple[int, int]] = set()
        prefix = 0
        running: list[tuple[Iterator[None], MoveRecord, PlannedMove] | None] = [None] * n
        stopped = [False] * n
        records: list[MoveRecord] = []
        total = len(everything)
        give_up = max(ends, default=0.0) + self.opt.extra_time_s
        next_frame = 0.0
        while self.time_s < give_up:
            while prefix < total and (everything[prefix].ident, everything[prefix].index) in finished:
                prefix += 1
            for i in range(n):
                if running[i] is None and queue[i] and not stopped[i]:
                    mv = queue[i][0]
                    if self.time_s >= mv.start_s and prefix >= bisect.bisect_right(ends, mv.start_s):
                        queue[i].pop(0)
                        rec = MoveRecord(ident=i, index=mv.index, line=mv.line, start_s=self.time_s,
                                         kind="abort" if mv.aborted else "step" if mv.latch else "fold")
                        self.peak[i] = 0.0
                        running[i] = (self._move(mv, rec), rec, mv)
                slot = running[i]
                if slot is None:
                    continue
                gen, rec, mv = slot
                try:
                    next(gen)
                except StopIteration:
                    running[i] = None
                    rec.end_s = self.time_s
                    rec.max_torque_nm = {"outer": float(self.peak[i][OUTER].max()),
                                         "centre": float(self.peak[i][~OUTER].max())}
                    records.append(rec)
                    finished.add((i, mv.index))
                    if not rec.success:
                        stopped[i] = True
                        finished.update((i, m.index) for m in queue[i])
                    if on_progress:
                        on_progress(len(finished), total, self.time_s)
            if all(r is None for r in running) and all(stopped[i] or not queue[i] for i in range(n)):
                break
            self._step()
            np.maximum(self.global_peak, self.peak, out=self.global_peak)
            for c in self.monitor.check(self.data, self.time_s):
                for slot in running:
                    if slot is not None and slot[2].ident in c.metamodules:
                        slot[1].collisions += 1
            if not np.isfinite(self.data.qpos).all():
                for slot in running:
                    if slot is not None:
                        slot[1].success, slot[1].reason = False, "simulation unstable (non-finite state)"
                        records.append(slot[1])
                break
            if on_frame is not None and self.opt.frame_period_s and self.time_s >= next_frame:
                on_frame(self.data)
                next_frame += self.opt.frame_period_s
        for slot in running:  # ran out of time
            if slot is not None and slot[1] not in records:
                slot[1].success, slot[1].reason = False, f"not finished after {self.time_s:.0f} s"
                records.append(slot[1])
        finals = plan.final_states()
        cell_errors = [self.cell_error(i, finals[i]) for i in range(n)]  # assembled: before hold and load
        hold = self._hold(on_frame, next_frame) if self.opt.hold_s > 0 else None
        load = hold_load(self, self.opt.load_n, self.opt.load_s) if self.opt.load_n > 0 else None
        return ExecutionResult(source=plan.source, moves=records, collisions=list(self.monitor.collisions),
                               peak_penetration_m=self.monitor.peak_depth_m,
                               cell_errors_m=cell_errors,
                               latched=[bool(self.latched[i]) for i in range(n)], simulated_s=self.time_s,
                               wall_s=time.perf_counter() - wall0, lattice_success=plan.lattice_success,
                               hold=hold, load=load,
                               peak_torque_nm={"outer": float(self.global_peak[:, OUTER].max()),
                                               "centre": float(self.global_peak[:, ~OUTER].max())})

    def _hold(self, on_frame: Callable[[mujoco.MjData], None] | None, next_frame: float) -> HoldRecord:
        """Let the piece stand; the largest cube-centre displacement."""
        start = self.data.site_xpos[self.am.cube_sites.ravel()].copy()
        end_t, worst = self.time_s + self.opt.hold_s, 0.0
        while self.time_s < end_t:
            self._step()
            np.maximum(self.global_peak, self.peak, out=self.global_peak)
            self.monitor.check(self.data, self.time_s)
            d = np.linalg.norm(self.data.site_xpos[self.am.cube_sites.ravel()] - start, axis=1).max()
            worst = max(worst, float(d))
            if on_frame is not None and self.opt.frame_period_s and self.time_s >= next_frame:
                on_frame(self.data)
                next_frame += self.opt.frame_period_s
        return HoldRecord(duration_s=self.opt.hold_s, max_displacement_m=worst)


def _foot_site(s: LatticeState) -> Site:
    """The site its latched end sits at."""
    frame = s.module_a if s.foot_end == "A" else head_frame(s.kind, s.physical, s.module_a)
    return site_of_frame(frame)


def _pieces(mv: PlannedMove) -> list[tuple[int, float]]:
    """(physical joint, angle in rad) turned in order: the legs, or for an aborted transition
    the legs up to half its joint time and back the same way."""
    legs = [(p, d * (2 * math.pi / (3 if OUTER[p] else 4))) for p, d in mv.legs]
    if not mv.aborted:
        return legs
    half = sum(abs(a) / JOINT_SPEED_LIMIT[p] for p, a in legs) / 2
    out: list[tuple[int, float]] = []
    for p, a in legs:
        t = abs(a) / JOINT_SPEED_LIMIT[p]
        if t >= half:
            out.append((p, math.copysign(half * JOINT_SPEED_LIMIT[p], a)))
            break
        out.append((p, a))
        half -= t
    return out + [(p, -a) for p, a in reversed(out)]
