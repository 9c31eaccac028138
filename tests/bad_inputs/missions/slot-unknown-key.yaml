# a misspelt slot key
# expect-at: 5:35
# expect: unknown key 'cout'; did you mean 'count'?
tasks:
  - {id: t1, type: work, slots: [{cout: 1}]}
