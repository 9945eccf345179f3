# Checks over generated/: for every generated/<kb>/ folder present at configure
# time, compile its activities with -Wall -Wextra -Werror and run each of them
# in every world of <kb>_plans.json with the scripted executor (see
# generated_check.cpp). The same check runs on fixtures emitted at build time
# from the thesis's plans built by hand, so that it is exercised before tinoc
# writes generated/.
find_package(nlohmann_json 3.10 REQUIRED)

# tino_add_generated_check(<test name> <label> <folder> <activities .cpp> <plans .json> <namespace>)
function(tino_add_generated_check name label folder source json namespace)
  get_filename_component(header ${source} NAME_WE)
  tino_add_test(${name}
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/generated_check.cpp ${source}
    LIBS tino_activity nlohmann_json::nlohmann_json fmt::fmt
    LABELS generated)
  target_include_directories(${name} PRIVATE ${folder})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Werror)
  target_compile_definitions(${name} PRIVATE
    TINO_GENERATED_HEADER="${header}.hpp"
    TINO_GENERATED_NAMESPACE=${namespace}
    TINO_GENERATED_JSON="${json}"
    TINO_GENERATED_NAME="${label}")
endfunction()

# A folder of tinoc's output: one <kb>_activities.{hpp,cpp} and one <kb>_plans.json
# (<kb> as tinoc spells it in file names).
file(GLOB generated_folders LIST_DIRECTORIES true CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/generated/*)
list(SORT generated_folders)
foreach(folder IN LISTS generated_folders)
  if(NOT IS_DIRECTORY ${folder})
    continue()
  endif()
  get_filename_component(kb ${folder} NAME)
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*_activities.cpp)
  file(GLOB plans CONFIGURE_DEPENDS ${folder}/*_plans.json)
  list(LENGTH sources source_count)
  list(LENGTH plans plan_count)
  if(NOT source_count EQUAL 1 OR NOT plan_count EQUAL 1)
    message(WARNING "generated/${kb}/ should hold one *_activities.cpp and one *_plans.json: not checked")
    continue()
  endif()
  # tinoc names the files after the KB's identifier and the namespace after
  # it too (tino::generated::<identifier>, codegen/names.hpp).
  get_filename_component(source_name ${sources} NAME)
  string(REGEX REPLACE "_activities\\.cpp$" "" identifier "${source_name}")
  set(namespace tino::generated::${identifier})
  string(MAKE_C_IDENTIFIER "tino_generated_${kb}_check" check_name)
  tino_add_generated_check(${check_name} generated/${kb} ${folder} ${sources} ${plans} ${namespace})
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
  tino_add_generated_check(tino_generated_fixture_${kb}_check "fixture ${kb}" ${folder} ${folder}/${kb}_activities.cpp
                           ${folder}/${kb}_plans.json tino::generated::${kb})
endforeach()
