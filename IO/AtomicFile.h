#pragma once
// Crash-safe file replacement: readers see either the old or the new content, never a partial file.
#include <string>

namespace dpm {

// Writes `content` to path + ".tmp", flushes and fsyncs it, then renames it over `path`.
// Throws std::runtime_error naming the path on any failure; the tmp file is removed in that case.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace dpm

namespace dpm {
// Copies `from` to `to` through `to + ".tmp"` and a rename, so `to` is never half written.
void copyFileAtomically(const std::string& from, const std::string& to);
}  // namespace dpm
