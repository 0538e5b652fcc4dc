# A bench: an 8 x 2 seat (88 x 22 cm) at z = 2, 33 cm high, on four pairs of legs (x = 0, 3, 4,
# 7). 32 cells, 8 metamodules: two stools side by side (the stool is its x = 0..3 half).
format: roombots-goal/1
name: bench
description: bench, 8x2 seat 33 cm high on four pairs of legs (two stools side by side), 8 metamodules
layers:
  - ["#..##..#", "#..##..#"]   # z = 0: legs (first string y = 0)
  - ["#..##..#", "#..##..#"]   # z = 1: legs
  - ["########", "########"]   # z = 2: seat
