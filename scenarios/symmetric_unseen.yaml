# Question: can a camera that never sees the robot still localize it? In a
# world identical under a half turn the robot drives through the east half
# only; a wall camera watches the west half, where the robot's mirror image
# would be. Positive detections never come, so laser+cameras is no better
# than laser; only the negative update (the camera processed a frame and the
# robot was not in it: the paper's future work) tells the halves apart.
name: symmetric_unseen
seed: 1
duration: 40
world:
  generator: symmetric_corridor
robot:
  start: [8.0, 0.0, 3.14159265]
controller:
  type: waypoints
  speed: 0.3
  waypoints: [[3.0, 0.0]]
cameras:
  - id: west
    position: [-6.5, -0.9, 2.4]     # on the corridor's south wall, watching where the mirror image drives
    look_at: [-6.5, 0.6, 0.0]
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
  snapshot_times: [0, 5, 20, 40]
