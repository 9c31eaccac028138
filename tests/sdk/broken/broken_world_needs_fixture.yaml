# Fixture for the task type that needs space but does not declare it: on kinematic it reaches
# its goal; with only what it declares (nothing) it cannot.
arena: {size: [2, 2]}
valid: {id: t, type: contract-broken-world-needs, reqno: 1, relinfo: {goal: [1.5, 1.5]}}
invalid:
  - error: "goal"
    task: {id: bad, type: contract-broken-world-needs, relinfo: {}}
world: kinematic
time_limit: 60
