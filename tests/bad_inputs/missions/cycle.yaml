# a three-task dependency cycle
# expect-at: 6:5
# expect: dependency cycle: b -> c -> a -> b
tasks:
  - {id: a, type: work, deps: [c]}
  - {id: b, type: work, deps: [a]}
  - {id: c, type: work, deps: [b]}
