# a misspelt world model: one line, nearest ids first
# expect-at: 8:8
# expect: no world_model plugin with id 'kinematc'; did you mean 'kinematic'?; available world_model plugins: kinematic 
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
world: kinematc
