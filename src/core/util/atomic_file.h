// Outputs are never half-written: a writer fills a temporary file in the destination's folder
// (same extension, so format-by-extension libraries such as OpenImageIO still work), and only
// a complete file is renamed onto the destination. On any exception the temporary is removed
// and the destination is left as it was.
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
