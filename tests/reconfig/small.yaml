# A small, fast recipe for tests: the first two seeds of the cube, two metamodules nearby.
name: small
types: [SRS, PER, SRZ]
world:
  floor: {min: [-6, -8], max: [16, 10]}
  height: 5
start: {metamodules: 2, origin: [8, -3], direction: [1, 0], spacing: [0, 5]}
seeds:
  - {name: s1, shape: L, foot: {cell: [0, 2, 0], normal: [0, 0, -1]},
     cells: [[0, 2, 0], [0, 1, 0], [0, 0, 0], [0, 0, 1]]}
  - {name: s2, shape: 3D-S, foot: {cell: [1, 2, 0], normal: [-1, 0, 0]},
     cells: [[1, 2, 0], [1, 2, 1], [0, 2, 1], [0, 1, 1]]}
