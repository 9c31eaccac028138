# Fixture for the deliberately broken task type: every contract test but the first must fail.
arena: {size: [2, 2]}
objects:
  - {id: crate, kind: box, pose: {position: [1.0, 1.0]}}
valid: {id: t, type: contract-broken-task, reqno: 1, relinfo: {object: crate}}
invalid:
  - error: "unknown object"
    task: {id: bad, type: contract-broken-task, relinfo: {object: ghost}}
time_limit: 5
