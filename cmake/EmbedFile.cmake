# Script mode: cmake -DIN=file -DOUT=file.cpp -DVAR=name -P EmbedFile.cmake
file(READ "${IN}" hex HEX)
string(LENGTH "${hex}" n)
math(EXPR nbytes "${n} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," body "${hex}")
file(WRITE "${OUT}.tmp" "// generated from ${IN}; do not edit\n#include <cstddef>\nnamespace wearplace::embedded {\nextern const char ${VAR}[] = {${body} '\\0'};\nextern const std::size_t ${VAR}_size = ${nbytes};\n}\n")
file(RENAME "${OUT}.tmp" "${OUT}")
