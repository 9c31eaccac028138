# a zmq_radio tcp endpoint on an address of no interface of this machine (validate binds to try)
# expect-at: 7:47
# expect: cannot bind 'tcp://10.255.255.1:5555' on this machine: Cannot assign requested address
team: [{id: r1}]
mission:
  tasks: [{id: t1, type: work, relinfo: {duration: 1}}]
transport: {id: zmq_radio, params: {endpoint: "tcp://10.255.255.1:5555"}}
