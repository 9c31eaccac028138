# a misspelt generator key
# expect-at: 4:29
# expect: unknown key 'prefx'; did you mean 'prefix'?
team: {generate: {count: 2, prefx: a}}
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
