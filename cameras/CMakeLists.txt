# Fixed cameras: camera model, OSMesa renderer, marker detector (DESIGN.md).
# Depends on world only. libOSMesa is loaded at run time (src/osmesa_api.h),
# never linked, and neither is libGL / OpenGL::GL (DEPENDENCIES.md).
add_library(cameras
  src/camera_model.cpp
  src/camera_config.cpp
  src/visibility.cpp
  src/scene.cpp
  src/scene_mesh.cpp
  src/scene_renderer.cpp
  src/osmesa_api.cpp
  src/marker_detector.cpp
  src/training.cpp
  src/relative_model.cpp
  src/analytic_detector.cpp
  src/floor_detection.cpp
  src/calibration.cpp
  src/calibration_tsai.cpp
  src/calibration_opencv.cpp
  src/calibration_refine.cpp
  src/detection_model.cpp
  src/calibration_file.cpp
  src/pair_collector.cpp
  src/camera_pipeline.cpp
  src/calibration_collection.cpp
  src/calibration_collector.cpp
  src/online_calibration.cpp
)
target_include_directories(cameras PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cameras
  PUBLIC world Eigen3::Eigen opencv_core opencv_imgproc opencv_ml
  PRIVATE opencv_calib3d Ceres::ceres ${CMAKE_DL_LIBS})
# libOSMesa is loaded when the first renderer is made, not linked
# (src/osmesa_api.h): its headers only, and where to find it at run time.
list(GET OSMESA_LINK_LIBRARIES 0 dsmcl_osmesa_link)
get_filename_component(dsmcl_osmesa_file "${dsmcl_osmesa_link}" REALPATH)
get_filename_component(dsmcl_osmesa_name "${dsmcl_osmesa_file}" NAME)
string(REGEX REPLACE "^(.*\\.so\\.[0-9]+).*$" "\\1" dsmcl_osmesa_soname "${dsmcl_osmesa_name}")
target_include_directories(cameras PRIVATE ${OSMESA_INCLUDE_DIRS})
target_compile_definitions(cameras PRIVATE DSMCL_OSMESA_SONAME="${dsmcl_osmesa_soname}"
                                           DSMCL_OSMESA_LIBRARY="${dsmcl_osmesa_file}")
