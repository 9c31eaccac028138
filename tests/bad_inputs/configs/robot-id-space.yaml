# an id with a space
# expect-at: 4:13
# expect: robot id 'r 1' must not contain spaces, commas, quotes or control characters
team: [{id: "r 1"}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
