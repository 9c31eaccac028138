# Used by test_run_config.cpp: a config in this folder names it by a relative path.
mission: {name: small}
arena: {size: [3, 3]}
tasks:
  - {id: carry, type: work, reqcap: gripper, reqno: 2, relinfo: {duration: 4}}
  - {id: look, type: work, reqcap: camera, deps: [carry], relinfo: {duration: 2}}
