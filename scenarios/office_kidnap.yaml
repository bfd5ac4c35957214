# Kidnapping in the office: how long does the filter take to notice that the
# robot was carried away, and do cameras shorten it? The robot is tracked
# from a known start, then at t = 25 s it is carried 7 m down the corridor
# and turned round, without its odometry knowing. It lands in the view of
# the east one of office_cameras.yaml's two wall cameras, and then drives
# west past the west one. Augmented MCL (w_slow / w_fast) injects uniform samples
# when the laser's likelihood drops (`laser`; `no_recovery` has it switched
# off); the camera localizers also reset from a detection their belief cannot
# explain (sensor resetting: particles drawn where the camera saw the robot).
# tests/scenarios/camera_fusion_test.cpp reports recovery times over 20 seeds.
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
cameras:
  - id: west
    position: [4.0, 4.3, 2.4]     # on the south wall (face at y 4.25), between doors
    look_at: [4.0, 5.8, 0.0]
    width: 480
    height: 360
    hfov_deg: 90
    k1: -0.05
    rate: 10
    image_noise: 2
  - id: east
    position: [14.5, 4.3, 2.4]
    look_at: [14.5, 5.8, 0.0]
    width: 480
    height: 360
    hfov_deg: 90
    rate: 10
    image_noise: 2
events:
  - {time: 25, kind: kidnap, pose: [16.0, 5.2, 3.1416]}
init:
  mode: pose
  pose: [1.5, 5.2, 0.0]
localizers:
  - name: laser
  - name: no_recovery
    recovery: {alpha_slow: 0, alpha_fast: 0}
  - name: laser+cameras
    camera_detections: {use: positive}
  - name: laser+cameras+negative
    camera_detections: {use: positive+negative}
outputs:
  snapshot_times: [24, 26, 28, 30, 40, 55, 75]
