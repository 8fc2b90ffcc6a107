// The same API through pkg-config instead of CMake:
//   c++ -std=c++17 pkg_config_main.cc $(pkg-config --cflags --libs snookie) -o fig9
//   ./fig9 <prefix>/share/snookie/worlds/fig9_wall45.yaml
#include <snookie/snookie.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s WORLD\n", argv[0]);
    return 2;
  }
  try {
    snookie::Simulation sim(snookie::World::load(argv[1]));
    const snookie::Outcome& outcome = sim.run();
    std::printf("%s after %.2f s\n", snookie::result_name(outcome.result), outcome.time);
    return outcome.result == snookie::Result::kOk ? 0 : 1;
  } catch (const snookie::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
