tino_add_test(test_frontend
  SOURCES
    test_main.cpp
    test_constructs.cpp
    test_spellings.cpp
    test_syntax_errors.cpp
    test_families.cpp
    test_includes.cpp
    test_two_doors.cpp
    test_snippets.cpp
    test_name_views.cpp
  LIBS tino_frontend
  LABELS frontend)
