# Built-in robot: one PAR metamodule (ROOMBOTS.md, metamodule convention: dock rotation k = 0).
format: roombots-robot/1
name: PAR
description: "PAR metamodule: module A's X1 docked to module B's X0, B turned 0 x 90 deg about +x."
modules: [A, B]
docks:
  - {a: A/X1, b: B/X0, rotation: 0}
# all six joints actuated (the default when 'actuated' is omitted)
