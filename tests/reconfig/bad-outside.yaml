# A bad recipe for tests: a seed cell outside the world box (x = 30 > 8).
name: bad-outside
world: {floor: {min: [-4, -4], max: [8, 8]}, height: 4}
seeds:
  - {shape: I, foot: {cell: [0, 0, 0]}, cells: [[0, 0, 0], [1, 0, 0], [2, 0, 0], [30, 0, 0]]}
