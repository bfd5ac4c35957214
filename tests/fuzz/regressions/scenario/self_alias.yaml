x: &self [1, *self]
# Global localization in the (asymmetric) office, laser only: the robot does
# not know where it starts and drives along the corridor at 0.3 m/s into a
# room and out again, while two people walk about. Two localizers side by
# side on the identical stream: the likelihood field and the beam model.
name: office_global
seed: 1
duration: 60
world:
  generator: office          # 20 m x 12 m, corridor at y 4.2..6.2
robot:
  start: [1.5, 5.4, 0.0]
controller:
  type: waypoints
  speed: 0.3
  waypoints: [[6.8, 5.4], [6.8, 8.2], [6.8, 5.4], [13.0, 5.4], [13.0, 5.0]]
obstacles:
  - {name: visitor, shape: circle, radius: 0.22, waypoints: [[15.0, 5.6], [19.2, 5.6]], speed: 0.5}
  - {name: clerk, shape: box, size: [0.5, 0.3], waypoints: [[10.0, 2.0], [11.3, 3.4]], speed: 0.4}
init:
  mode: global
localizers:
  - name: likelihood_field
    laser_model: likelihood_field
  - name: beam
    laser_model: beam
outputs:
  snapshot_times: [0, 2, 5, 10, 20, 40, 60]
