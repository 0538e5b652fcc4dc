# A bad recipe for tests: a standing I (SRZ can take it there) in a shaft of obstacles under the
# world's ceiling (4 layers): no metamodule can get its free end onto the foot site.
name: bad-unreachable
types: [SRZ]
world:
  floor: {min: [-4, -4], max: [8, 8]}
  height: 4
  obstacles: [[1, 0, 0], [1, 0, 1], [1, 0, 2], [1, 0, 3], [-1, 0, 0], [-1, 0, 1], [-1, 0, 2],
              [-1, 0, 3], [0, 1, 0], [0, 1, 1], [0, 1, 2], [0, 1, 3], [0, -1, 0], [0, -1, 1],
              [0, -1, 2], [0, -1, 3]]
seeds:
  - {shape: I, foot: {cell: [0, 0, 0], normal: [0, 0, -1]},
     cells: [[0, 0, 0], [0, 0, 1], [0, 0, 2], [0, 0, 3]]}
