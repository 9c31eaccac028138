# the same in ODE, whose wheels are turned faster (20 rad/s: 0.15 m/s) but not fast enough
# expect-at: 4:8
# expect: robot 'r1': max_speed 0.2 m/s is above what this world's wheels allow, 0.15 m/s (max_wheel_speed 20 rad/s
team: [{id: r1, max_speed: 0.2}]
world: {id: ode, params: {max_wheel_speed: 20}}
mission:
  arena: {size: [2, 2]}
  tasks: [{id: t1, type: work, relinfo: {duration: 1}}]
