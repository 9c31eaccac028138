# a config that names itself as its mission
# expect-at: 5:10
# expect: 'mission' names this run config itself; expected a mission file
team: [{id: r1}]
mission: mission-self.yaml
