tino_add_test(tino_pioneer_codec_tests SOURCES test_codec.cpp test_script.cpp LIBS tino_pioneer tino_drive_script LABELS pioneer)
tino_add_test(tino_pioneer_link_tests SOURCES test_link.cpp fault_proxy.cpp LIBS tino_pioneer tino_sim_core LABELS pioneer)

# libFuzzer targets (clang, -DTINO_FUZZ=ON): the decoders of both sides.
tino_add_fuzzer(fuzz_pioneer_client_decoder SOURCES fuzz_client_decoder.cpp LIBS tino_pioneer_protocol tino_pioneer)
tino_add_fuzzer(fuzz_pioneer_server_decoder SOURCES fuzz_server_decoder.cpp LIBS tino_sim_core)
