# A valid run config, named as a mission by configs/mission-is-run-config.yaml (not a case itself).
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
