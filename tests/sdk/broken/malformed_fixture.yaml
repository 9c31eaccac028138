# A fixture with a mistake: the suite must say where, not crash.
arena: {size: [2, 2]}
valid: {id: t, type: contract-broken-task, relinfo: {}}
invalid: {not: a list}
