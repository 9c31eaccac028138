# an empty slot list
# expect-at: 5:33
# expect: task 't1': 'slots' must list at least one slot
tasks:
  - {id: t1, type: work, slots: []}
