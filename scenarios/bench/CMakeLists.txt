# scenarios/bench: the benchmarks, each a ratio against a baseline measured in the same run.
# Uses only the rooms below it (see scenarios/README.md).
seeksim_library(seeksim_bench
  SOURCES
    detect_benchmark.cc
    segment_benchmark.cc
    generate_benchmark.cc
    interact_benchmark.cc
    render_benchmark.cc
    search_benchmark.cc
    sweep_point_benchmark.cc
  DEPS seeksim_interaction)
