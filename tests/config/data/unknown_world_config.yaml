# Valid as a file; names a world model that does not exist.
mission: small_mission.yaml
team:
  - {id: r1, capabilities: [gripper, camera]}
  - {id: r2, capabilities: [gripper]}
world: kinematc
