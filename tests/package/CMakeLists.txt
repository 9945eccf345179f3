# Tino as a user gets it: install this build into a temporary prefix, build
# examples/lab (a project outside this tree) against it with find_package,
# and run its robot on tino-sim in every door world of its plan (label package).
find_package(nlohmann_json 3.10 REQUIRED)
tino_add_test(tino_package_tests
  SOURCES main.cpp test_package.cpp test_depfile.cpp
  LIBS tino_sim_core nlohmann_json::nlohmann_json fmt::fmt
  LABELS package mission)
# `cmake --install` needs every installed target built.
add_dependencies(tino_package_tests tinoc tino-sim tino-drive tino-robot tino-stereo tino_stereo_calib)
# The example is built the way this tree was: same compiler and launcher, and
# the sanitizers when this tree has them (its libraries need their runtime).
set(package_flags "")
if(TINO_SANITIZE)
  set(package_flags "-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer")
endif()
target_compile_definitions(tino_package_tests PRIVATE
  TINO_PACKAGE_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  TINO_PACKAGE_CXX_LAUNCHER="${CMAKE_CXX_COMPILER_LAUNCHER}"
  TINO_PACKAGE_CXX_FLAGS="${package_flags}"
  TINO_PACKAGE_GENERATOR="${CMAKE_GENERATOR}"
  TINO_PACKAGE_CMAKE="${CMAKE_COMMAND}")
# Configuring and building the example takes most of a minute on two cores.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/package_timeouts.cmake
  "if(DEFINED tino_package_tests_TESTS)\n  set_tests_properties(\${tino_package_tests_TESTS} PROPERTIES TIMEOUT 900)\nendif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/package_timeouts.cmake)
