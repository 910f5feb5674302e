# rockfrac_fuzz: the in-process mutation fuzzer (tests/fuzz/README.md, docs/reliability.md).
# Built in every build; it finds crashes and sanitizer reports when the build has
# -DROCKFRAC_SANITIZE=ON (CI's build-sanitize, scripts/fuzz.sh).
find_package(ZLIB REQUIRED)  # crc32 to fix up the chunk checksums of mutated PNGs

add_executable(rockfrac_fuzz fuzz_main.cpp mutator.cpp targets.cpp)
target_link_libraries(rockfrac_fuzz PRIVATE rockfrac_settings rockfrac_app_lib ZLIB::ZLIB)

# Every input that ever made a finding, and every seed, replayed in the default suite (and
# under the sanitizers in CI, label unit): each must be accepted or rejected cleanly.
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
foreach(target scenario sweep override checkpoint png)
  set(inputs)  # besides the target's generated seeds, which every replay runs first
  foreach(folder corpus regressions)
    if(EXISTS ${fuzz_dir}/${folder}/${target})
      list(APPEND inputs ${fuzz_dir}/${folder}/${target})
    endif()
  endforeach()
  add_test(NAME fuzz_replay_${target}
           COMMAND rockfrac_fuzz ${target} --artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts
                   --replay ${inputs})
  set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS unit TIMEOUT 300)
endforeach()
