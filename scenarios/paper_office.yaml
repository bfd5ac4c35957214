# Question: how much faster does a robot localize globally when fixed wall
# cameras see it? The paper's experiment (Fig. 7), in a building where laser
# and odometry alone stay ambiguous: a 56 m corridor with 14 identical
# offices on each side (worlds/paper_office.yaml), ended by a plain wall in
# the west and a lobby in the east. The robot does not know where it starts
# (global init): it leaves an office and drives east along the corridor at
# 0.3 m/s. For its first minute every office looks like the next, so the
# laser-only filter keeps several hypotheses 4 m apart and settles only when
# the lobby comes into laser range (about 120 s in), or on a wrong one.
# Two wall cameras whose views do not overlap: one on the corridor's south
# wall, which the robot reaches 60-65 s in, and one in the lobby. Three
# localizers on the identical stream: laser only, laser + camera detections
# (the paper), and laser + detections + frames without the robot (negative
# detections, the paper's future work). tests/scenarios/paper_office_test.cpp
# checks the paper's claim over 20 seeds.
name: paper_office
seed: 1
duration: 135
world:
  file: worlds/paper_office.yaml
robot:
  start: [21.95, 8.5, -1.5708]       # in the fifth office from the west, facing its door
controller:
  type: waypoints
  speed: 0.3
  waypoints: [[21.95, 5.0], [60.0, 5.0], [60.0, 8.0]]
obstacles:
  - {name: visitor, shape: circle, radius: 0.22, waypoints: [[58.0, 1.0], [64.0, 1.5], [63.0, 9.5]], speed: 0.5}
  - {name: receptionist, shape: circle, radius: 0.25, waypoints: [[58.5, 9.6], [61.5, 9.6]], speed: 0.3}
cameras:
  - id: corridor
    position: [39.0, 4.1, 2.4]       # on the corridor's south wall, between two doors
    look_at: [39.0, 5.6, 0.0]
    width: 480
    height: 360
    hfov_deg: 90
    rate: 10
    image_noise: 2
  - id: lobby
    position: [65.5, 2.0, 2.6]       # in the lobby's south-east corner
    look_at: [61.0, 6.0, 0.0]
    width: 480
    height: 360
    hfov_deg: 90
    rate: 10
    image_noise: 2
init:
  mode: global
localizers:
  - name: laser
  - name: laser+cameras
    camera_detections: {use: positive}
  - name: laser+cameras+negative
    camera_detections: {use: positive+negative}
outputs:
  snapshot_times: [0, 10, 30, 60, 62, 64, 70, 90, 120, 135]
