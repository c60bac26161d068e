# The golden file's SHA-256 against the "file" line of the hash table
# (cmake -DGOLDEN_BIN=... -DGOLDEN_TABLE=... -P golden_sha256.cmake), or,
# with -DGOLDEN_APPEND=1 (target golden-regen), appended as that line.
file(SHA256 "${GOLDEN_BIN}" have)
if(GOLDEN_APPEND)
  file(APPEND "${GOLDEN_TABLE}" "# SHA-256 of the golden file the build writes (sha256sum <build>/tests/golden/golden_host.bin)\nfile ${have}\n")
  return()
endif()
file(STRINGS "${GOLDEN_TABLE}" lines REGEX "^file [0-9a-f]+$")
list(LENGTH lines n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "${GOLDEN_TABLE}: want one line 'file SHA256', found ${n}")
endif()
string(SUBSTRING "${lines}" 5 -1 want)
if(NOT have STREQUAL want)
  message(FATAL_ERROR "${GOLDEN_BIN}: SHA-256 ${have}, the table says ${want}: the golden file moved")
endif()
message(STATUS "${GOLDEN_BIN}: SHA-256 ${have} as committed")
