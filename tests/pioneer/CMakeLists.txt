tino_add_test(tino_pioneer_codec_tests SOURCES test_codec.cpp test_script.cpp test_keepalive.cpp LIBS tino_pioneer tino_drive_script LABELS pioneer)
tino_add_test(tino_pioneer_link_tests SOURCES test_link.cpp test_aria_params.cpp test_sim_clients.cpp ${PROJECT_SOURCE_DIR}/tests/support/fault_proxy.cpp LIBS tino_pioneer tino_sim_core LABELS pioneer)

