arena: {size: [2, 2]}
valid:
  id: charge
  type: recharge
  relinfo: {station: [1.5, 1.5], amount: 40}
invalid:
  - error: "a recharge needs relinfo 'station'"
    task: {id: no-station, type: recharge, relinfo: {amount: 5}}
  - error: "the station is outside the arena"
    task: {id: far, type: recharge, relinfo: {station: [3, 1]}}
  - error: "must be a finite number > 0"
    task: {id: nothing, type: recharge, relinfo: {station: [1, 1], amount: 0}}
