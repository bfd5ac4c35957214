# Question: how much sooner do lost robots localize when a robot that knows
# where it is sees them (issue 28; Fox, Burgard, Kruppa and Thrun 2000)?
# Three robots drive east in line along the office corridor, each with a
# camera looking forward: `guide` starts with its pose known (tracking),
# `second` and `third` start lost (global). guide's camera sees second,
# second's sees third: once second knows where it is, it can tell third.
# `laser` ignores the sightings, `laser+team` weighs them.
# Sweep: dsmcl sweep scenarios/team_office.yaml --seeds 1-10 --out sweeps/team_office
name: team_office
seed: 1
duration: 40
world:
  generator: office          # 20 m x 12 m, corridor at y 4.2..6.2
robots:
  - id: guide
    start: [1.0, 5.2, 0.0]
    init: {mode: pose, pose: [1.0, 5.2, 0.0], sigma: [0.1, 0.1, 0.05]}
    controller: {type: waypoints, speed: 0.3, waypoints: [[11.0, 5.2]]}
    cameras:
      - {id: guide_front, position: [0.1, 0.0, 1.2], yaw_deg: 0, pitch_deg: 20, width: 640, height: 480, hfov_deg: 70, rate: 5}
  - id: second
    start: [3.5, 5.2, 0.0]
    controller: {type: waypoints, speed: 0.3, waypoints: [[13.5, 5.2]]}
    cameras:
      - {id: second_front, position: [0.1, 0.0, 1.2], yaw_deg: 0, pitch_deg: 20, width: 640, height: 480, hfov_deg: 70, rate: 5}
  - id: third
    start: [6.0, 5.2, 0.0]
    controller: {type: waypoints, speed: 0.3, waypoints: [[16.0, 5.2]]}
    cameras:
      - {id: third_front, position: [0.1, 0.0, 1.2], yaw_deg: 0, pitch_deg: 20, width: 640, height: 480, hfov_deg: 70, rate: 5}
init:
  mode: global
localizers:
  - name: laser
  - name: laser+team
    robot_detections: {use: positive}
outputs:
  snapshot_times: [0, 5, 20, 40]
