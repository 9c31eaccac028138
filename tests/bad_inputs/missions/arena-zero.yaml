# an arena of no size
# expect-at: 4:15
# expect: 'size': expected two positive extents [x, y] in metres, found [0, 5]
arena: {size: [0, 5]}
tasks:
  - {id: t1, type: work, relinfo: {duration: 1}}
