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

// SUMO's typemap `file_name` (e.g. "osmPolyconvert.typ.xml"): under $SUMO_HOME/data/typemap when
// it is there, else the Debian package's /usr/share/sumo/data/typemap.
std::string sumoTypemapPath(const std::string& file_name);

// The line of a SUMO tool's log to quote on failure: its last "Error:" line, else its last
// non-blank line.
std::string lastErrorLine(const std::string& log_path);

// Runs a SUMO tool (netconvert, polyconvert) with its stdout and stderr into log_path and waits
// for it: "" when it exited with status 0, else how it ended ("exit status 1", "killed by
// signal 9"). Throws std::runtime_error with the reason when it cannot be started.
std::string runSumoTool(const std::vector<std::string>& args, const std::string& log_path);

// 64-bit FNV-1a of the bytes, as 16 lower-case hex digits.
std::string fnv1aHex(const std::string& bytes);

}  // namespace standoff::sumo_net
