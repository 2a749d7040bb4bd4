#pragma once
// OpenStreetMap import: converts an .osm file to a SUMO network with netconvert, using the options
// of SUMO's osmBuild.py (passenger edges only, largest component, guessed signals/roundabouts).
#include <string>

namespace standoff::sumo_net {

// Returns the path of the converted <cache_dir>/osm-<hash>.net.xml.gz, where <hash> is the FNV-1a
// hash of the OSM file's bytes: a second call with the same content does not convert again.
// netconvert's output goes to <cache_dir>/osm-<hash>.log. The cache directory is created if
// needed. Throws std::runtime_error naming the file (and quoting netconvert's last error line)
// if the OSM file is missing or netconvert fails or cannot be started.
std::string convertOsm(const std::string& osm_path, const std::string& cache_dir);

// 64-bit FNV-1a of the bytes, as 16 lower-case hex digits.
std::string fnv1aHex(const std::string& bytes);

}  // namespace standoff::sumo_net
