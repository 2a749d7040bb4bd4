#pragma once
// Whole-file reading that looks through gzip compression: SUMO writes .net.xml.gz as often as
// .net.xml, and a renamed file should still load, so compression is told by the magic bytes.
#include <string>

namespace standoff::sumo_net {

// True if the bytes start with the gzip magic number 1f 8b.
bool looksGzipped(const std::string& first_bytes);

// Returns the (decompressed) contents. Throws std::runtime_error naming the file if it is missing,
// a directory, unreadable or a corrupt gzip stream. `what` names the file's role in messages
// (e.g. "road network").
std::string readPossiblyGzippedFile(const std::string& path, const std::string& what);

}  // namespace standoff::sumo_net
