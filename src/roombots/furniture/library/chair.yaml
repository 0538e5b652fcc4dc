# The paper's chair (Fig. 4a) by its cells, those of reconfig/recipes/chair-8.yaml: a 4 x 4 seat
# at z = 1 on four legs, and a backrest at the back (y = 3) up to z = 4. 32 cells, 8 metamodules;
# 44 x 44 cm seat 22 cm high, backrest 55 cm high.
format: roombots-goal/1
name: chair
description: the paper's chair of 8 metamodules (Fig. 4a), seat on four legs and a backrest
layers:
  - ["#..#", "....", "....", "#..#"]   # z = 0: the legs (first string y = 0, the front)
  - ["####", "####", "####", "####"]   # z = 1: the seat
  - ["....", "....", "....", "####"]   # z = 2: the backrest
  - ["....", "....", "....", "####"]   # z = 3
  - ["....", "....", "....", "####"]   # z = 4: the top rail
# The world and start row of the paper's run (those of reconfig/recipes/chair-8.yaml), so that the
# goal file and the hand-written recipe start from the same floor: only the seeding differs.
world:
  floor: {min: [-12, -16], max: [34, 18]}
  height: 8
start:
  metamodules: 8
  origin: [18, -15]
  direction: [1, 0]
  spacing: [0, 4]
