team: [{id: r1}]
mission: no_such_mission.yaml
