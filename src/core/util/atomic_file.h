// Outputs are never half-written: a writer fills a temporary file in the destination's folder
// (same extension, so format-by-extension libraries such as OpenImageIO still work), and only
// a complete file is renamed onto the destination. On any exception the temporary is removed
// and the destination is left as it was.
//
// A destination that exists and is not a regular file (a device such as /dev/stdout or
// /dev/full, a FIFO) cannot be renamed onto: the writer then fills a temporary file in the
// system temp folder, whose bytes are copied into the destination.
//
// Every failure is an InputError naming the path and the operating system's reason, taken
// from errno at the call that failed (a folder given as the output, a folder that does not
// exist or cannot be written, a full disk).
#pragma once

#include <functional>
#include <string>

namespace shadelab {

// Calls write(temporaryPath), then renames temporaryPath onto path. Throws InputError when the
// folder cannot be written; rethrows whatever write throws, after removing the temporary.
void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string& temporaryPath)>& write);

// Convenience for text outputs (JSON, HTML, Markdown, SVG).
void writeTextFileAtomically(const std::string& path, const std::string& contents);

}  // namespace shadelab
