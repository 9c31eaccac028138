# a plugin of another kind named as the transport
# expect-at: 8:12
# expect: no transport plugin with id 'gpr'; 'gpr' is a tie_break_rule plugin (
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
transport: gpr
