# a list for relinfo
# expect-at: 5:35
# expect: 'relinfo': expected a mapping, found a list
tasks:
  - {id: t1, type: work, relinfo: [1]}
