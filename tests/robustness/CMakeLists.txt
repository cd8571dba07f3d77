# The command line on bad outputs, low memory and a new user's mistakes: every writing command
# against a full device, a folder that cannot be written, a folder given as the file, and a
# path under a file (exit 2, the path and the OS's reason, nothing left behind); every command
# under a small `ulimit -v` (exit 2, "out of memory"; skipped in the sanitizer tree, whose
# shadow memory cannot run under it); and the messages of common mistakes.
# zlib: the memory test writes a PNG whose header lies, chunk by chunk.
shadelab_add_gtest(robustness_cli_tests LABEL integration SOURCES outputs_test.cpp memory_test.cpp messages_test.cpp
  LIBS ZLIB::ZLIB)
if(SHADELAB_SANITIZE)
  target_compile_definitions(robustness_cli_tests PRIVATE SHADELAB_SANITIZED_BUILD=1)
endif()
