// Files appear whole or not at all: everything capture writes goes to a temporary name in the same
// folder and is renamed into place once complete.
#pragma once

#include <string>

namespace stuntman::capture {

// "DIR/.NAME.tmp-PID": hidden, in the same folder (so the rename is atomic), unique per process.
std::string temporaryPath(const std::string& path);
// Renames `temporary` to `path`. Throws stuntman::Error (and removes `temporary`) on failure.
void commitFile(const std::string& temporary, const std::string& path);
// Writes `contents` to a temporary file and commits it. Throws stuntman::Error on failure.
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace stuntman::capture
