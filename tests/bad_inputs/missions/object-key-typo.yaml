# a misspelt object key
# expect-at: 5:15
# expect: unknown key 'mas'; did you mean 'mass'?
objects:
  - {id: box, mas: 1}
tasks:
  - {id: t1, type: work, relinfo: {duration: 1}}
