# The office with two fixed wall cameras (issue 5): each hangs on the
# corridor's south wall 2.4 m up, looking down across the corridor; their
# views do not overlap. The robot does not know where it starts (global
# init) and drives east along the corridor at 0.3 m/s, through the west
# camera's view, then through the east camera's. The west camera is switched
# off for 5 s while the robot is in its view (greyed in the snapshots, no
# detections). Detections are recorded in events.csv and drawn in the
# snapshots; these two laser localizers do not weigh them (a localizer with
# `camera_detections` would: paper_office.yaml), so they behave as in
# office_global. `dsmcl calibrate` calibrates these cameras.
name: office_cameras
seed: 1
duration: 50
world:
  generator: office          # 20 m x 12 m, corridor at y 4.2..6.2
robot:
  start: [1.5, 5.4, 0.0]
controller:
  type: waypoints
  speed: 0.3
  waypoints: [[15.0, 5.4], [15.0, 5.0]]
obstacles:
  - {name: visitor, shape: circle, radius: 0.22, waypoints: [[17.0, 5.6], [19.2, 5.6]], speed: 0.5}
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
  - {time: 10, kind: camera_off, camera: west}
  - {time: 15, kind: camera_on, camera: west}
init:
  mode: global
localizers:
  - name: likelihood_field
    laser_model: likelihood_field
  - name: beam
    laser_model: beam
outputs:
  snapshot_times: [0, 5, 12, 20, 35, 42, 50]
