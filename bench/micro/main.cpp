// bnl-micro-bench: Google Benchmark's own main, plus the `--version` every bnl-swarm program
// answers (cli/command_line.hpp). Every other flag is Google Benchmark's (`--help` lists them).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string_view>

#include "cli/command_line.hpp"

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]) == "--version") {
      std::printf("bnl-micro-bench %s\n", swarm::cli::VersionText().c_str());
      return 0;
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
