# an obstacle outside the arena
# expect-at: 6:24
# expect: obstacle centre at [9, 9] is outside the arena (from [0, 0] to [5, 5] m)
arena:
  size: [5, 5]
  obstacles: [{center: [9, 9], size: [1, 1]}]
tasks:
  - {id: t1, type: work, relinfo: {duration: 1}}
