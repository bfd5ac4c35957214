# Kidnapping in the office, laser only: the robot is tracked from a known
# start, then at t = 25 s it is carried 7 m down the corridor and turned
# round, without its odometry knowing. Augmented MCL (w_slow / w_fast) injects random samples
# when the likelihood drops; the second localizer has recovery switched off.
name: office_kidnap
seed: 1
duration: 75
world:
  generator: office
robot:
  start: [1.5, 5.2, 0.0]
controller:
  type: waypoints
  speed: 0.3
  loop: true
  waypoints: [[12.0, 5.2], [2.0, 5.2]]
events:
  - {time: 25, kind: kidnap, pose: [16.0, 5.2, 3.1416]}
init:
  mode: pose
  pose: [1.5, 5.2, 0.0]
localizers:
  - name: augmented
  - name: no_recovery
    recovery: {alpha_slow: 0, alpha_fast: 0}
outputs:
  snapshot_times: [24, 26, 30, 40, 55, 75]
