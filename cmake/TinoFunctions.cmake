# The functions a project uses to build robots from KBs with Tino; installed
# with the package (TinoConfig.cmake includes this file) and included by
# Tino's own build, which uses them exactly as a user would. docs/package.md
# tells how to use them.
#
#   tino_add_activities(<target> KB <file.kb>... [GOALS <goal>...] [TASKS <from:goal>...]
#                       [STRONG | WEAK] [VOCABULARY <manifest.json | target>...] [OPTIONS <tinoc options>...])
#   tino_add_vocabulary(<library> NAME <name>)
#   tino_add_robot(<executable> ACTIVITIES <target>... [LIBRARIES <library>...] [DEFAULT_MAP <file.map>])
include_guard(GLOBAL)

# tino_add_activities: runs tinoc on the KB at build time (again whenever the
# KB or a file it includes changes: tinoc writes a depfile) and makes a static
# library of the generated activities, linked to Tino::activity. A KB error
# fails the build with tinoc's diagnostic, located in the KB. Without GOALS or
# TASKS, the KB's own goals. The target's properties say what it holds:
# TINO_ACTIVITIES_KB (the KB's name, `office`), TINO_ACTIVITIES_HEADER,
# TINO_ACTIVITIES_NAMESPACE and TINO_ACTIVITIES_PLANS (the plans' JSON, with
# every world of every plan).
function(tino_add_activities target)
  cmake_parse_arguments(PARSE_ARGV 1 A "STRONG;WEAK" "" "KB;GOALS;TASKS;VOCABULARY;OPTIONS")
  if(A_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "tino_add_activities(${target}): unknown arguments ${A_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT A_KB)
    message(FATAL_ERROR "tino_add_activities(${target}): KB <file.kb> is required")
  endif()
  if(A_STRONG AND A_WEAK)
    message(FATAL_ERROR "tino_add_activities(${target}): STRONG and WEAK exclude each other")
  endif()
  set(kbs "")
  foreach(kb IN LISTS A_KB)
    get_filename_component(kb "${kb}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND kbs "${kb}")
  endforeach()
  # tinoc names its outputs after the first KB file (codegen/names.hpp:
  # cpp_identifier, which MAKE_C_IDENTIFIER spells the same way).
  list(GET kbs 0 main_kb)
  get_filename_component(kb_name "${main_kb}" NAME_WE)
  string(MAKE_C_IDENTIFIER "${kb_name}" identifier)
  set(dir "${CMAKE_CURRENT_BINARY_DIR}/${target}.tinoc")
  set(header "${dir}/${identifier}_activities.hpp")
  set(source "${dir}/${identifier}_activities.cpp")
  set(plans "${dir}/${kb_name}_plans.json")
  # The KB and its tasks, for replanning on board (docs/replanning.md).
  set(knowledge "${dir}/${identifier}_knowledge.cpp")
  set(depfile "${dir}/${target}.d")

  set(arguments ${kbs} -o "${dir}" --depfile "${depfile}" --emit knowledge)
  foreach(goal IN LISTS A_GOALS)
    list(APPEND arguments --goal "${goal}")
  endforeach()
  foreach(task IN LISTS A_TASKS)
    list(APPEND arguments --task "${task}")
  endforeach()
  if(A_STRONG)
    list(APPEND arguments --strong)
  elseif(A_WEAK)
    list(APPEND arguments --weak)
  endif()
  set(manifest_dependencies "")
  foreach(vocabulary IN LISTS A_VOCABULARY)
    if(TARGET "${vocabulary}")
      get_target_property(manifest "${vocabulary}" TINO_VOCABULARY_MANIFEST)
      if(NOT manifest)
        message(FATAL_ERROR "tino_add_activities(${target}): VOCABULARY ${vocabulary} is a target without a manifest (tino_add_vocabulary makes one)")
      endif()
      list(APPEND manifest_dependencies "${manifest}" "${vocabulary}_manifest")
    else()
      get_filename_component(manifest "${vocabulary}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
      list(APPEND manifest_dependencies "${manifest}")
    endif()
    list(APPEND arguments --vocabulary "${manifest}")
  endforeach()
  list(APPEND arguments ${A_OPTIONS})

  add_custom_command(
    OUTPUT "${header}" "${source}" "${plans}" "${knowledge}"
    COMMAND "$<TARGET_FILE:Tino::tinoc>" ${arguments}
    DEPENDS "$<TARGET_FILE:Tino::tinoc>" ${kbs} ${manifest_dependencies}
    DEPFILE "${depfile}"
    COMMENT "tinoc ${kb_name}: plans and activities for ${target}"
    VERBATIM)
  add_library(${target} STATIC "${source}" "${header}" "${knowledge}")
  target_include_directories(${target} PUBLIC "${dir}")
  target_link_libraries(${target} PUBLIC Tino::activity)
  set_target_properties(${target} PROPERTIES
    TINO_ACTIVITIES_KB "${kb_name}"
    TINO_ACTIVITIES_HEADER "${identifier}_activities.hpp"
    TINO_ACTIVITIES_NAMESPACE "tino::generated::${identifier}"
    TINO_ACTIVITIES_PLANS "${plans}")
endfunction()

# tino_add_vocabulary: marks <library> as one whose code registers behaviors
# with TINO_REGISTER_BEHAVIORS(<name>, ...) (behaviors/register_behaviors.hpp),
# and writes its manifest (<name>.vocabulary.json, the format of Tino's
# standard.vocabulary.json) at build time by running that registration, so
# that the C++ and the manifest tinoc checks bindings against cannot drift.
# VOCABULARY <library> in tino_add_activities passes it on; tino_add_robot
# registers the library's behaviors in the robot.
function(tino_add_vocabulary library)
  cmake_parse_arguments(PARSE_ARGV 1 V "" "NAME" "")
  if(NOT TARGET "${library}" OR NOT V_NAME OR V_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "tino_add_vocabulary(<library> NAME <name>): ${library} must be a library target and NAME an identifier")
  endif()
  string(MAKE_C_IDENTIFIER "${V_NAME}" identifier)
  if(NOT identifier STREQUAL V_NAME)
    message(FATAL_ERROR "tino_add_vocabulary(${library}): NAME `${V_NAME}` is not an identifier")
  endif()
  set(writer_source "${CMAKE_CURRENT_BINARY_DIR}/${library}_manifest_writer.cpp")
  file(CONFIGURE OUTPUT "${writer_source}" CONTENT [[
// Generated by tino_add_vocabulary: writes the manifest of the @V_NAME@ vocabulary.
#include "behaviors/register_behaviors.hpp"

TINO_REGISTER_BEHAVIORS(@V_NAME@, vocabulary);

int main(int argc, char** argv) {
  return tino::behaviors::write_vocabulary_manifest(argc, argv, "@V_NAME@", &tino_register_behaviors_@V_NAME@);
}
]] @ONLY)
  add_executable(${library}_manifest_writer "${writer_source}")
  target_link_libraries(${library}_manifest_writer PRIVATE ${library} Tino::behaviors)
  set(manifest "${CMAKE_CURRENT_BINARY_DIR}/${V_NAME}.vocabulary.json")
  add_custom_command(
    OUTPUT "${manifest}"
    COMMAND ${library}_manifest_writer "${manifest}"
    DEPENDS ${library}_manifest_writer
    COMMENT "Writing the manifest of the ${V_NAME} vocabulary"
    VERBATIM)
  add_custom_target(${library}_manifest ALL DEPENDS "${manifest}")
  set_target_properties(${library} PROPERTIES TINO_VOCABULARY_NAME "${V_NAME}" TINO_VOCABULARY_MANIFEST "${manifest}")
endfunction()

# tino_add_robot: an on-robot program with tino-robot's command line and exit
# codes (docs/runtime.md) whose activities are those of the ACTIVITIES targets
# (`-a NAME`: the first KB's that has it; `-a KB:NAME`: that KB's) and whose
# behaviors are Tino's standard vocabulary plus those the LIBRARIES register.
function(tino_add_robot executable)
  cmake_parse_arguments(PARSE_ARGV 1 R "" "DEFAULT_MAP" "ACTIVITIES;LIBRARIES")
  if(NOT R_ACTIVITIES OR R_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "tino_add_robot(${executable} ACTIVITIES <targets>... [LIBRARIES <libraries>...] [DEFAULT_MAP <file>])")
  endif()
  set(includes "")
  set(kbs "")
  foreach(activities IN LISTS R_ACTIVITIES)
    if(NOT TARGET "${activities}")
      message(FATAL_ERROR "tino_add_robot(${executable}): ACTIVITIES ${activities} is not a target (define it with tino_add_activities first)")
    endif()
    get_target_property(header ${activities} TINO_ACTIVITIES_HEADER)
    get_target_property(namespace ${activities} TINO_ACTIVITIES_NAMESPACE)
    get_target_property(kb ${activities} TINO_ACTIVITIES_KB)
    if(NOT header)
      message(FATAL_ERROR "tino_add_robot(${executable}): ${activities} was not made by tino_add_activities")
    endif()
    string(APPEND includes "#include \"${header}\"\n")
    string(APPEND includes "namespace ${namespace} { const char* knowledge(); }\n")
    string(APPEND kbs "  program.kbs.push_back({\"${kb}\", &${namespace}::activities, &${namespace}::knowledge});\n")
  endforeach()
  set(declarations "")
  set(libraries "")
  foreach(library IN LISTS R_LIBRARIES)
    if(TARGET "${library}")
      get_target_property(name ${library} TINO_VOCABULARY_NAME)
      if(name)
        string(APPEND declarations "TINO_REGISTER_BEHAVIORS(${name}, vocabulary);\n")
        string(APPEND libraries "  program.libraries.push_back({\"${name}\", &tino_register_behaviors_${name}});\n")
      endif()
    endif()
  endforeach()
  set(default_map "")
  if(R_DEFAULT_MAP)
    set(default_map "${R_DEFAULT_MAP}")
  endif()
  set(main "${CMAKE_CURRENT_BINARY_DIR}/${executable}_main.cpp")
  file(CONFIGURE OUTPUT "${main}" CONTENT [[
// Generated by tino_add_robot for @executable@: its KBs' activities and its libraries' behaviors.
#include "behaviors/register_behaviors.hpp"
#include "robot/robot_program.hpp"
@includes@
@declarations@
int main(int argc, char** argv) {
  tino::robot::RobotProgram program{"@executable@", "@default_map@", {}, {}};
@kbs@@libraries@  return tino::robot::run_robot_program(argc, argv, program);
}
]] @ONLY)
  add_executable(${executable} "${main}")
  target_link_libraries(${executable} PRIVATE Tino::robot_program ${R_ACTIVITIES} ${R_LIBRARIES})
endfunction()
