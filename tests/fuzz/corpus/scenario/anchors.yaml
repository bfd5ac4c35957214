name: anchors
seed: 3
duration: 2
world: {generator: symmetric_corridor, params: {length: 12}}
robot: {start: [1.5, 1.0, 0.0]}
controller: {type: waypoints, speed: 0.3, waypoints: [[4, 1.0]]}
base: &base {laser_model: likelihood_field, max_particles: 500}
localizers:
  - {<<: *base, name: a}
  - name: b
    laser_model: beam
