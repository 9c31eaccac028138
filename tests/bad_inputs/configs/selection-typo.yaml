# a misspelt selection
# expect-at: 8:12
# expect: unknown selection 'dptts'; did you mean 'dptss'?
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
selection: dptts
