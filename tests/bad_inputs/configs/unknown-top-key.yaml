# a misspelt top-level key
# expect-at: 8:1
# expect: unknown key 'seeed'; did you mean 'seed'?
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
seeed: 1
