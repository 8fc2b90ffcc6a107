// The child-process import of mesh/import_child.h with the importer written in the test: the
// child is a bare fork running `import`, so that tests can make it stream, fail, crash or hang
// at will and check what the parent's side (receive_import) makes of it. Safe only in a program
// of one thread (the reason load_mesh starts snookie-mesh-import instead).
#pragma once

#include <functional>
#include <string>

#include "mesh/import_child.h"

namespace snookie::mesh {

TriangleMesh import_in_child(const std::string& file, const MeshLimits& limits,
                             const std::function<void(MeshStreamWriter&)>& import);

}  // namespace snookie::mesh
