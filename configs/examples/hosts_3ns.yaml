# A run on three "hosts" that are network namespaces of this machine (docs/architecture.md
# "Several hosts"): the world and the orchestrator on h1, robots 0-1 on h2 and 2-3 on h3, over
# the addresses 10.231.0.1-3, which exist only inside the namespaces. As root, make them first:
#
#   for n in bnl_h1 bnl_h2 bnl_h3; do ip netns add $n; ip -n $n link set lo up; done
#   ip -n bnl_h1 link add br0 type bridge
#   ip -n bnl_h1 addr add 10.231.0.1/24 dev br0; ip -n bnl_h1 link set br0 up
#   for i in 2 3; do
#     ip -n bnl_h1 link add p$i type veth peer name e0 netns bnl_h$i
#     ip -n bnl_h1 link set p$i master br0 up
#     ip -n bnl_h$i addr add 10.231.0.$i/24 dev e0; ip -n bnl_h$i link set e0 up
#   done
#
# then run the orchestrator inside h1, and remove the namespaces afterwards:
#
#   ip netns exec bnl_h1 build/bin/swarm run configs/examples/hosts_3ns.yaml --out runs/hosts
#   for n in bnl_h1 bnl_h2 bnl_h3; do ip netns del $n; done
#
# On real machines, use `launcher: ssh` with `target: [user@]machine` and their addresses.
scenario:
  name: hosts_3ns
  dt_s: 0.2
  max_steps: 300
  arena: {width_m: 10.0, height_m: 10.0, walls: true}
  formations:
    - start_m: [-3.5, 0.0]
      goal_m: [3.5, 0.0]
      topology: complete
      robots:
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
  obstacles:
    pattern: opposite
    count: 4
    radius_m: 0.1
    speed_mps: 0.4
    spawn_distance_m: 3.5
    lateral_spread_m: 1.0
run:
  episodes: 2
  seed: 1
  policy: orca
hosts:
  world: h1
  machines:
    - {name: h1, address: 10.231.0.1}
    - {name: h2, address: 10.231.0.2, launcher: netns, target: bnl_h2, robots: [0, 1]}
    - {name: h3, address: 10.231.0.3, launcher: netns, target: bnl_h3, robots: [2, 3]}
