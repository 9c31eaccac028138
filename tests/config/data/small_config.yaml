# Used by test_run_config.cpp.
name: small-run
mission: small_mission.yaml
team:
  - {id: r1, capabilities: [gripper, camera], start: {position: [0.5, 0.5], heading: 1.0}}
  - {id: r2, capabilities: gripper, capacity: 50, max_speed: 0.1, radius: 0.04}
world: {id: kinematic, params: {reach: 0.04}}
transport: ideal
tie_break: {id: gpr, params: {cost_epsilon: 1.0e-6}}
selection: greedy
selection_params: {horizon: 3}
cost_functions:
  work: {id: travel-time, params: {duration_weight: 1.0}}
task_types:
  work: {tolerance: 0.05}
agent: {auction_deadline: 0.5, heartbeat_period: 0.5, failure_timeout: 3, switch_margin: 0.1,
        statuses: periodic, defer_announce: true}
seed: 42
time_step: 0.1
time_limit: 600
