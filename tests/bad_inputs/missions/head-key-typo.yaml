# a misspelt key of the mission head
# expect-at: 4:20
# expect: unknown key 'descripton'; did you mean 'description'?
mission: {name: x, descripton: y}
tasks:
  - {id: t1, type: work, relinfo: {duration: 1}}
