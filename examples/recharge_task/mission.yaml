# Two robots on batteries: each inspection (`work`) uses 1 unit of charge (reqcs), a robot holds
# 2, and there are six inspections. Neither can do its share without a charge on the way, so the
# mission has two `recharge` tasks at the charger; a robot that has run flat takes one, and the
# inspections it can afford again follow.
mission: {name: battery-round, description: "recharge task type example (docs/sdk.md)"}
arena: {size: [2, 2]}
tasks:
  - {id: w1, type: work, reqcap: camera, reqcs: 1, relinfo: {duration: 2, location: [0.5, 0.4]}}
  - {id: w2, type: work, reqcap: camera, reqcs: 1, relinfo: {duration: 2, location: [1.5, 0.4]}}
  - {id: w3, type: work, reqcap: camera, reqcs: 1, relinfo: {duration: 2, location: [0.5, 1.0]}}
  - {id: w4, type: work, reqcap: camera, reqcs: 1, relinfo: {duration: 2, location: [1.5, 1.0]}}
  - {id: w5, type: work, reqcap: camera, reqcs: 1, relinfo: {duration: 2, location: [0.5, 1.6]}}
  - {id: w6, type: work, reqcap: camera, reqcs: 1, relinfo: {duration: 2, location: [1.5, 1.6]}}
  - id: charge-a
    type: recharge
    relinfo: {station: [1.0, 1.9]}
  - id: charge-b
    type: recharge
    relinfo: {station: [1.0, 1.9], amount: 2}
