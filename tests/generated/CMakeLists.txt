# Checks over generated/: for every generated/<kb>/ folder present at configure
# time, compile its activities with -Wall -Wextra -Werror and run each of them
# in every world of <kb>_plans.json with the scripted executor (see
# generated_check.cpp). The same check runs on fixtures emitted at build time
# from the thesis's plans built by hand, so that it is exercised before tinoc
# writes generated/.
find_package(nlohmann_json 3.10 REQUIRED)

# tino_add_generated_check(<test name> <kb> <folder> [DEPENDS <targets or files>])
function(tino_add_generated_check name kb folder)
  cmake_parse_arguments(G "" "" "DEPENDS" ${ARGN})
  tino_add_test(${name}
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/generated_check.cpp
            ${folder}/${kb}_activities.cpp
    LIBS tino_activity nlohmann_json::nlohmann_json fmt::fmt
    LABELS generated)
  target_include_directories(${name} PRIVATE ${folder})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Werror)
  string(MAKE_C_IDENTIFIER "${kb}" kb_id)
  target_compile_definitions(${name} PRIVATE
    TINO_GENERATED_HEADER="${kb}_activities.hpp"
    TINO_GENERATED_NAMESPACE=tino::generated::${kb_id}
    TINO_GENERATED_JSON="${folder}/${kb}_plans.json")
  if(G_DEPENDS)
    add_dependencies(${name} ${G_DEPENDS})
  endif()
endfunction()

file(GLOB generated_folders LIST_DIRECTORIES true CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/generated/*)
list(SORT generated_folders)
foreach(folder IN LISTS generated_folders)
  get_filename_component(kb ${folder} NAME)
  if(IS_DIRECTORY ${folder} AND EXISTS ${folder}/${kb}_activities.cpp AND EXISTS ${folder}/${kb}_plans.json)
    string(MAKE_C_IDENTIFIER "tino_generated_${kb}_check" check_name)
    tino_add_generated_check(${check_name} ${kb} ${folder})
  elseif(IS_DIRECTORY ${folder})
    message(WARNING "generated/${kb}/ lacks ${kb}_activities.cpp or ${kb}_plans.json: not checked")
  endif()
endforeach()

# Fixtures: the same check on emitter output for the thesis's plans.
add_executable(tino_emit_thesis_fixture emit_thesis_fixture.cpp)
target_link_libraries(tino_emit_thesis_fixture PRIVATE tino_codegen tino_thesis_plans)
set(fixture_root ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
foreach(kb office surveillance)
  set(folder ${fixture_root}/${kb})
  add_custom_command(
    OUTPUT ${folder}/${kb}_activities.hpp ${folder}/${kb}_activities.cpp ${folder}/${kb}_plans.json
    COMMAND tino_emit_thesis_fixture ${fixture_root} ${kb}
    DEPENDS tino_emit_thesis_fixture
    COMMENT "Emitting the thesis fixture ${kb}")
  tino_add_generated_check(tino_generated_fixture_${kb}_check ${kb} ${folder})
endforeach()
