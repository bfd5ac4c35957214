# Question: in a world identical under a half turn, laser-only MCL cannot
# tell which half a lost robot is in (symmetric_corridor.yaml: it ends at
# the mirror pose in about half the seeds). Does a second robot that knows
# where it is, and whose forward camera sees the lost one, settle it
# (issue 28; Fox, Burgard, Kruppa and Thrun 2000)? Two robots drive east
# along the corridor of the symmetric_corridor generator, 2.5 m apart: `lead`
# behind, started with its pose known, `lost` ahead, started global. Both
# wear a camera looking forward; lead's sees lost's marker (its own colours),
# and each sighting weighs lost's belief by lead's through the sighting.
# `laser` ignores the sightings, `laser+team` weighs them.
name: team_symmetric
seed: 1
duration: 40
world:
  generator: symmetric_corridor
robots:
  - id: lead
    start: [-8.5, 0.0, 0.0]
    init: {mode: pose, pose: [-8.5, 0.0, 0.0], sigma: [0.1, 0.1, 0.05]}
    controller: {type: waypoints, speed: 0.3, waypoints: [[2.5, 0.0]]}
    cameras:
      - {id: lead_front, position: [0.1, 0.0, 1.2], yaw_deg: 0, pitch_deg: 20, width: 640, height: 480, hfov_deg: 70, rate: 5}
  - id: lost
    start: [-6.0, 0.0, 0.0]
    controller: {type: waypoints, speed: 0.3, waypoints: [[5.0, 0.0]]}
    cameras:
      - {id: lost_front, position: [0.1, 0.0, 1.2], yaw_deg: 0, pitch_deg: 20, width: 640, height: 480, hfov_deg: 70, rate: 5}
init:
  mode: global
localizers:
  - name: laser
  - name: laser+team
    robot_detections: {use: positive}
outputs:
  snapshot_times: [0, 5, 20, 40]
