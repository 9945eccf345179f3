add_executable(tino_stereo_calib tino_stereo_calib.cpp)
target_link_libraries(tino_stereo_calib PRIVATE tino_stereo CLI11::CLI11 fmt::fmt)

# The pipeline on image files: disparity PNGs, scores, the aloe comparison (docs/stereo.md).
add_executable(tino-stereo tino_stereo.cpp)
target_link_libraries(tino-stereo PRIVATE tino_stereo CLI11::CLI11 fmt::fmt)
