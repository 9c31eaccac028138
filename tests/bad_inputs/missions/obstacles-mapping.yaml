# a mapping where a list is expected
# expect-at: 6:14
# expect: 'obstacles': expected a list, found a mapping
arena:
  size: [5, 5]
  obstacles: {center: [1, 1]}
tasks:
  - {id: t1, type: work, relinfo: {duration: 1}}
