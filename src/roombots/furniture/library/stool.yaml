# A stool: a 4 x 2 seat (44 x 22 cm) at z = 2, 33 cm high, on two pairs of legs (x = 0 and
# x = 3, each 2 cells deep and 2 high). 16 cells, 4 metamodules. Half of the bench: the bench
# is two stools side by side (`furniture reshape stool bench` keeps this one standing).
format: roombots-goal/1
name: stool
description: stool, 4x2 seat 33 cm high on two pairs of legs, 4 metamodules
layers:
  - ["#..#", "#..#"]   # z = 0: legs (first string y = 0)
  - ["#..#", "#..#"]   # z = 1: legs
  - ["####", "####"]   # z = 2: seat
