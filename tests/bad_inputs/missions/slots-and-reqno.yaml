# both ways of writing slots
# expect-at: 5:43
# expect: task 't1': write either 'reqcap' + 'reqno' (one slot) or 'slots' (several), not both
tasks:
  - {id: t1, type: work, reqno: 1, slots: [{count: 1}]}
