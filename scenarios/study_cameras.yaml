# Question: how many cameras does a robot need to localize itself quickly in
# the paper's office, and which cameras: wall-mounted oblique or on the
# ceiling looking down, narrow or wide lenses, clustered or spread out? (The
# reviewer: "two cameras are not enough"; PAPER.md.) The world is
# paper_office's: 14 identical offices on each side of a 56 m corridor, where
# laser and odometry alone settle only near the ends. The robot does not know
# where it starts (global init); it starts somewhere along the corridor
# (robot.start, varied by the study) and drives east into the lobby at
# 0.3 m/s. `camera_layout` picks the cameras (camera_layouts below), so each
# question is one sweep over this file:
#   dsmcl sweep scenarios/study_cameras.yaml --seeds 1-4 --vary camera_layout=0,1,2,4,8 \
#     --vary 'robot.start=[10,5,0],[18,5,0],[26,5,0],[34,5,0],[42,5,0]' --out DIR
#   dsmcl plot DIR --by camera_layout --out count.png
# (tools/results.sh runs both questions and writes docs/results.md.) The
# cameras are analytic (the true marker centre projected, with pixel noise):
# a study of where cameras are needs many runs and no pixels, and analytic
# cameras report nothing without the robot, so there is no negative-detection
# localizer here (paper_office.yaml has one, with rendered cameras).
name: study_cameras
seed: 1
duration: 180
world:
  file: worlds/paper_office.yaml
robot:
  start: [18.0, 5.0, 0.0]
controller:
  type: waypoints
  speed: 0.3
  waypoints: [[56.5, 5.0], [60.0, 5.0], [60.0, 8.0]]
obstacles:
  - {name: visitor, shape: circle, radius: 0.22, waypoints: [[58.0, 1.0], [64.0, 1.5], [63.0, 9.5]], speed: 0.5}
  - {name: receptionist, shape: circle, radius: 0.25, waypoints: [[58.5, 9.6], [61.5, 9.6]], speed: 0.3}
# Every camera: 480 x 360 at 10 Hz, analytic, 0.5 px of noise on the marker
# centre. Wall cameras hang on the corridor's south wall at 2.4 m and look
# across it; n cameras of one count are spread evenly, at 56 / n (i + 1/2) m.
cameras:
  - {id: n1_0, position: [28.0, 4.1, 2.4], look_at: [28.0, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: n2_0, position: [14.0, 4.1, 2.4], look_at: [14.0, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: n2_1, position: [42.0, 4.1, 2.4], look_at: [42.0, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: n4_0, position: [7.0, 4.1, 2.4], look_at: [7.0, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: n4_1, position: [21.0, 4.1, 2.4], look_at: [21.0, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: n4_2, position: [35.0, 4.1, 2.4], look_at: [35.0, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: n4_3, position: [49.0, 4.1, 2.4], look_at: [49.0, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: n8_0, position: [3.5, 4.1, 2.4], look_at: [3.5, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: n8_1, position: [10.5, 4.1, 2.4], look_at: [10.5, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: n8_2, position: [17.5, 4.1, 2.4], look_at: [17.5, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: n8_3, position: [24.5, 4.1, 2.4], look_at: [24.5, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: n8_4, position: [31.5, 4.1, 2.4], look_at: [31.5, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: n8_5, position: [38.5, 4.1, 2.4], look_at: [38.5, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: n8_6, position: [45.5, 4.1, 2.4], look_at: [45.5, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: n8_7, position: [52.5, 4.1, 2.4], look_at: [52.5, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: narrow_0, position: [14.0, 4.1, 2.4], look_at: [14.0, 5.6, 0.0], hfov_deg: 50, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: narrow_1, position: [42.0, 4.1, 2.4], look_at: [42.0, 5.6, 0.0], hfov_deg: 50, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: wide_0, position: [14.0, 4.1, 2.4], look_at: [14.0, 5.6, 0.0], hfov_deg: 120, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: wide_1, position: [42.0, 4.1, 2.4], look_at: [42.0, 5.6, 0.0], hfov_deg: 120, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: cluster_0, position: [24.5, 4.1, 2.4], look_at: [24.5, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: cluster_1, position: [27.0, 4.1, 2.4], look_at: [27.0, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: cluster_2, position: [29.5, 4.1, 2.4], look_at: [29.5, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: cluster_3, position: [32.0, 4.1, 2.4], look_at: [32.0, 5.6, 0.0], hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  # On the ceiling (2.45 m), looking straight down.
  - {id: ceiling_0, position: [14.0, 5.0, 2.45], yaw_deg: 0, pitch_deg: 90, hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
  - {id: ceiling_1, position: [42.0, 5.0, 2.45], yaw_deg: 0, pitch_deg: 90, hfov_deg: 90, width: 480, height: 360, rate: 10, detector: analytic, pixel_noise: 0.5}
camera_layouts:
  # How many: n wall cameras spread evenly (camera_layout=0,1,2,4,8).
  "0": []
  "1": [n1_0]
  "2": [n2_0, n2_1]
  "4": [n4_0, n4_1, n4_2, n4_3]
  "8": [n8_0, n8_1, n8_2, n8_3, n8_4, n8_5, n8_6, n8_7]
  # Which: two cameras at the same places (14 m, 42 m) against layout "2" (90 degree lenses on the wall) ...
  ceiling: [ceiling_0, ceiling_1]
  narrow: [narrow_0, narrow_1]     # 50 degree lenses
  wide: [wide_0, wide_1]           # 120 degree lenses
  # ... and four cameras 2.5 m apart in the middle against layout "4" (spread).
  clustered: [cluster_0, cluster_1, cluster_2, cluster_3]
camera_layout: "2"
init:
  mode: global
localizers:
  - name: laser
  - name: laser+cameras
    camera_detections: {use: positive}
outputs:
  snapshot_times: [60]
