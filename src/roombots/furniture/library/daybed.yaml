# A daybed: an 8 x 4 lying surface (88 x 44 cm) at z = 1 on four corner legs, with a headboard
# at x = 0 up to z = 3 (44 cm). 44 cells, 11 metamodules.
format: roombots-goal/1
name: daybed
description: daybed, 8x4 lying surface 22 cm high on four legs with a 44 cm headboard, 11 metamodules
layers:
  - ["#......#", "........", "........", "#......#"]   # z = 0: legs (first string y = 0)
  - ["########", "########", "########", "########"]   # z = 1: lying surface
  - ["#.......", "#.......", "#.......", "#......."]   # z = 2: headboard
  - ["#.......", "#.......", "#.......", "#......."]   # z = 3: headboard
