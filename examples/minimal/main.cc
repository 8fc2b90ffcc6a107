// Loads a world (whose meshes the installed mesh importer reads), runs it, and prints how it
// ended and the version of the library that ran it.
#include <snookie/snookie.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s WORLD\n", argv[0]);
    return 2;
  }
  try {
    snookie::SimulationOptions options;
    options.duration = 2;
    snookie::Simulation sim(snookie::World::load(argv[1]), options);
    const snookie::Outcome& outcome = sim.run();
    std::printf("snookie %s: %s after %.2f s\n", snookie::version(),
                snookie::result_name(outcome.result), outcome.time);
    return 0;
  } catch (const snookie::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
