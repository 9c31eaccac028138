# no team at all
# expect-at: 4:1
# expect: missing required field 'team'
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
