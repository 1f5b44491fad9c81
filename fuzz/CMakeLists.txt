# libFuzzer targets (clang only), one per parser of outside data; see docs/robustness.md.
#   cmake -S . -B build-fuzz -G Ninja -DSF_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ \
#         -DSF_BUILD_TESTS=OFF -DSF_BUILD_BENCH=OFF && scripts/fuzz.sh build-fuzz
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SF_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# Every library the parsers reach is instrumented for coverage and checked by ASan+UBSan.
set(sf_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined
                       -fno-omit-frame-pointer)
foreach(library sf_spatial sf_world sf_motion sf_clustering sf_controllers sf_sim sf_config
                sf_viewer sf_sweep sf_cluster sf_fidelity sf_store sf_evolve sf_cli)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link ${sf_fuzz_sanitizers})
endforeach()

set(sf_fuzz_targets config sweep evolve override time_spec reference_csv recording)
foreach(name ${sf_fuzz_targets})
  add_executable(sf_fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(sf_fuzz_${name} PRIVATE sf_cli)
  target_compile_options(sf_fuzz_${name} PRIVATE -fsanitize=fuzzer ${sf_fuzz_sanitizers})
  target_link_options(sf_fuzz_${name} PRIVATE -fsanitize=fuzzer ${sf_fuzz_sanitizers})
endforeach()
add_custom_target(sf_fuzz DEPENDS sf_fuzz_seeds)
foreach(name ${sf_fuzz_targets})
  add_dependencies(sf_fuzz sf_fuzz_${name})
endforeach()

# Seed recordings for the recording target (a plain program, same sanitizers).
add_executable(sf_fuzz_seeds make_seeds.cpp)
target_link_libraries(sf_fuzz_seeds PRIVATE sf_viewer sf_sim)
target_compile_options(sf_fuzz_seeds PRIVATE ${sf_fuzz_sanitizers})
target_link_options(sf_fuzz_seeds PRIVATE ${sf_fuzz_sanitizers})
