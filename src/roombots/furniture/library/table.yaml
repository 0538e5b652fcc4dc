# A low table: the paper's chair without its backrest. A 4 x 4 top (44 x 44 cm) at z = 1,
# 22 cm high, on four corner legs. 20 cells, 5 metamodules (`furniture reshape chair table`:
# the chair's seat and legs stay, the backrest leaves).
format: roombots-goal/1
name: table
description: low table, 4x4 top 22 cm high on four legs (the chair without its backrest), 5 metamodules
layers:
  - ["#..#", "....", "....", "#..#"]   # z = 0: legs (first string y = 0)
  - ["####", "####", "####", "####"]   # z = 1: top
