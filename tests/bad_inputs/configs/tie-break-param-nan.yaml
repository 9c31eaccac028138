# NaN for a tie-break parameter
# expect-at: 8:45
# expect: 'cost_epsilon': expected a finite number (s), found .nan
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
tie_break: {id: gpr, params: {cost_epsilon: .nan}}
