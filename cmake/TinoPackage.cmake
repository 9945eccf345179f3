# Tino as a CMake package: the Tino:: targets (aliases here, so that Tino's
# own build names them as a user's does), the install rules, and
# TinoConfig.cmake for both an install prefix and this build tree.
include_guard(GLOBAL)
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)

# Library target -> its name under Tino::. The runtime a robot program needs;
# the compiler's libraries stay inside (tinoc is the compiler's interface).
set(tino_exported_libraries
  tino_geometry geometry
  tino_program program
  tino_activity activity
  tino_executor executor
  tino_map map
  tino_pioneer_protocol pioneer_protocol
  tino_pioneer pioneer
  tino_behaviors behaviors
  tino_stereo stereo
  tino_stereo_behaviors stereo_behaviors
  tino_localisation localisation
  tino_robot_runtime robot_runtime
  tino_knowledge knowledge
  tino_replan replan
  tino_robot_program robot_program)
set(tino_exported_programs tinoc tino-sim tino-drive tino-robot)

set(tino_export_targets "")
while(tino_exported_libraries)
  list(POP_FRONT tino_exported_libraries target name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  add_library(Tino::${name} ALIAS ${target})
  list(APPEND tino_export_targets ${target})
endwhile()
foreach(program IN LISTS tino_exported_programs)
  add_executable(Tino::${program} ALIAS ${program})
endforeach()

install(TARGETS ${tino_export_targets} ${tino_exported_programs} EXPORT TinoTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The headers keep their part folders (`#include "activity/activity.hpp"`).
foreach(part geometry program activity executor map pioneer behaviors stereo localisation robot knowledge)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/${part} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tino
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
# Not onboard_planner.hpp: it is the compiler's side, whose headers stay inside.
install(FILES ${PROJECT_SOURCE_DIR}/runtime/replan/replanner.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tino/replan)
set(tino_share_dir ${CMAKE_INSTALL_DATADIR}/tino)
install(FILES ${PROJECT_SOURCE_DIR}/runtime/behaviors/standard.vocabulary.json ${PROJECT_SOURCE_DIR}/kb/office.map
        DESTINATION ${tino_share_dir})

set(tino_config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/Tino)
install(EXPORT TinoTargets NAMESPACE Tino:: DESTINATION ${tino_config_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/TinoConfigVersion.cmake COMPATIBILITY SameMinorVersion)

# Installed: paths relative to the config file's place in the prefix.
set(TINO_CONFIG_TARGETS "\${CMAKE_CURRENT_LIST_DIR}/TinoTargets.cmake")
set(TINO_CONFIG_FUNCTIONS "\${CMAKE_CURRENT_LIST_DIR}/TinoFunctions.cmake")
set(TINO_CONFIG_SHARE "\${PACKAGE_PREFIX_DIR}/${tino_share_dir}")
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/TinoConfig.cmake.in
  ${PROJECT_BINARY_DIR}/install-config/TinoConfig.cmake INSTALL_DESTINATION ${tino_config_dir})
install(FILES ${PROJECT_BINARY_DIR}/install-config/TinoConfig.cmake ${PROJECT_BINARY_DIR}/TinoConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/TinoFunctions.cmake
        DESTINATION ${tino_config_dir})

# This build tree: find_package(Tino) with Tino_DIR=<build> uses the targets
# where they were built and the files where they are in the sources.
export(EXPORT TinoTargets NAMESPACE Tino:: FILE ${PROJECT_BINARY_DIR}/TinoTargets.cmake)
set(TINO_CONFIG_TARGETS "${PROJECT_BINARY_DIR}/TinoTargets.cmake")
set(TINO_CONFIG_FUNCTIONS "${PROJECT_SOURCE_DIR}/cmake/TinoFunctions.cmake")
set(TINO_CONFIG_SHARE "${PROJECT_SOURCE_DIR}/runtime/behaviors")
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/TinoConfig.cmake.in
  ${PROJECT_BINARY_DIR}/TinoConfig.cmake INSTALL_DESTINATION ${PROJECT_BINARY_DIR} INSTALL_PREFIX ${PROJECT_BINARY_DIR})
