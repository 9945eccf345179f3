find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d imgcodecs)

tino_add_test(test_stereo_multires
  SOURCES test_main.cpp test_multires_aloe.cpp test_pipeline_units.cpp test_sad_matcher.cpp test_fusion.cpp
  LIBS tino_stereo fmt::fmt
  LABELS stereo)

tino_add_test(test_stereo_calibration
  SOURCES test_main.cpp test_plumb_line.cpp
  LIBS tino_stereo fmt::fmt opencv_calib3d
  LABELS stereo)

tino_add_test(test_stereo_synthetic
  SOURCES test_main.cpp test_synthetic.cpp test_corridor_offset.cpp
  LIBS tino_stereo fmt::fmt
  LABELS stereo)

tino_add_fuzzer(fuzz_stereo_calibration
  SOURCES fuzz_stereo_calibration.cpp
  LIBS tino_stereo)

tino_add_test(test_tino_stereo
  SOURCES test_main.cpp test_tino_stereo.cpp
  LIBS tino_stereo fmt::fmt
  LABELS stereo)
add_dependencies(test_tino_stereo tino-stereo)
target_compile_definitions(test_tino_stereo PRIVATE TINO_STEREO_PATH="$<TARGET_FILE:tino-stereo>")
