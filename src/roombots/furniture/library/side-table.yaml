# A side table: a 3 x 3 top (33 x 33 cm) at z = 3, 44 cm high, on one central column.
# 12 cells, 3 metamodules.
format: roombots-goal/1
name: side-table
description: pedestal side table, 3x3 top 44 cm high on a central column, 3 metamodules
layers:
  - ["...", ".#.", "..."]   # z = 0: column (first string y = 0)
  - ["...", ".#.", "..."]   # z = 1
  - ["...", ".#.", "..."]   # z = 2
  - ["###", "###", "###"]   # z = 3: top
