#!/usr/bin/env python3
"""A module may include only the headers of the modules it links.

Every module target puts the repository root on the include path, so the compiler lets any file
include any header; this check holds the layout to the dependency graph instead. The graph is
read from the modules' own CMakeLists.txt (target_link_libraries), so it is written once:
- a file of module M may include a header of module D only if M links D (directly);
- a header of library M may include a header of D only if M links D PUBLIC (or INTERFACE): a
  PRIVATE dependency must not leak through M's headers to M's users.

Usage: include_rules_test.py ROOT       check the repository at ROOT (exit 1 naming each violation)
       include_rules_test.py --self-test check that the checker finds violations in a made-up tree
"""
import re
import sys
import tempfile
from pathlib import Path

# Module directory -> its CMake target (app builds the executable).
MODULES = {
    "common": "common",
    "options": "options",
    "record": "record",
    "tracking": "tracking",
    "guidance": "guidance",
    "sumo_net": "sumo_net",
    "render": "render",
    "cosim": "cosim",
    "batch": "batch",
    "app": "standoff",
    "python": "standoff_python",
}
# Nothing links an executable (or the Python extension module), so its headers are its own
# business.
EXECUTABLES = {"app", "python"}
# Known breaks of the rule, each (file, included header), to be removed once fixed; anything
# else breaking it fails.
KNOWN_EXCEPTIONS = set()
SOURCE_SUFFIXES = {".h", ".hpp", ".cpp", ".cc"}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([A-Za-z0-9_]+)/([^>"]+)[>"]')
LINK_CALL = re.compile(r"target_link_libraries\s*\(([^)]*)\)", re.S)
VISIBILITY = {"PUBLIC", "PRIVATE", "INTERFACE"}


def strip_cmake_comments(text):
    return "\n".join(line.split("#", 1)[0] for line in text.splitlines())


def module_links(root, module):
    """{dependency module: visibility} from target_link_libraries of the module's target."""
    target = MODULES[module]
    targets = {t: m for m, t in MODULES.items()}
    links = {}
    cmake = root / module / "CMakeLists.txt"
    for call in LINK_CALL.finditer(strip_cmake_comments(cmake.read_text())):
        words = call.group(1).split()
        if not words or words[0] != target:
            continue
        visibility = "PUBLIC"  # CMake's plain signature propagates like PUBLIC
        for word in words[1:]:
            if word in VISIBILITY:
                visibility = word
                continue
            dep = targets.get(word.removeprefix("standoff::"))
            if dep and dep != module:
                # A dependency listed twice counts with its widest visibility.
                if links.get(dep) not in ("PUBLIC", "INTERFACE"):
                    links[dep] = visibility
    return links


def violations(root):
    found = []
    for module in MODULES:
        links = module_links(root, module)
        for path in sorted((root / module).rglob("*")):
            if path.suffix not in SOURCE_SUFFIXES or not path.is_file():
                continue
            is_header = path.suffix in {".h", ".hpp"} and module not in EXECUTABLES
            for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
                m = INCLUDE.match(line)
                if not m or m.group(1) not in MODULES or m.group(1) == module:
                    continue
                dep = m.group(1)
                if (str(path.relative_to(root)), f"{dep}/{m.group(2)}") in KNOWN_EXCEPTIONS:
                    continue
                where = f"{path.relative_to(root)}:{number}: includes {dep}/{m.group(2)}"
                if dep not in links:
                    found.append(f"{where}, but {module} does not link {dep}")
                elif is_header and links[dep] == "PRIVATE":
                    found.append(
                        f"{where} in a header, but {module} links {dep} PRIVATE "
                        f"(a header may include only PUBLIC dependencies)")
    return found


def write(path, text):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


def self_test():
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        for module, target in MODULES.items():
            write(root / module / "CMakeLists.txt", f"add_library({target} STATIC x.cpp)\n")
        write(root / "cosim" / "CMakeLists.txt",
              "target_link_libraries(cosim PUBLIC common # render is not linked\n"
              "  PRIVATE tracking)\n")
        write(root / "cosim" / "ok.cpp", '#include "common/a.h"\n#include "tracking/b.h"\n')
        write(root / "cosim" / "ok.h", '#include "common/a.h"\n#include "cosim/ok.h"\n')
        write(root / "cosim" / "bad.cpp", '#include <vector>\n#include "render/camera.h"\n')
        write(root / "cosim" / "leak.h", '#pragma once\n#include "tracking/b.h"\n')
        write(root / "app" / "CMakeLists.txt", "target_link_libraries(standoff PRIVATE cosim)\n")
        write(root / "app" / "own.h", '#include "cosim/ok.h"\n')
        write(root / "app" / "main.cpp", '#include "batch/run.h"\n')
        got = violations(root)
        expected = [
            "app/main.cpp:1: includes batch/run.h, but app does not link batch",
            "cosim/bad.cpp:2: includes render/camera.h, but cosim does not link render",
            "cosim/leak.h:2: includes tracking/b.h in a header, but cosim links tracking PRIVATE "
            "(a header may include only PUBLIC dependencies)",
        ]
        if sorted(got) != sorted(expected):
            print("self-test failed; found:\n  " + "\n  ".join(got), file=sys.stderr)
            return 1
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    found = violations(Path(argv[1]))
    for v in found:
        print(v, file=sys.stderr)
    if found:
        print(f"{len(found)} include(s) break the module graph (see docs/architecture.md)",
              file=sys.stderr)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
