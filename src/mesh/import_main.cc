// snookie-mesh-import: the process in which load_mesh runs assimp (mesh/import_child.h). It is
// started by the library with the protocol's version, the limits and the file, and writes the
// mesh's records to its standard output; it is not meant to be run by hand.
#include <unistd.h>

#include <cstdio>

#include "mesh/import_child.h"
#include "mesh/mesh_loader.h"

int main(int argc, char** argv) {
  const auto request = snookie::mesh::parse_importer_arguments(argc, argv);
  if (!request) {
    std::fprintf(stderr,
                 "snookie-mesh-import: started with arguments of another version of snookie; it is "
                 "run by the snookie library of the same build to read mesh files\n");
    return 2;
  }
  snookie::mesh::serve_mesh_import(STDOUT_FILENO, request->file, request->limits);
}
