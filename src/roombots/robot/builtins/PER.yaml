# Built-in robot: one PER metamodule (ROOMBOTS.md, metamodule convention: dock rotation k = 2).
format: roombots-robot/1
name: PER
description: "PER metamodule: module A's X1 docked to module B's X0, B turned 2 x 90 deg about +x."
modules: [A, B]
docks:
  - {a: A/X1, b: B/X0, rotation: 2}
# all six joints actuated (the default when 'actuated' is omitted)
