name: room
floor_color: [185, 185, 175]
walls:
  - {from: [0, 0], to: [4, 0], thickness: 0.2, height: 3}
  - {from: [4, 0], to: [4, 3]}
boxes:
  - {center: [2, 1.5], size: [0.5, 0.4], yaw: 0.3}
polygons:
  - {vertices: [[1, 1], [1.5, 1], [1.2, 1.6]]}
