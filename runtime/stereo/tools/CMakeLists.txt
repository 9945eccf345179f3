add_executable(tino_stereo_calib tino_stereo_calib.cpp)
target_link_libraries(tino_stereo_calib PRIVATE tino_stereo CLI11::CLI11 fmt::fmt)

# The pipeline on image files: disparity PNGs, scores, the aloe comparison (docs/stereo.md).
add_executable(tino-stereo tino_stereo.cpp)
target_link_libraries(tino-stereo PRIVATE tino_stereo CLI11::CLI11 fmt::fmt)

# Installed beside tinoc, tino-sim, tino-drive and tino-robot (cmake/TinoPackage.cmake
# exports those as Tino:: programs for a user's build; these two are run by hand).
include(GNUInstallDirs)
install(TARGETS tino-stereo tino_stereo_calib RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
