tino_add_test(tino_geometry_tests SOURCES test_geometry.cpp LIBS tino_geometry LABELS geometry)
