# an unclosed flow list
# expect-at: 5:1
# expect: not valid YAML: 
team: [{id: r1}
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
