# The paper's cube-like structure (Section IV-B, Fig. 5): 4 metamodules, 16 cells.
# A 3 x 3 x 2 block with a 1 x 1 x 2 notch in the middle of its y = 0 side:
#
#   z = 0 and z = 1 (x to the right, y up):   # # #
#                                             # # #
#                                             # . #
#
# Why not a full 2 x 2 x 4 or 4 x 2 x 2 box: with the hemisphere solid and the 2 mm rule, the
# last metamodule of a full box must fold into a corner touching the floor and two neighbours,
# which no single-joint turn can do without entering one of them (docs/reconfig.md).
# Shapes L and 3D-S only (every type can take them). The SRS variant is the mirror image
# (y -> 2 - y) of the common seeds: SRS and SRZ are mirror images of each other.
name: cube
description: cube-like 3x3x2 block with a notch, 4 metamodules (L, 3D-S, 3D-S, L)
types: [PAR, SRS, PER, SRZ]
world:
  floor: {min: [-12, -16], max: [34, 18]}
  height: 6
start:
  metamodules: 4
  origin: [18, -6]
  direction: [1, 0]
  spacing: [0, 5]
seeds:
  - {name: s1, shape: L, foot: {cell: [0, 2, 0], normal: [0, 0, -1]},
     cells: [[0, 2, 0], [0, 1, 0], [0, 0, 0], [0, 0, 1]]}
  - {name: s2, shape: 3D-S, foot: {cell: [1, 2, 0], normal: [-1, 0, 0]},
     cells: [[1, 2, 0], [1, 2, 1], [0, 2, 1], [0, 1, 1]]}
  - {name: s3, shape: 3D-S, foot: {cell: [2, 2, 1], normal: [-1, 0, 0]},
     cells: [[2, 2, 1], [2, 1, 1], [1, 1, 1], [1, 1, 0]]}
  - {name: s4, shape: L, foot: {cell: [2, 0, 1], normal: [0, 1, 0]},
     cells: [[2, 0, 1], [2, 0, 0], [2, 1, 0], [2, 2, 0]]}
variants:
  SRS:
    - {name: s1, shape: L, foot: {cell: [0, 0, 0], normal: [0, 0, -1]},
       cells: [[0, 0, 0], [0, 1, 0], [0, 2, 0], [0, 2, 1]]}
    - {name: s2, shape: 3D-S, foot: {cell: [1, 0, 0], normal: [-1, 0, 0]},
       cells: [[1, 0, 0], [1, 0, 1], [0, 0, 1], [0, 1, 1]]}
    - {name: s3, shape: 3D-S, foot: {cell: [2, 0, 1], normal: [-1, 0, 0]},
       cells: [[2, 0, 1], [2, 1, 1], [1, 1, 1], [1, 1, 0]]}
    - {name: s4, shape: L, foot: {cell: [2, 2, 1], normal: [0, -1, 0]},
       cells: [[2, 2, 1], [2, 2, 0], [2, 1, 0], [2, 0, 0]]}
