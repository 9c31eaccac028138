# a misspelt robot key
# expect-at: 4:17
# expect: unknown key 'capabilites'; did you mean 'capabilities'?
team: [{id: r1, capabilites: [a]}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
