# A malformed recipe for tests: the flow list is never closed.
name: bad-yaml
seeds: [{shape: I, foot: {cell: [0, 0, 0]}
