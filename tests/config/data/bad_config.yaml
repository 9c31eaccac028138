# Four mistakes (the last: too few grippers for the mission), all reported by one `demir validate` (tests/config/validate_cli_test.sh).
mission: small_mission.yaml
team:
  - {id: r1, capabilities: [gripper], max_speed: -1}
  - {id: r1, capabilities: [camera]}
selection: dptts
