# Question: in a world identical under a half turn, laser-only MCL cannot
# tell which half the robot is in; does one camera on one side of it, which
# the robot passes, settle it? (Issue 13; the reviewer: "the performance in
# highly symmetrical environments is the strong point".) The world is the
# symmetric_corridor generator (20 m corridor, rooms on both sides, the same
# after a 180 degree turn about the origin). The robot starts in the west
# half not knowing where (global init) and drives east along the corridor at
# 0.3 m/s, starting under a wall camera; a laser-only filter ends in either
# half, the camera localizers in the right one.
name: symmetric_corridor
seed: 1
duration: 40
world:
  generator: symmetric_corridor
robot:
  start: [-8.0, 0.0, 0.0]
controller:
  type: waypoints
  speed: 0.3
  waypoints: [[3.0, 0.0]]
cameras:
  - id: west
    position: [-7.0, -0.9, 2.4]     # on the corridor's south wall
    look_at: [-7.0, 0.6, 0.0]
    width: 480
    height: 360
    hfov_deg: 90
    rate: 10
init:
  mode: global
localizers:
  - name: laser
  - name: laser+cameras
    camera_detections: {use: positive}
  - name: laser+cameras+negative
    camera_detections: {use: positive+negative}
outputs:
  snapshot_times: [0, 2, 10, 40]
