# a dependency on a misspelt task
# expect-at: 6:5
# expect: task 'b' depends on unknown task 'lfit'; did you mean 'lift'?
tasks:
  - {id: lift, type: work}
  - {id: b, type: work, deps: [lfit]}
