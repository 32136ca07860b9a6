#pragma once
// The items of a batch: files from a list or a folder, the shard an item belongs to (a stable
// hash of its path as listed, so shards do not depend on listing order or on the machine), and
// the content hash that decides whether a result is still valid on a rerun.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace mmmsim::batch {

struct Item {
  std::string input;           ///< as listed (a --list line, or the path relative to --dir): the item's identity
  std::filesystem::path path;  ///< where the file is
  std::string key;             ///< file-name-safe and unique: the stem of the item's outputs in OUT
};

/// One path per line; empty lines and lines starting with '#' are skipped; relative paths are
/// relative to the list file's folder. Duplicates are dropped (first kept). InputError when the
/// list cannot be read.
std::vector<Item> itemsFromList(const std::filesystem::path& list_file);

/// Every regular file under `dir` (recursively, hidden files and folders skipped), sorted by
/// relative path. InputError when `dir` is not a folder.
std::vector<Item> itemsFromDir(const std::filesystem::path& dir);

/// 64-bit FNV-1a: stable across runs, machines and builds (not cryptographic).
std::uint64_t stableHash(std::string_view bytes);

/// "fnv1a64:<16 hex digits>" of the file's bytes; InputError naming the file when it cannot be read.
std::string contentHash(const std::filesystem::path& path);

/// Shard I of N (0 ≤ I < N).
struct Shard {
  int index = 0, count = 1;
  bool contains(const Item& item) const { return static_cast<int>(stableHash(item.input) % static_cast<std::uint64_t>(count)) == index; }
  std::string name() const { return std::to_string(index) + "-of-" + std::to_string(count); }
};

/// "I/N"; UsageError unless 0 ≤ I < N.
Shard parseShard(const std::string& text);

/// The items of `shard`, in their listed order.
std::vector<Item> itemsOfShard(const std::vector<Item>& items, const Shard& shard);

}  // namespace mmmsim::batch
