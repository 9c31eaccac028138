# the command-line form in the file
# expect-at: 8:11
# expect: 'failures': expected a list of {robot, at}, found a scalar
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
failures: r1@3
