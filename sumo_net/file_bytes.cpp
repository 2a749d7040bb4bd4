#include "sumo_net/file_bytes.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <zlib.h>

namespace standoff::sumo_net {
namespace {

std::runtime_error fileError(const std::string& what, const std::string& path,
                             const std::string& problem) {
  return std::runtime_error(what + " '" + path + "': " + problem);
}

std::string readGzipped(const std::string& path, const std::string& what) {
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr)
    throw fileError(what, path, "cannot be opened: " + std::string(std::strerror(errno)));
  std::string contents;
  char buffer[1 << 16];
  for (;;) {
    const int n = gzread(file, buffer, sizeof buffer);
    if (n > 0) {
      contents.append(buffer, static_cast<size_t>(n));
      continue;
    }
    if (n < 0) {
      int code = Z_OK;
      const std::string message = gzerror(file, &code);
      gzclose(file);
      throw fileError(what, path, "corrupt gzip data (" + message + ")");
    }
    break;
  }
  gzclose(file);
  return contents;
}

}  // namespace

bool looksGzipped(const std::string& first_bytes) {
  return first_bytes.size() >= 2 && static_cast<unsigned char>(first_bytes[0]) == 0x1f &&
         static_cast<unsigned char>(first_bytes[1]) == 0x8b;
}

std::string readPossiblyGzippedFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw fileError(what, path, "file does not exist");
  if (std::filesystem::is_directory(status)) throw fileError(what, path, "is a directory");

  std::ifstream in(path, std::ios::binary);
  if (!in) throw fileError(what, path, "cannot be opened: " + std::string(std::strerror(errno)));
  // Block reads into a buffer sized once: a character-by-character istreambuf_iterator copy
  // spent a tenth of a 26 MB network's parse growing the string. The size is only a hint.
  std::string contents;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec) contents.reserve(static_cast<size_t>(size));
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    contents.append(buffer, static_cast<size_t>(in.gcount()));
    // A gzipped file is read again through zlib: stop copying its compressed bytes.
    if (contents.size() >= 2 && looksGzipped(contents)) return readGzipped(path, what);
  }
  if (in.bad()) throw fileError(what, path, "read error: " + std::string(std::strerror(errno)));
  return contents;
}

}  // namespace standoff::sumo_net
