# The paper's cube-like structure (Section IV-B, Fig. 5), given only by its cells: a 3 x 3 x 2
# block with a 1 x 1 x 2 notch in the middle of its y = 0 side, 16 cells, 4 metamodules.
# The hand-written recipe is reconfig/recipes/cube.yaml; the planner finds its own.
format: roombots-goal/1
name: cube
description: the paper's cube-like 3x3x2 block with a notch (Fig. 5), 4 metamodules
layers:
  - ["#.#", "###", "###"]   # z = 0 (first string y = 0)
  - ["#.#", "###", "###"]   # z = 1
# The world and start row of the paper's run (those of reconfig/recipes/cube.yaml), so that the goal
# file and the hand-written recipe start from the same floor: only the seeding differs.
world:
  floor: {min: [-12, -16], max: [34, 18]}
  height: 6
start:
  metamodules: 4
  origin: [18, -6]
  direction: [1, 0]
  spacing: [0, 5]
