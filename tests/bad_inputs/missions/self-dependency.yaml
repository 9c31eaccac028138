# a task that depends on itself
# expect-at: 5:5
# expect: dependency cycle: a -> a
tasks:
  - {id: a, type: work, deps: [a]}
