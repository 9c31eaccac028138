# a misspelt task key
# expect-at: 5:26
# expect: unknown key 'dep'; did you mean 'deps'?
tasks:
  - {id: t1, type: work, dep: [a]}
