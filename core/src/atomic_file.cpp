#include "mmmsim/core/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "mmmsim/core/error.hpp"

namespace mmmsim {
namespace fs = std::filesystem;

void writeFileAtomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  // Built by appending: `"." + string` trips a false GCC 12 -Wrestrict warning.
  std::string name(1, '.');
  name += path.filename().string();
  name += ".tmp.XXXXXX";
  std::string pattern = (dir / name).string();
  const int fd = mkstemp(pattern.data());
  if (fd < 0) throw std::runtime_error("cannot create a temporary file next to " + path.string() + ": " + std::strerror(errno));
  ::close(fd);
  const fs::path tmp = pattern;
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error("cannot write " + tmp.string());
      write(out);
      out.flush();
      if (!out) throw std::runtime_error("write failed for " + path.string());
    }
    fs::permissions(tmp, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
    fs::rename(tmp, path);
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
}

void writeFileAtomically(const fs::path& path, const std::string& contents) {
  writeFileAtomically(path, [&](std::ostream& out) { out.write(contents.data(), static_cast<std::streamsize>(contents.size())); });
}

void ensureNotAnInput(const fs::path& output, const std::vector<fs::path>& inputs) {
  std::error_code ec;
  for (const fs::path& in : inputs) {
    const bool same = fs::exists(output, ec) ? fs::equivalent(output, in, ec)
                                             : fs::weakly_canonical(output, ec) == fs::weakly_canonical(in, ec);
    if (same) throw UsageError("refusing to overwrite the input " + in.string() + " with an output");
  }
}

void writeFilesAtomically(const std::vector<std::pair<fs::path, std::string>>& files) {
  std::vector<fs::path> written;
  try {
    for (const auto& [path, contents] : files) {
      if (path.empty()) continue;
      writeFileAtomically(path, contents);
      written.push_back(path);
    }
  } catch (...) {
    std::error_code ec;
    for (const fs::path& p : written) fs::remove(p, ec);  // all or none
    throw;
  }
}

std::string readWholeFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, 0, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path.string(), 0, 0, "read error");
  return std::move(buffer).str();
}

}  // namespace mmmsim
