# The paper's cube-like structure (Section IV-B, Fig. 5), given only by its cells: a 3 x 3 x 2
# block with a 1 x 1 x 2 notch in the middle of its y = 0 side, 16 cells, 4 metamodules.
# The hand-written recipe is reconfig/recipes/cube.yaml; the planner finds its own.
format: roombots-goal/1
name: cube
description: the paper's cube-like 3x3x2 block with a notch (Fig. 5), 4 metamodules
layers:
  - ["#.#", "###", "###"]   # z = 0 (first string y = 0)
  - ["#.#", "###", "###"]   # z = 1
