add_executable(tino_stereo_calib tino_stereo_calib.cpp)
target_link_libraries(tino_stereo_calib PRIVATE tino_stereo CLI11::CLI11 fmt::fmt)
