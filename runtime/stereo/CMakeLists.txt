find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d imgcodecs videoio)
find_package(nlohmann_json REQUIRED)
add_library(tino_stereo
  multires.cpp
  fixed_point.cpp
  fusion.cpp
  disparity_score.cpp
  sad_matcher.cpp
  lens.cpp
  hough.cpp
  plumb_line.cpp
  external_calibration.cpp
  head_pose.cpp
  triangulation.cpp
  calibration_file.cpp
  frame_source.cpp
  frame_stream.cpp
  stream_frame_source.cpp
  range_sensor.cpp
  synthetic_scene.cpp
  value_noise.cpp
  sense_door.cpp
  sense_light.cpp
  sense_corridor.cpp
)
target_include_directories(tino_stereo PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime> $<INSTALL_INTERFACE:include/tino>
                                             ${OpenCV_INCLUDE_DIRS})
# calib3d holds cv::StereoBM; videoio the V4L2 frame source.
target_link_libraries(tino_stereo PUBLIC opencv_core opencv_imgproc opencv_calib3d opencv_imgcodecs opencv_videoio
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json)

add_subdirectory(tools)
