# a list for selection parameters
# expect-at: 8:19
# expect: 'selection_params': expected a mapping, found a list
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
selection_params: [3]
