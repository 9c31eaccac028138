# a run config named as the mission
# expect-at: 5:10
# expect: mission file '../include/run_config.yaml' is a run config (it has 'team' or 'mission'), not a mission
team: [{id: r1}]
mission: ../include/run_config.yaml
