# Online self-calibration (the paper's 3.2.2-3.2.3 while the robot works):
# can cameras that start unknown be calibrated from the robot's own estimate
# as it passes, and then help? The office with office_cameras.yaml's two wall
# cameras, both `calibration: online`. The robot knows where it starts and
# patrols the corridor at 0.3 m/s, weaving through each camera's view. Every
# marker a camera finds is paired with laser+cameras' own estimate while that
# is confident (position spread under 0.1 m), one pair per 0.2 m; at 200
# pairs the camera is calibrated (Tsai, the learned detection model, an event
# `calibrated` in events.csv, the run folder's calibration.yaml) and only from
# then on do its detections weigh the camera localizers.
name: office_online
seed: 1
duration: 600
world:
  generator: office          # 20 m x 12 m, corridor at y 4.2..6.2
robot:
  start: [1.5, 5.2, 0.0]
controller:
  type: waypoints
  speed: 0.3
  loop: true
  waypoints: [[2, 4.9], [2.6, 5.55], [3.2, 4.9], [3.8, 5.55], [4.4, 4.9], [5, 5.55], [5.6, 4.9], [6.2, 5.55], [8, 5.2], [10, 5.2], [12.2, 4.9], [12.8, 5.55], [13.4, 4.9], [14, 5.55], [14.6, 4.9], [15.2, 5.55], [15.8, 4.9], [16.4, 5.55], [16.1, 5.55], [15.5, 4.9], [14.9, 5.55], [14.3, 4.9], [13.7, 5.55], [13.1, 4.9], [12.5, 5.55], [11.9, 4.9], [10, 5.2], [8, 5.2], [6.5, 5.55], [5.9, 4.9], [5.3, 5.55], [4.7, 4.9], [4.1, 5.55], [3.5, 4.9], [2.9, 5.55], [2.3, 4.9]]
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
    calibration: online
  - id: east
    position: [14.5, 4.3, 2.4]
    look_at: [14.5, 5.8, 0.0]
    width: 480
    height: 360
    hfov_deg: 90
    rate: 10
    image_noise: 2
    calibration: online
init:
  mode: pose
  pose: [1.5, 5.2, 0.0]
localizers:
  - name: laser
  - name: laser+cameras
    camera_detections: {use: positive}
  - name: laser+cameras+negative
    camera_detections: {use: positive+negative}
outputs:
  snapshot_times: [60, 300, 600]
