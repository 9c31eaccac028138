# a max_speed the Box2D world's wheels cannot reach (10 rad/s × 7.5 mm): refused, never capped
# expect-at: 6:5
# expect: robot 'r2': max_speed 0.5 m/s is above what this world's wheels allow, 0.075 m/s (max_wheel_speed 10 rad/s × wheel_radius 0.0075 m)
team:
  - {id: r1, max_speed: 0.075}
  - {id: r2, max_speed: 0.5}
world: box2d
mission:
  arena: {size: [2, 2]}
  tasks: [{id: t1, type: work, relinfo: {duration: 1}}]
