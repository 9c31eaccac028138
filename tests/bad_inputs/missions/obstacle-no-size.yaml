# an obstacle without a size
# expect-at: 6:15
# expect: missing required field 'size': expected [x, y] in metres
arena:
  size: [5, 5]
  obstacles: [{center: [1, 1]}]
tasks:
  - {id: t1, type: work, relinfo: {duration: 1}}
