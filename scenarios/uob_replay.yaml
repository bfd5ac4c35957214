# A real log in the simulator's place: can the laser localizer find itself
# from nothing in a recorded ROS 1 bag (University of Birmingham, lower ground
# floor, 1,640 scans) against the building's map_server map? The same run as
# `dsmcl replay --log ../shared/data/real/uob_lgfloor/lgfloor2.bag --map
# ../shared/data/real/uob_lgfloor/lgfloor.yaml --init global`: a run over a
# log is a scenario whose `source` is the log (paths relative to this file;
# the shared data sit beside the project's folder). Without reference poses
# the figures are the beams' fit to the map once the estimate is confident.
name: uob_replay
seed: 2
source:
  log: ../../shared/data/real/uob_lgfloor/lgfloor2.bag
  map: ../../shared/data/real/uob_lgfloor/lgfloor.yaml
init: {mode: global}
localizers:
  - name: mcl
outputs:
  snapshot_interval: 30
