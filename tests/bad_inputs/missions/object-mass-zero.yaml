# an object without mass
# expect-at: 5:21
# expect: 'mass': expected a positive number (kg), found 0
objects:
  - {id: box, mass: 0}
tasks:
  - {id: t1, type: work, relinfo: {duration: 1}}
