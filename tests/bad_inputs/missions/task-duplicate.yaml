# the same task twice
# expect-at: 6:5
# expect: duplicate task id 't1'
tasks:
  - {id: t1, type: work}
  - {id: t1, type: work}
