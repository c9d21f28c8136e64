# Fuzz harnesses of the configuration loaders (issue 5). With RIG_BUILD_FUZZERS (clang) each
# fuzz_<name> links libFuzzer's main; otherwise replay_<name> links replay_main.cpp instead and
# replays the committed seeds and regressions as a ctest entry.
set(rig_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})

add_library(rig_fuzz_contract STATIC fuzz_contract.cpp)
target_compile_definitions(rig_fuzz_contract PRIVATE RIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(rig_fuzz_contract PUBLIC ${rig_fuzz_dir})
target_link_libraries(rig_fuzz_contract PUBLIC rig_config PRIVATE rig_warnings)

function(rig_fuzz_target name)
  if(RIG_BUILD_FUZZERS)
    set(target fuzz_${name})
    add_executable(${target} fuzz_${name}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target replay_${name})
    add_executable(${target} fuzz_${name}.cpp replay_main.cpp)
    add_test(NAME Fuzz.${name}.ReplaysSeedsAndRegressions
             COMMAND ${target} ${rig_fuzz_dir}/seeds ${rig_fuzz_dir}/regressions
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(Fuzz.${name}.ReplaysSeedsAndRegressions PROPERTIES LABELS fuzz)
  endif()
  target_link_libraries(${target} PRIVATE rig_app rig_fuzz_contract rig_warnings)
  target_compile_definitions(${target} PRIVATE RIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

rig_fuzz_target(rig_config)
rig_fuzz_target(scenario)
