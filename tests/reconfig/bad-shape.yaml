# A bad recipe for tests: an S shape, which PER metamodules cannot take (shape_counts: S 0).
name: bad-shape
types: [PER]
world: {floor: {min: [-4, -4], max: [8, 8]}, height: 4}
seeds:
  - {shape: S, foot: {cell: [0, 0, 0]}, cells: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [2, 1, 0]]}
