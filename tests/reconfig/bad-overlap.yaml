# A bad recipe for tests: the second seed overlaps the first at cell [3, 0, 0].
name: bad-overlap
world: {floor: {min: [-4, -4], max: [8, 8]}, height: 4}
seeds:
  - {shape: I, foot: {cell: [0, 0, 0]}, cells: [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]]}
  - {shape: L, foot: {cell: [3, 0, 0]}, cells: [[3, 0, 0], [3, 1, 0], [3, 2, 0], [2, 2, 0]]}
