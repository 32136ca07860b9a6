#include "mmmsim/batch/result_log.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace mmmsim::batch {
namespace fs = std::filesystem;
namespace {

std::string field(const nlohmann::ordered_json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

std::vector<nlohmann::ordered_json> readResultLines(const fs::path& path) {
  std::vector<nlohmann::ordered_json> lines;
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t start = 0;
  for (size_t nl = text.find('\n'); nl != std::string::npos; start = nl + 1, nl = text.find('\n', start)) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(text.begin() + static_cast<long>(start), text.begin() + static_cast<long>(nl), nullptr, false);
    if (j.is_object()) lines.push_back(std::move(j));
  }
  return lines;
}

ResultLog::ResultLog(fs::path path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path_.string() + ": " + std::strerror(errno));
  // A killed writer may have left a line without its newline: cut it, it was never a result.
  const off_t size = ::lseek(fd_, 0, SEEK_END);
  off_t keep = size;
  char c = 0;
  while (keep > 0 && ::pread(fd_, &c, 1, keep - 1) == 1 && c != '\n') --keep;
  if (keep != size && ::ftruncate(fd_, keep) != 0) throw std::runtime_error("cannot repair " + path_.string() + ": " + std::strerror(errno));
  for (const nlohmann::ordered_json& j : readResultLines(path_)) ++counts_[{field(j, "input"), field(j, "content_hash"), field(j, "options_hash")}];
}

ResultLog::~ResultLog() {
  if (fd_ >= 0) ::close(fd_);
}

int ResultLog::count(const std::string& input, const std::string& content_hash, const std::string& options_hash) const {
  std::lock_guard lock(mutex_);
  const auto it = counts_.find({input, content_hash, options_hash});
  return it == counts_.end() ? 0 : it->second;
}

void ResultLog::append(const nlohmann::ordered_json& line) {
  const std::string text = line.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
  std::lock_guard lock(mutex_);
  size_t done = 0;
  while (done < text.size()) {  // one write(2) in practice; the loop only covers a short write
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("cannot append to " + path_.string() + ": " + std::strerror(errno));
    done += static_cast<size_t>(n);
  }
  ++counts_[{field(line, "input"), field(line, "content_hash"), field(line, "options_hash")}];
}

}  // namespace mmmsim::batch
