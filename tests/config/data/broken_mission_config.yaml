team: [{id: r1}]
mission: cycle.yaml
