#pragma once
// The files standoff ships beside its binary (the bundled network, the figure scripts), found
// relative to the running executable, so that an installed prefix works from any folder and no
// source-tree path is compiled in: <prefix>/bin/standoff reads <prefix>/share/standoff/, and the
// build tree mirrors that layout (build/share/standoff/, made by CMake).
#include <string>

namespace standoff::common {

// <dir>/share/standoff for the nearest ancestor <dir> of the executable's folder that has one
// (up to three levels: bin/, app/ and tests/<module>/ all find it); empty when none has. Inside
// the Python extension module the search starts from the module's folder instead (the build
// tree's python/standoff/ finds build/share/standoff; an installed package carries its own
// share/standoff/).
const std::string& resourceDir();

// The path of a shipped file: $env_override when set and not empty, else resourceDir()/name.
// Empty when neither exists (callers name the file and the variable in their message).
std::string resourcePath(const std::string& name, const char* env_override);

}  // namespace standoff::common
