// Writes seed inputs for the recording fuzz target: real recordings of short runs of each
// algorithm (so the fuzzer starts from valid headers and samples). Usage: sf_fuzz_seeds DIR
#include <cstdio>
#include <fstream>
#include <string>

#include "sim/simulation.h"
#include "viewer/recorder.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: sf_fuzz_seeds DIR\n");
    return 2;
  }
  int written = 0;
  for (const int algorithm : {sf::algorithm_index("cpfa"), sf::algorithm_index("gpfa"),
                              sf::algorithm_index("arpc"), sf::algorithm_index("ddsa")}) {
    sf::SimConfig config;
    config.swarm.algorithm = algorithm;
    config.swarm.robots = 4;
    config.arena.size_m = 4.0;
    config.resources.count = 6;
    config.run.max_time_s = 30.0;
    try {
      sf::Recorder recorder(16);
      const sf::RunResult result = sf::simulate(config, &recorder.hooks());
      recorder.finish(result.events);
      const std::string path = std::string(argv[1]) + "/recording_" + std::to_string(written++);
      std::ofstream(path, std::ios::binary)
          .write(reinterpret_cast<const char*>(recorder.bytes().data()),
                 static_cast<std::streamsize>(recorder.bytes().size()));
    } catch (const std::exception& e) {  // an algorithm not built in yet
      std::fprintf(stderr, "sf_fuzz_seeds: skipped one algorithm: %s\n", e.what());
    }
  }
  return written > 0 ? 0 : 1;
}
