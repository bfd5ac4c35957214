# Position tracking in the office from a known start: a long loop through the
# corridor and two rooms at 0.4 m/s. Localizers: the default (KLD, up to
# 10 000 particles, tracking with a few hundred) and a fixed 2 000 particles.
name: office_tracking
seed: 1
duration: 90
world:
  generator: office
robot:
  start: [1.5, 5.2, 0.0]
controller:
  type: waypoints
  speed: 0.4
  waypoints: [[9.4, 5.2], [9.4, 2.6], [9.4, 5.2], [17.6, 5.2], [17.6, 8.6], [17.6, 5.2], [2.0, 5.2]]
obstacles:
  - {name: visitor, shape: circle, radius: 0.22, waypoints: [[12.0, 9.5], [14.5, 8.0]], speed: 0.5}
init:
  mode: pose
  pose: [1.5, 5.2, 0.0]
  sigma: [0.1, 0.1, 0.05]
localizers:
  - name: kld
  - name: fixed_2000
    min_particles: 2000
    max_particles: 2000
    kld: {enabled: false}
outputs:
  snapshot_times: [0, 30, 60, 90]
