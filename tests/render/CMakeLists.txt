# Renderer tests: log reading, frame timing, cameras, frames rendered headless with OSMesa
# (pixels checked where the camera projection puts them), video and error handling.
add_executable(render_tests
  test_assets.cpp
  test_background_priority.cpp
  test_camera.cpp
  test_compare_cli.cpp
  test_edge_smoothing.cpp
  test_flight_log.cpp
  test_frame.cpp
  test_frame_times.cpp
  test_levels_of_detail.cpp
  test_ghost.cpp
  test_tracking_camera_frames.cpp
  test_tracking_cameras.cpp
  test_overlay_parts.cpp
  test_render_limits.cpp
  test_render_outputs.cpp
  test_video.cpp
  test_windsock.cpp
  test_ycbcr.cpp
  synthetic_log.cpp  # the fixture: a nominal-looking approach made without the simulator
)
target_link_libraries(render_tests PRIVATE vtolsim::render GTest::gtest_main fmt::fmt)
target_compile_options(render_tests PRIVATE ${VTOL_WARNINGS} ${VTOL_TEST_PROGRAM_OPTIONS})
target_include_directories(render_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")  # process_helpers.h
target_compile_definitions(render_tests PRIVATE
  VTOLSIM_EXE="$<TARGET_FILE:vtolsim>"
  MAKE_ASSETS_EXE="$<TARGET_FILE:make_assets>"
  VTOL_ASSET_DIR_FOR_TESTS="${CMAKE_SOURCE_DIR}/assets")
add_dependencies(render_tests vtolsim make_assets)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)
