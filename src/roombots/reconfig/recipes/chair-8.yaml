# A chair of 8 metamodules (the paper's Fig. 4a): a 4 x 4 seat on four legs and a backrest,
# from I, L and U shapes as in the paper. Seeds a..h in filling order (x to the right, y to
# the back, one grid per layer):
#
#   z = 0        z = 1        z = 2        z = 3        z = 4
#   f . . g      f b c g      f e e g      f e e g      h h h h     y = 3 (back)
#   . . . .      a b c d      . . . .      . . . .      . . . .
#   . . . .      a b c d      . . . .      . . . .      . . . .
#   a . . d      a b c d      . . . .      . . . .      . . . .     y = 0 (front)
#
#   a, d  front legs: L from the floor, up one cell and back along the seat's sides
#   b, c  the seat's middle strips: I lying at z = 1, latched to the side of a, then of b
#   e     the back panel: U standing on the back end of the strips
#   f, g  the back posts: I standing on the floor, through the seat up to the panel's top
#   h     the top rail: I lying on the posts and the panel
#
# Why this order: every fold needs room. The middle strips go in while their 2-wide slot
# still has an open side (b next to a, c next to b, then d folds up from the floor next to c;
# with both front legs in first, no free arrival and fold into a strip exists); the panel goes
# in before the posts, each post rises from the floor with its outer side open, and the rail
# comes last, from above. The world is 8 layers high, which leaves room above the backrest
# for the rail's fold. Types: SRS, PER and SRZ take I, L and U and share the seeds; PAR cannot take U and
# builds the same cells with a variant (below). Start: the 8 metamodules lie in a row at
# x = 18, y = -15 .. 13, 15 to 30 steps from their seeds.
name: chair-8
description: chair of 8 metamodules (Fig. 4a), a 4x4 seat on legs and a backrest (I, L, U)
types: [PAR, SRS, PER, SRZ]
world:
  floor: {min: [-12, -16], max: [34, 18]}
  height: 8
start:
  metamodules: 8
  origin: [18, -15]
  direction: [1, 0]
  spacing: [0, 4]
seeds:
  - {name: a, shape: L, foot: {cell: [0, 0, 0], normal: [0, 0, -1]},
     cells: [[0, 0, 0], [0, 0, 1], [0, 1, 1], [0, 2, 1]]}
  - {name: b, shape: I, foot: {cell: [1, 0, 1], normal: [-1, 0, 0]},
     cells: [[1, 0, 1], [1, 1, 1], [1, 2, 1], [1, 3, 1]]}
  - {name: c, shape: I, foot: {cell: [2, 0, 1], normal: [-1, 0, 0]},
     cells: [[2, 0, 1], [2, 1, 1], [2, 2, 1], [2, 3, 1]]}
  - {name: d, shape: L, foot: {cell: [3, 0, 0], normal: [0, 0, -1]},
     cells: [[3, 0, 0], [3, 0, 1], [3, 1, 1], [3, 2, 1]]}
  - {name: e, shape: U, foot: {cell: [2, 3, 2], normal: [0, 0, -1]},
     cells: [[2, 3, 2], [2, 3, 3], [1, 3, 3], [1, 3, 2]]}
  - {name: f, shape: I, foot: {cell: [0, 3, 0], normal: [0, 0, -1]},
     cells: [[0, 3, 0], [0, 3, 1], [0, 3, 2], [0, 3, 3]]}
  - {name: g, shape: I, foot: {cell: [3, 3, 0], normal: [0, 0, -1]},
     cells: [[3, 3, 0], [3, 3, 1], [3, 3, 2], [3, 3, 3]]}
  - {name: h, shape: I, foot: {cell: [0, 3, 4], normal: [0, 0, -1]},
     cells: [[0, 3, 4], [1, 3, 4], [2, 3, 4], [3, 3, 4]]}
variants:
  # PAR cannot take U: the backrest's 2 x 2 panel and rail become two L's, p and q, hanging
  # from the posts' tops down onto the strips (z = 2: f p q g, z = 3: f p q g, z = 4: p p q q),
  # after the posts.
  PAR:
    - {name: a, shape: L, foot: {cell: [0, 0, 0], normal: [0, 0, -1]},
       cells: [[0, 0, 0], [0, 0, 1], [0, 1, 1], [0, 2, 1]]}
    - {name: b, shape: I, foot: {cell: [1, 0, 1], normal: [-1, 0, 0]},
       cells: [[1, 0, 1], [1, 1, 1], [1, 2, 1], [1, 3, 1]]}
    - {name: c, shape: I, foot: {cell: [2, 0, 1], normal: [-1, 0, 0]},
       cells: [[2, 0, 1], [2, 1, 1], [2, 2, 1], [2, 3, 1]]}
    - {name: d, shape: L, foot: {cell: [3, 0, 0], normal: [0, 0, -1]},
       cells: [[3, 0, 0], [3, 0, 1], [3, 1, 1], [3, 2, 1]]}
    - {name: f, shape: I, foot: {cell: [0, 3, 0], normal: [0, 0, -1]},
       cells: [[0, 3, 0], [0, 3, 1], [0, 3, 2], [0, 3, 3]]}
    - {name: g, shape: I, foot: {cell: [3, 3, 0], normal: [0, 0, -1]},
       cells: [[3, 3, 0], [3, 3, 1], [3, 3, 2], [3, 3, 3]]}
    - {name: p, shape: L, foot: {cell: [0, 3, 4], normal: [0, 0, -1]},
       cells: [[0, 3, 4], [1, 3, 4], [1, 3, 3], [1, 3, 2]]}
    - {name: q, shape: L, foot: {cell: [3, 3, 4], normal: [0, 0, -1]},
       cells: [[3, 3, 4], [2, 3, 4], [2, 3, 3], [2, 3, 2]]}
