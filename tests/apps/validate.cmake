# `cac validate`: every case within tolerance (exit 0) and validation.csv written whole.
set(VALIDATE_DIR ${CMAKE_BINARY_DIR}/test_out/validate)
add_test(NAME cli.validate.smoke
         COMMAND bash -c "rm -rf $1 && $0 validate --out $1 >/dev/null && head -1 $1/validation.csv | grep -qx 'case,quantity,value,error,tolerance,ok' && ! grep -q ',0$' $1/validation.csv"
                 ${CAC_BIN} ${VALIDATE_DIR})
add_test(NAME cli.validate.help COMMAND ${CAC_BIN} validate --help)
