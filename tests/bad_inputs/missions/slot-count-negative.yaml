# a negative slot count
# expect-at: 5:42
# expect: slot count must be at least 1, found -1
tasks:
  - {id: t1, type: work, slots: [{count: -1}]}
