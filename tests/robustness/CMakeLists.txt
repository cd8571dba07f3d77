# The command line on bad outputs, low memory and a new user's mistakes: every writing command
# against a full device, a folder that cannot be written, a folder given as the file, and a
# path under a file (exit 2, the path and the OS's reason, nothing left behind); every command
# under a small `ulimit -v` (exit 2, "out of memory"); and the messages of common mistakes.
# The memory test is not built into the sanitizer tree: ASan reserves terabytes of shadow
# address space at start, which no `ulimit -v` admits (it is absent there, not skipped).
# zlib: the memory test writes a PNG whose header lies, chunk by chunk.
set(robustness_sources outputs_test.cpp messages_test.cpp)
if(NOT SHADELAB_SANITIZE)
  list(APPEND robustness_sources memory_test.cpp)
endif()
shadelab_add_gtest(robustness_cli_tests LABEL integration SOURCES ${robustness_sources} LIBS ZLIB::ZLIB)
set_tests_properties(robustness_cli_tests PROPERTIES COST 27)
