#pragma once
// OpenStreetMap import: converts an .osm file to a SUMO network with netconvert, using the options
// of SUMO's osmBuild.py (passenger edges only, largest component, guessed signals/roundabouts).
#include <string>
#include <vector>

namespace standoff::sumo_net {

// Returns the path of the converted <cache_dir>/osm-<hash>.net.xml.gz, where <hash> is the FNV-1a
// hash of the OSM file's bytes, the options and the typemaps' bytes: a second call with the same
// content does not convert again. netconvert's output goes to <cache_dir>/osm-<hash>.log. The
// cache directory is created if needed. `extra_typemaps` are read after SUMO's default
// osmNetconvert typemap (netconvert -t default,extra...), so their types add to or replace the
// default ones, e.g. to keep highway=raceway for passenger cars. Throws std::runtime_error naming
// the file (and quoting netconvert's last error line) if the OSM file or a typemap is missing or
// netconvert fails or cannot be started.
std::string convertOsm(const std::string& osm_path, const std::string& cache_dir,
                       const std::vector<std::string>& extra_typemaps = {});

// 64-bit FNV-1a of the bytes, as 16 lower-case hex digits.
std::string fnv1aHex(const std::string& bytes);

}  // namespace standoff::sumo_net
