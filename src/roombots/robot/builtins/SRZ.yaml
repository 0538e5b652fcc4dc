# Built-in robot: one SRZ metamodule (ROOMBOTS.md, metamodule convention: dock rotation k = 3).
format: roombots-robot/1
name: SRZ
description: "SRZ metamodule: module A's X1 docked to module B's X0, B turned 3 x 90 deg about +x."
modules: [A, B]
docks:
  - {a: A/X1, b: B/X0, rotation: 3}
# all six joints actuated (the default when 'actuated' is omitted)
