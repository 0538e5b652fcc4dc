# Built-in robot: the paper's quadruped of six modules (ROOMBOTS.md, quad6 convention).
# Spine S1-S2 lies along +x; legs dock by their X0 to the +y (L) and -y (R) sockets of the
# spine's two end cubes (S1 cube A, S2 cube B). Dock rotation 2 and a hip (M0) angle of
# +120 deg put each leg's cube B below its cube A: the robot stands on four legs, spine one
# cell above the floor. One actuated joint per module: S1/M1, S2/M1 and the four hips.
format: roombots-robot/1
name: quad6
description: "Quadruped of six modules: two-module spine, four one-module legs, six actuated joints."
modules: [S1, S2, L1, R1, L2, R2]
docks:
  - {a: S1/X1, b: S2/X0, rotation: 0}
  - {a: S1/A/+y, b: L1/X0, rotation: 2}
  - {a: S1/A/-y, b: R1/X0, rotation: 2}
  - {a: S2/B/+y, b: L2/X0, rotation: 2}
  - {a: S2/B/-y, b: R2/X0, rotation: 2}
initial_angles:
  L1/M0: 2.0943951023931953
  R1/M0: 2.0943951023931953
  L2/M0: 2.0943951023931953
  R2/M0: 2.0943951023931953
actuated: [S1/M1, S2/M1, L1/M0, R1/M0, L2/M0, R2/M0]
