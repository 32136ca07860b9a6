#include "mmmsim/batch/items.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::batch {
namespace fs = std::filesystem;
namespace {

std::string keyOf(const std::string& input) {
  std::string key;
  for (char c : input) key += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.') ? c : '_';
  if (key.size() > 80) key = key.substr(key.size() - 80);  // keep the file name's end: it names the motion
  while (!key.empty() && key.front() == '.') key.erase(0, 1);  // never a hidden file
  return fmt::format("{}-{:08x}", key, static_cast<std::uint32_t>(stableHash(input)));
}

}  // namespace

std::uint64_t stableHash(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

std::string contentHash(const fs::path& path) { return fmt::format("fnv1a64:{:016x}", stableHash(readWholeFile(path))); }

std::vector<Item> itemsFromList(const fs::path& list_file) {
  std::ifstream in(list_file);
  if (!in) throw InputError(list_file.string() + ": cannot read the item list");
  const fs::path base = list_file.parent_path();
  std::vector<Item> items;
  std::set<std::string> seen;
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
    const size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == '#') continue;
    line.erase(0, start);
    if (!seen.insert(line).second) continue;
    const fs::path p = line;
    items.push_back({line, p.is_absolute() ? p : base / p, keyOf(line)});
  }
  return items;
}

std::vector<Item> itemsFromDir(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string() + ": not a folder");
  std::vector<Item> items;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (!name.empty() && name[0] == '.') {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file()) continue;
    const std::string input = it->path().lexically_relative(dir).generic_string();
    items.push_back({input, it->path(), keyOf(input)});
  }
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.input < b.input; });
  return items;
}

Shard parseShard(const std::string& text) {
  Shard s;
  char slash = 0;
  size_t used = 0;
  try {
    const size_t at = text.find('/');
    if (at == std::string::npos) throw std::invalid_argument("no /");
    s.index = std::stoi(text.substr(0, at), &used);
    slash = '/';
    s.count = std::stoi(text.substr(at + 1), &used);
    if (at + 1 + used != text.size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    slash = 0;
  }
  if (slash != '/' || s.count < 1 || s.index < 0 || s.index >= s.count)
    throw UsageError("--shard must be I/N with 0 ≤ I < N (e.g. 0/4), not '" + text + "'");
  return s;
}

std::vector<Item> itemsOfShard(const std::vector<Item>& items, const Shard& shard) {
  std::vector<Item> out;
  for (const Item& i : items)
    if (shard.contains(i)) out.push_back(i);
  return out;
}

}  // namespace mmmsim::batch
