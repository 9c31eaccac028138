# an object outside the arena
# expect-at: 6:32
# expect: object 'box' at [7, 1] is outside the arena
arena: {size: [5, 5]}
objects:
  - {id: box, pose: {position: [7, 1]}}
tasks:
  - {id: t1, type: work, relinfo: {duration: 1}}
