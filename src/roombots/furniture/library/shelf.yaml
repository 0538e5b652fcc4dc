# A low shelf: two side walls (2 cells deep, 4 high) with a bottom board and a top board
# between them, leaving a 22 x 22 cm opening; 44 x 22 x 44 cm. 24 cells, 6 metamodules.
format: roombots-goal/1
name: shelf
description: low shelf, two side walls with a bottom and a top board, 44x22x44 cm, 6 metamodules
layers:
  - ["####", "####"]   # z = 0: bottom board between the walls (first string y = 0)
  - ["#..#", "#..#"]   # z = 1: opening
  - ["#..#", "#..#"]   # z = 2: opening
  - ["####", "####"]   # z = 3: top board
