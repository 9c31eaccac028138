# two objects with one id
# expect-at: 6:10
# expect: duplicate object id 'box' (first declared at 
objects:
  - {id: box}
  - {id: box}
tasks:
  - {id: t1, type: work, relinfo: {duration: 1}}
