# Fixture for the task type whose restore() only pretends: its round trip must fail.
arena: {size: [2, 2]}
valid: {id: t, type: contract-broken-restore, reqno: 1}
invalid:
  - error: "unknown"
    task: {id: bad, type: contract-broken-restore, relinfo: {what: 1}}
time_limit: 5
