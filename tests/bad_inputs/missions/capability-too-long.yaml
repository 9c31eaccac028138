# a capability name of 300 bytes, over the limit of 256
# expect-at: 5:34
# expect: 'reqcap': a capability name of 300 bytes is longer than the limit of 256
tasks:
  - {id: t1, type: work, reqcap: [cccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccc], relinfo: {duration: 1}}
