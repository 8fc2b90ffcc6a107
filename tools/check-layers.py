#!/usr/bin/env python3
"""Checks the layering of docs/architecture.md: every #include of the project's own code and
of third-party libraries, file by file.

  tools/check-layers.py [ROOT]        exit 0 when every include is allowed, 1 (listing each
                                      offending line) when not, 2 for a file it cannot place

A file may include its own layer and the layers below it, never one above; the kernels
(hydro, flow, sensors, control) stand side by side and include none of each other. A
third-party header is allowed only inside its wall. What each layer holds and may use is the
data below; docs/architecture.md describes the same table in words.
"""
import pathlib
import re
import sys

# Bottom to top: (layer, the paths it holds). A path ending in "/" is a folder.
LAYERS = [
    ("base", ["src/base/", "src/math/", "include/snookie/types.h", "include/snookie/error.h",
              "include/snookie/outcome.h", "include/snookie/version.h",
              "include/snookie/sensor_types.h"]),
    ("mesh", ["src/mesh/"]),
    ("geometry", ["src/geometry/"]),
    ("kernels", ["src/hydro/", "src/flow/", "src/sensors/", "src/control/"]),
    ("model", ["src/model/"]),
    ("physics", ["src/physics/"]),
    ("sim", ["src/sim/"]),
    ("world", ["src/world/"]),
    ("io", ["src/io/"]),
    ("batch", ["src/batch/"]),
    ("api", ["src/api/", "include/snookie/"]),
    ("render", ["render/"]),
    ("testing", ["tests/support/"]),
    ("tools", ["tools/", "examples/", "python/"]),
    ("tests", ["tests/"]),
]
# Folders of one layer that must not include each other.
SIBLINGS = {"kernels": ["src/hydro/", "src/flow/", "src/sensors/", "src/control/"]}

# Third-party headers (a prefix of the <...> name) and the paths that may include them.
WALLS = [
    ("btBulletDynamicsCommon.h", ["src/physics/bullet_world.cc"]),
    ("Bullet", ["src/physics/bullet_world.cc"]),
    ("LinearMath/", ["src/physics/bullet_world.cc"]),
    ("yaml-cpp/", ["src/world/"]),
    ("assimp/", ["src/mesh/mesh_loader.cc"]),
    ("nettle/", ["src/io/digest.cc"]),
    ("sqlite3.h", ["src/batch/results_store.cc"]),
    ("mpi.h", ["tools/snookie/mpi_batch.cc"]),
    ("GL/", ["render/osmesa_backend.cc"]),
    ("png.h", ["render/"]),
    ("stb_", ["render/"]),
    ("nlohmann/", ["src/io/", "src/batch/", "render/", "tools/", "tests/"]),
    ("fmt/", ["src/", "render/", "tools/", "tests/"]),
    ("Eigen/", ["src/", "render/", "tools/", "tests/"]),
    ("CLI/", ["tools/snookie/"]),
    ("spdlog/", ["tools/snookie/"]),
    ("benchmark/", ["tools/bench/"]),
    ("gtest/", ["tests/", "examples/consumer/"]),
    ("pybind11/", ["python/src/module.cc"]),
    ("snookie/", ["tools/", "examples/", "tests/", "python/"]),  # the installed headers
]
# The C, C++ and POSIX headers: allowed everywhere.
SYSTEM = re.compile(
    r"^(algorithm|any|array|atomic|bit|bitset|cassert|cctype|cerrno|cfloat|charconv|chrono|"
    r"cinttypes|climits|cmath|compare|complex|concepts|condition_variable|csignal|cstddef|"
    r"cstdint|cstdio|cstdlib|cstring|ctime|deque|exception|filesystem|fstream|functional|future|"
    r"initializer_list|iomanip|ios|iosfwd|iostream|istream|iterator|limits|list|locale|map|"
    r"memory|mutex|new|numbers|numeric|optional|ostream|queue|random|ranges|ratio|set|"
    r"shared_mutex|span|sstream|stack|stdexcept|streambuf|string|string_view|system_error|"
    r"thread|tuple|type_traits|typeinfo|unordered_map|unordered_set|utility|variant|vector|"
    r"version|dlfcn\.h|emmintrin\.h|immintrin\.h|fcntl\.h|malloc\.h|poll\.h|signal\.h|spawn\.h|"
    r"stdlib\.h|unistd\.h|sys/[a-z]+\.h)$")
# Headers the build writes (src/CMakeLists.txt), and the layer each belongs to.
GENERATED = {"snookie_revision.h": "base", "mesh/importer_paths.h": "mesh"}
SOURCES = ("src", "include", "render", "tools", "tests", "examples", "python")
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def layer_of(path):
    """The layer and the folder (or file) entry that holds `path`, the longest match."""
    best = None
    for index, (name, entries) in enumerate(LAYERS):
        for entry in entries:
            hit = path == entry or (entry.endswith("/") and path.startswith(entry))
            if hit and (best is None or len(entry) > len(best[2])):
                best = (index, name, entry)
    return best


def allowed_by(walls, path):
    return any(path == w or (w.endswith("/") and path.startswith(w)) for w in walls)


def resolve(root, includer, name):
    """The project path a quoted include names, or None for a generated header."""
    here = pathlib.PurePosixPath(includer).parent
    for base in (here, pathlib.PurePosixPath("src"), pathlib.PurePosixPath("include"),
                 pathlib.PurePosixPath(".")):
        candidate = (base / name).as_posix()
        if (root / candidate).is_file():
            return pathlib.PurePosixPath(candidate).as_posix()
    return None


def check(root):
    problems = []
    files = sorted(p for d in SOURCES if (root / d).is_dir() for p in (root / d).rglob("*")
                   if p.suffix in (".h", ".cc") or p.name.endswith(".cc.in"))
    for file in files:
        path = file.relative_to(root).as_posix()
        if path.startswith("tests/data/"):
            continue
        home = layer_of(path)
        if home is None:
            print(f"{path}: not in any layer of tools/check-layers.py", file=sys.stderr)
            sys.exit(2)
        for number, line in enumerate(file.read_text(errors="replace").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            kind, name = m.groups()
            where = f"{path}:{number}: #include {kind}{name}{'>' if kind == '<' else kind}"
            if kind == "<":
                if SYSTEM.match(name):
                    continue
                walls = [w for prefix, w in WALLS if name.startswith(prefix)]
                if not walls:
                    problems.append(f"{where}: a library not in the table of walls")
                elif not allowed_by(walls[0], path):
                    problems.append(f"{where}: outside its wall ({', '.join(walls[0])})")
                continue
            target = resolve(root, path, name)
            if target is None:
                if name in GENERATED:
                    there = next(i for i, (n, _) in enumerate(LAYERS) if n == GENERATED[name])
                    if there > home[0]:
                        problems.append(f"{where}: from layer {GENERATED[name]} above {home[1]}")
                    continue
                problems.append(f"{where}: no such file in the project")
                continue
            other = layer_of(target)
            if other is None:
                problems.append(f"{where}: {target} is in no layer")
            elif other[0] > home[0]:
                problems.append(f"{where}: from layer {other[1]} above {home[1]}")
            elif other[1] == home[1] and home[1] in SIBLINGS and other[2] != home[2]:
                problems.append(f"{where}: {other[2]} and {home[2]} are sibling kernels")
    return problems


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent)
    problems = check(root.resolve())
    for p in problems:
        print(p)
    if problems:
        print(f"check-layers: {len(problems)} include(s) break the layering "
              "(docs/architecture.md)", file=sys.stderr)
        return 1
    print("check-layers: every include is allowed", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
