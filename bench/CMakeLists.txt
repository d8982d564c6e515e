# Google Benchmark targets, one per file; `make bench` runs them all (scripts/run-benchmarks.sh),
# `make test` runs each once as a smoke test. Benchmarks live here, never in timed tests.
function(helix_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/bench)
  target_compile_definitions(${name} PRIVATE HELIX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HELIX_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data/real")
  helix_target_warnings(${name})
  if(HELIX_BUILD_TESTS)
    # Smoke run: each benchmark once, tiny, so a broken benchmark fails `make test`.
    add_test(NAME bench_smoke.${name}
             COMMAND ${name} --benchmark_min_time=0.01 --benchmark_repetitions=1)
    set_tests_properties(bench_smoke.${name} PROPERTIES LABELS bench TIMEOUT 300)
  endif()
endfunction()

helix_bench(bench_preprocess SOURCES bench_preprocess.cpp LIBS helix_process)
helix_bench(bench_recording SOURCES bench_recording.cpp LIBS helix_io)
helix_bench(bench_thesis_text SOURCES bench_thesis_text.cpp LIBS helix_io)
helix_bench(bench_real_readers SOURCES bench_real_readers.cpp LIBS helix_io)
helix_bench(bench_raycast SOURCES bench_raycast.cpp LIBS helix_scene)
helix_bench(bench_sim SOURCES bench_sim.cpp LIBS helix_sim helix_scene)
helix_bench(bench_acquire SOURCES bench_acquire.cpp LIBS helix_acquire)
# The engine tests' stand-in device (tests/acquire/test_engine_devices.hpp).
target_include_directories(bench_acquire PRIVATE ${PROJECT_SOURCE_DIR}/tests)
helix_bench(bench_process SOURCES bench_process.cpp LIBS helix_cli)
if(HELIX_BUILD_TESTS)
  set_tests_properties(bench_smoke.bench_process PROPERTIES ENVIRONMENT HELIX_BENCH_SMOKE=1)
endif()
helix_bench(bench_triangulate SOURCES bench_triangulate.cpp LIBS helix_process TBB::tbb)
helix_bench(bench_register SOURCES bench_register.cpp LIBS helix_process helix_io)

# Peer benchmark (issue 4): the same triangulation against PCL's OrganizedFastMesh. Off by
# default (a peer is optional); `make bench-peers` installs libpcl-dev, configures with
# -DHELIX_BENCH_PEERS=ON and runs it. Built only when PCL is found.
option(HELIX_BENCH_PEERS "Build the peer benchmarks against PCL when it is installed" OFF)
if(HELIX_BENCH_PEERS)
  # Debian's VTK 9.1 config (pulled in by PCL's) names MPI::MPI_C without finding MPI itself.
  enable_language(C)
  find_package(MPI QUIET COMPONENTS C)
  find_package(PCL 1.10 QUIET COMPONENTS common surface)
  if(PCL_FOUND)
    helix_bench(bench_triangulate_pcl SOURCES bench_triangulate.cpp
      LIBS helix_process TBB::tbb ${PCL_LIBRARIES})
    target_include_directories(bench_triangulate_pcl SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
    target_compile_definitions(bench_triangulate_pcl PRIVATE HELIX_BENCH_PCL)
  else()
    message(STATUS "HELIX_BENCH_PEERS: PCL not found, bench_triangulate_pcl not built")
  endif()
endif()
helix_bench(bench_noise SOURCES bench_noise.cpp noise_truth.cpp LIBS helix_process helix_sim)
helix_bench(bench_segment SOURCES bench_segment.cpp LIBS helix_process)
