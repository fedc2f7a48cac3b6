# `cac render`: a smoke test that renders a few frames of a short trajectory, and bad input
# that must exit 2 with one stderr line naming the flag or file.
if(NOT CAC_WITH_RENDER)
  return()  # no renderer, no `cac render` subcommand
endif()
set(CAC_RENDER_TRAJ ${CMAKE_CURRENT_SOURCE_DIR}/data/render_traj.csv)
set(CAC_RENDER_OUT ${CMAKE_CURRENT_BINARY_DIR}/render_smoke)

add_test(NAME cli.render.smoke
         COMMAND bash -c "rm -rf \"$2\" && \"$0\" render --trajectory \"$1\" --out \"$2\" --fps 25 --width 160 --height 120 --quiet && test -s \"$2/frame_00000.png\" && test -s \"$2/frame_00005.png\" && ! test -e \"$2/frame_00006.png\" && test $(wc -l < \"$2/episode.csv\") -eq 7 && head -1 \"$2/episode.csv\" | grep -qx 't,x,x_dot,theta,theta_dot,action'"
                 ${CAC_BIN} ${CAC_RENDER_TRAJ} ${CAC_RENDER_OUT})
add_test(NAME cli.render.help COMMAND ${CAC_BIN} render --overwrite --help)

set(CAC_RENDER_BAD_OUT ${CMAKE_CURRENT_BINARY_DIR}/render_bad)
set(CAC_RENDER_ARGS render --trajectory ${CAC_RENDER_TRAJ} --out ${CAC_RENDER_BAD_OUT} --quiet)
add_test(NAME cli.render.width_zero COMMAND bash ${CAC_EXPECT} 2 "--width" -- ${CAC_BIN} ${CAC_RENDER_ARGS} --width 0)
add_test(NAME cli.render.height_negative COMMAND bash ${CAC_EXPECT} 2 "--height" -- ${CAC_BIN} ${CAC_RENDER_ARGS} --height -4)
add_test(NAME cli.render.width_odd_video COMMAND bash ${CAC_EXPECT} 2 "--width.*even" -- ${CAC_BIN} ${CAC_RENDER_ARGS} --width 161 --video ${CAC_RENDER_BAD_OUT}/v.mp4)
add_test(NAME cli.render.height_odd_video COMMAND bash ${CAC_EXPECT} 2 "--height.*even" -- ${CAC_BIN} ${CAC_RENDER_ARGS} --height 121 --video ${CAC_RENDER_BAD_OUT}/v.mp4)
add_test(NAME cli.render.fps_zero COMMAND bash ${CAC_EXPECT} 2 "--fps" -- ${CAC_BIN} ${CAC_RENDER_ARGS} --fps 0)
add_test(NAME cli.render.fps_text COMMAND bash ${CAC_EXPECT} 2 "--fps" -- ${CAC_BIN} ${CAC_RENDER_ARGS} --fps fast)
add_test(NAME cli.render.seconds_negative COMMAND bash ${CAC_EXPECT} 2 "--seconds" -- ${CAC_BIN} ${CAC_RENDER_ARGS} --seconds -1)
add_test(NAME cli.render.trajectory_missing COMMAND bash ${CAC_EXPECT} 2 "no_such_traj\\.csv" -- ${CAC_BIN} render --overwrite --trajectory no_such_traj.csv --out ${CAC_RENDER_BAD_OUT} --quiet)
add_test(NAME cli.render.trajectory_missing_column COMMAND bash ${CAC_EXPECT} 2 "render_traj_missing_column\\.csv.*theta_dot" -- ${CAC_BIN} render --overwrite --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/render_traj_missing_column.csv --out ${CAC_RENDER_BAD_OUT} --quiet)
add_test(NAME cli.render.trajectory_malformed COMMAND bash ${CAC_EXPECT} 2 "render_traj_malformed\\.csv.*line 3.*x_dot" -- ${CAC_BIN} render --overwrite --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/render_traj_malformed.csv --out ${CAC_RENDER_BAD_OUT} --quiet)
add_test(NAME cli.render.policy_missing COMMAND bash ${CAC_EXPECT} 2 "--policy.*p.json" -- ${CAC_BIN} render --overwrite --policy p.json --out ${CAC_RENDER_BAD_OUT} --quiet)
add_test(NAME cli.render.policy_not_an_agent COMMAND bash ${CAC_EXPECT} 2 "--policy.*render_traj.csv" -- ${CAC_BIN} render --overwrite --policy ${CAC_RENDER_TRAJ} --out ${CAC_RENDER_BAD_OUT} --quiet)
# A trained policy (shipped in tests/data) rolled out and rendered: frames and episode.csv.
add_test(NAME cli.render.policy_smoke
         COMMAND ${CAC_BIN} render --overwrite --policy ${CAC_TEST_DATA_DIR}/cartpole_policy.json
                 --out ${CMAKE_BINARY_DIR}/test_out/render_policy --seconds 0.2 --fps 25
                 --width 160 --height 120 --msaa 0 --quiet)
add_test(NAME cli.render.unknown_task COMMAND bash ${CAC_EXPECT} 2 "--task.*'moon'" -- ${CAC_BIN} render --overwrite --policy ${CAC_TEST_DATA_DIR}/cartpole_policy.json --task moon --out ${CAC_RENDER_BAD_OUT} --quiet)
add_test(NAME cli.render.policy_and_trajectory COMMAND bash ${CAC_EXPECT} 2 "policy|trajectory" -- ${CAC_BIN} render --overwrite --policy p.json --trajectory ${CAC_RENDER_TRAJ} --out ${CAC_RENDER_BAD_OUT} --quiet)
add_test(NAME cli.render.no_input COMMAND bash ${CAC_EXPECT} 2 "policy|trajectory" -- ${CAC_BIN} render --overwrite --out ${CAC_RENDER_BAD_OUT} --quiet)
add_test(NAME cli.render.out_missing COMMAND bash ${CAC_EXPECT} 2 "--out" -- ${CAC_BIN} render --overwrite --trajectory ${CAC_RENDER_TRAJ})

# With ffmpeg on PATH, --video writes an H.264 MP4 next to the frames (skipped otherwise).
add_test(NAME cli.render.video
         COMMAND bash -c "command -v ffmpeg >/dev/null || exit 77; rm -rf \"$2\" && \"$0\" render --trajectory \"$1\" --out \"$2\" --fps 25 --width 96 --height 64 --msaa 0 --video \"$2/ep.mp4\" --quiet && test -s \"$2/ep.mp4\" && test -s \"$2/frame_00005.png\""
                 ${CAC_BIN} ${CAC_RENDER_TRAJ} ${CMAKE_CURRENT_BINARY_DIR}/render_video)
set_tests_properties(cli.render.video PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME cli.render.camera_bad COMMAND bash ${CAC_EXPECT} 2 "--camera" -- ${CAC_BIN} ${CAC_RENDER_ARGS} --camera orbit)

# --no-frames: only the MP4 and episode.csv; without --video it is a usage error.
add_test(NAME cli.render.no_frames_video
         COMMAND bash -c "command -v ffmpeg >/dev/null || exit 77; rm -rf \"$2\" && \"$0\" render --trajectory \"$1\" --out \"$2\" --fps 25 --width 96 --height 64 --msaa 0 --video \"$2/ep.mp4\" --no-frames --quiet && test -s \"$2/ep.mp4\" && test -s \"$2/episode.csv\" && test $(ls \"$2\" | wc -l) -eq 2"
                 ${CAC_BIN} ${CAC_RENDER_TRAJ} ${CMAKE_CURRENT_BINARY_DIR}/render_no_frames)
set_tests_properties(cli.render.no_frames_video PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME cli.render.no_frames_without_video COMMAND bash ${CAC_EXPECT} 2 "--no-frames.*--video" -- ${CAC_BIN} ${CAC_RENDER_ARGS} --no-frames)
# ffmpeg missing: exit 1 with one line; with frames they stay and the line says where, with
# --no-frames nothing but episode.csv is left (no temp video). PATH without ffmpeg: the
# binary is run by its absolute path, bash by its own.
add_test(NAME cli.render.ffmpeg_missing_keeps_frames
         COMMAND bash -c "rm -rf \"$2\"; PATH=/nonexistent \"$0\" render --trajectory \"$1\" --out \"$2\" --fps 25 --width 96 --height 64 --msaa 0 --video \"$2/ep.mp4\" --quiet 2> \"$2.err\"; rc=$?; cat \"$2.err\"; test $rc -eq 1 && test $(wc -l < \"$2.err\") -eq 1 && grep -q \"frames are in $2\" \"$2.err\" && test -s \"$2/frame_00005.png\" && ! ls \"$2\" | grep -q mp4"
                 ${CAC_BIN} ${CAC_RENDER_TRAJ} ${CMAKE_CURRENT_BINARY_DIR}/render_no_ffmpeg)
add_test(NAME cli.render.ffmpeg_missing_no_frames
         COMMAND bash -c "rm -rf \"$2\"; PATH=/nonexistent \"$0\" render --trajectory \"$1\" --out \"$2\" --fps 25 --width 96 --height 64 --msaa 0 --video \"$2/ep.mp4\" --no-frames --quiet 2> \"$2.err\"; rc=$?; cat \"$2.err\"; test $rc -eq 1 && test $(wc -l < \"$2.err\") -eq 1 && grep -q ffmpeg \"$2.err\" && ! ls \"$2\" 2>/dev/null | grep -q -e png -e mp4"
                 ${CAC_BIN} ${CAC_RENDER_TRAJ} ${CMAKE_CURRENT_BINARY_DIR}/render_no_ffmpeg_nf)
