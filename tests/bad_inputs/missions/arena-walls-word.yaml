# a word for a flag
# expect-at: 4:30
# expect: 'walls': expected true or false, found 'maybe'
arena: {size: [5, 5], walls: maybe}
tasks:
  - {id: t1, type: work, relinfo: {duration: 1}}
