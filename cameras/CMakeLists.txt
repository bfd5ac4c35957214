# Fixed cameras: camera model, OSMesa renderer, marker detector (DESIGN.md).
# Depends on world only. Never link libGL / OpenGL::GL here: libOSMesa
# exports the GL API itself (DEPENDENCIES.md).
add_library(cameras
  src/camera_model.cpp
  src/visibility.cpp
  src/scene.cpp
  src/scene_mesh.cpp
  src/scene_renderer.cpp
  src/marker_detector.cpp
  src/training.cpp
  src/analytic_detector.cpp
  src/floor_detection.cpp
  src/calibration.cpp
  src/calibration_tsai.cpp
  src/calibration_opencv.cpp
  src/detection_model.cpp
  src/calibration_file.cpp
  src/pair_collector.cpp
)
target_include_directories(cameras PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cameras
  PUBLIC world Eigen3::Eigen opencv_core opencv_imgproc opencv_ml
  PRIVATE opencv_calib3d PkgConfig::OSMESA)
