#pragma once
// Writing outputs so that nothing is ever half-written and no input is overwritten.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace mmmsim {

/// Writes a file through a temporary file in the same folder, then renames it into place;
/// on any error the temporary is removed and the target is left as it was. Throws
/// std::runtime_error naming the path on I/O failure.
void writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);
void writeFileAtomically(const std::filesystem::path& path, const std::string& contents);

/// Writes several files, each atomically; when one fails, those already written are removed
/// again (all or none), then the error is rethrown. Pairs of (path, contents); empty paths are skipped.
void writeFilesAtomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

/// Throws UsageError when `output` is the same file as any of `inputs` (by path or by inode).
void ensureNotAnInput(const std::filesystem::path& output, const std::vector<std::filesystem::path>& inputs);

/// Reads a whole file; throws InputError naming it when it cannot be opened or read.
std::string readWholeFile(const std::filesystem::path& path);

}  // namespace mmmsim
