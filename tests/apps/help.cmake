# The binary answers --help with exit 0; an unknown subcommand exits 2 with one stderr line.
set(CAC_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_exit.sh)
add_test(NAME cli.help COMMAND ${CAC_BIN} --help)
add_test(NAME cli.unknown_subcommand COMMAND bash ${CAC_EXPECT} 2 "frobnicate|subcommand" -- ${CAC_BIN} frobnicate)
