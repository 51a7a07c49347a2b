# libFuzzer harnesses of the io/formats parsers (issue 18 part 2), one per format, each with a
# seed corpus of small valid files in fuzz/corpus/<format> (regress_*: the crash signatures of
# issue 18 against VTK's and PCL's readers, each refused cleanly now). In the normal build each links
# CorpusDriver.cpp and CTest fuzz_corpus_<format> runs its corpus (whole and truncated); with
# -DPEDIS_FUZZ=ON and clang they are real fuzzers (`make fuzz`).
foreach(_format ply pcd stl obj)
  if(PEDIS_FUZZ)
    add_executable(fuzz_${_format} fuzz/fuzz_${_format}.cpp)
    target_compile_options(fuzz_${_format} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
    target_link_options(fuzz_${_format} PRIVATE -fsanitize=fuzzer,address,undefined)
  else()
    add_executable(fuzz_${_format} fuzz/fuzz_${_format}.cpp fuzz/CorpusDriver.cpp)
    add_test(NAME fuzz_corpus_${_format}
             COMMAND fuzz_${_format} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${_format})
    set_tests_properties(fuzz_corpus_${_format} PROPERTIES LABELS unit TIMEOUT 120)
  endif()
  target_link_libraries(fuzz_${_format} PRIVATE pedis_formats)
  set_target_properties(fuzz_${_format} PROPERTIES AUTOMOC OFF AUTORCC OFF)  # no Qt
endforeach()
