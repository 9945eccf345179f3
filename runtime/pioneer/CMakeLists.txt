# The Pioneer robot-server protocol: tino_pioneer_protocol is the wire code
# both sides share (framing, commands, SIPs, unit tables, stream glue);
# tino_pioneer is the client link the runtime uses.
add_library(tino_pioneer_protocol packet.cpp command.cpp sip.cpp robot_params.cpp rate_limited_log.cpp
  gripper.cpp simulator_packets.cpp)
target_include_directories(tino_pioneer_protocol PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime> $<INSTALL_INTERFACE:include/tino>)
target_link_libraries(tino_pioneer_protocol PUBLIC fmt::fmt Boost::headers Threads::Threads)

add_library(tino_pioneer endpoint.cpp robot_state.cpp transport.cpp keepalive.cpp session.cpp published_state.cpp link.cpp)
target_include_directories(tino_pioneer PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime> $<INSTALL_INTERFACE:include/tino>)
target_link_libraries(tino_pioneer PUBLIC tino_pioneer_protocol)

# libFuzzer (clang, -DTINO_FUZZ=ON): the client side's decoding of a robot line.
tino_add_fuzzer(fuzz_pioneer_client_decoder SOURCES fuzz_client_decoder.cpp LIBS tino_pioneer)
