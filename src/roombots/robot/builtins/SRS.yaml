# Built-in robot: one SRS metamodule (ROOMBOTS.md, metamodule convention: dock rotation k = 1).
format: roombots-robot/1
name: SRS
description: "SRS metamodule: module A's X1 docked to module B's X0, B turned 1 x 90 deg about +x."
modules: [A, B]
docks:
  - {a: A/X1, b: B/X0, rotation: 1}
# all six joints actuated (the default when 'actuated' is omitted)
