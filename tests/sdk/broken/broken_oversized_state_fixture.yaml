# Fixture for the task type whose saved state is too long for a status: its round trip must fail.
arena: {size: [2, 2]}
valid: {id: t, type: contract-broken-oversized-state, reqno: 1}
invalid:
  - error: "unknown"
    task: {id: bad, type: contract-broken-oversized-state, relinfo: {what: 1}}
time_limit: 5
