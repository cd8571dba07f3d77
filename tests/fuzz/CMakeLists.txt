# Fuzz targets (tests/fuzz/README.md). Each target is one source defining
# LLVMFuzzerTestOneInput, built two ways:
#   * SHADELAB_FUZZ=ON (the clang tree of make sanitize and make fuzz): linked with libFuzzer
#     (-fsanitize=fuzzer); the libraries it links are instrumented for coverage by the top
#     CMakeLists.txt. Its CTest fuzz_<name>_replay runs libFuzzer on each file of the corpus
#     and the crashes (replay_libfuzzer.sh).
#   * otherwise (the Release tree): linked with replay_main.cpp, whose CTest fuzz_<name>_replay
#     runs it on every file of corpus/<name>/ and crashes/<name>/.
# Either way (label unit) a crash once found is replayed forever, under ASan in the first.
#
# shadelab_add_fuzz_target(NAME SOURCE LIBS libs...): the target fuzz_<NAME>.
function(shadelab_add_fuzz_target name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  set(target fuzz_${name})
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} shadelab_root shadelab_warnings)
  # The corpus is tracked and never made here: a missing or empty one fails the configure (and
  # the replay), rather than a replay of nothing passing. The crashes folder may be empty.
  file(GLOB corpus_inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/[!.]*)
  if(NOT corpus_inputs)
    message(FATAL_ERROR "tests/fuzz/corpus/${name} holds no input: restore it from git or seed it "
                        "(tests/fuzz/README.md)")
  endif()
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${name})
  set(folders ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${name})
  if(SHADELAB_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    set_property(GLOBAL APPEND PROPERTY SHADELAB_FUZZ_TARGETS ${name})
    add_test(NAME ${target}_replay
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/replay_libfuzzer.sh $<TARGET_FILE:${target}> ${folders})
  else()
    target_sources(${target} PRIVATE replay_main.cpp)
    add_test(NAME ${target}_replay COMMAND ${target} ${folders})
  endif()
  # fast_unwind_on_malloc=0 (the ASan tree): the leak stacks then reach through libstdc++, built
  # without frame pointers, into the library lsan.supp names; a replay is a few inputs, so the
  # slow unwinder costs nothing that matters.
  set_tests_properties(${target}_replay PROPERTIES LABELS unit
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp;ASAN_OPTIONS=detect_leaks=1:fast_unwind_on_malloc=0")
endfunction()

shadelab_add_fuzz_target(gltf fuzz_gltf.cpp LIBS shadelab::core)
shadelab_add_fuzz_target(image fuzz_image.cpp LIBS shadelab::compare PkgConfig::OIIO)  # OIIO::attribute
shadelab_add_fuzz_target(cli fuzz_cli.cpp LIBS shadelab::cli)
shadelab_add_fuzz_target(mesh fuzz_mesh.cpp LIBS shadelab::core)

# The replay (one driver for every target, in either tree) refuses a corpus with no input:
# exit 2, naming it, so a lost corpus fails rather than a replay of nothing passing.
if(SHADELAB_FUZZ)
  set(replay sh ${CMAKE_CURRENT_SOURCE_DIR}/replay_libfuzzer.sh $<TARGET_FILE:fuzz_gltf>)
else()
  set(replay $<TARGET_FILE:fuzz_gltf>)
endif()
add_test(NAME fuzz_replay_refuses_an_empty_corpus
         COMMAND sh -c "d=$(mktemp -d) && touch \"$d/.gitkeep\" && out=$(\"$@\" \"$d\" \"$d\" 2>&1); rc=$?; rm -r \"$d\"; echo \"$out\"; [ $rc -eq 2 ] && echo \"$out\" | grep -q 'holds no input'"
                 replay ${replay})
set_tests_properties(fuzz_replay_refuses_an_empty_corpus PROPERTIES LABELS unit)

# The names `make fuzz` runs, one per line, for its loop.
get_property(fuzz_targets GLOBAL PROPERTY SHADELAB_FUZZ_TARGETS)
if(SHADELAB_FUZZ)
  string(REPLACE ";" "\n" fuzz_list "${fuzz_targets}")
  file(WRITE ${CMAKE_BINARY_DIR}/fuzz_targets.txt "${fuzz_list}\n")
endif()
