// A caselist: the list of cases of a conformance suite (docs/SUITE.md), as `shadelab suite
// generate` writes it, `shadelab suite run` and `shadelab-gl --caselist` read it.
//
// The file is UTF-8 text, one case per line, fields separated by spaces or tabs:
//
//     # shadelab-corpus-version: 1
//     light.spot.exp20.cutoff25.twoside  cases/light.spot.exp20.cutoff25.twoside.gltf  128x128  gouraud
//
//  * NAME: the case's name, unique in the list, of letters, digits and `.`, `_`, `-` (deqp's
//    dotted names: the name says what the case sets). It names the case's image, NAME.png.
//  * SCENE: the scene file (.gltf, .glb, docs/SCENE_FORMAT.md), relative to the caselist's
//    folder unless absolute; it may not contain spaces.
//  * WIDTHxHEIGHT: the image size, each 1 to 16384.
//  * METHOD: `flat` or `gouraud`, the GL shade model the renderer draws with (and verify judges).
//
// Blank lines and lines whose first non-blank character is `#` are comments, except
// `# shadelab-corpus-version: V`, which states the corpus version (at most one such line).
//
// What it does not do: check that the scene files exist or load (the runner reports a case
// whose scene is bad as that case's failure, not the list's).
#pragma once

#include <string>
#include <vector>

namespace shadelab {

struct SuiteCase {
  std::string name;
  std::string scene;      // as written in the list
  std::string scenePath;  // resolved against the list's folder
  int width = 0, height = 0;
  std::string method;  // "flat" | "gouraud"
  int line = 0;        // 1-based line in the list, for messages
};

struct Caselist {
  std::string path;           // the file read ("" for text parsed from memory)
  std::string corpusVersion;  // "" when the list does not say
  std::vector<SuiteCase> cases;
};

// Parses caselist text; `path` names it in errors and is the folder scene paths resolve
// against. Throws InputError (file, "line N", what is wrong and how to fix it) on a malformed
// line, a bad size or method, a repeated name, or a second version line.
Caselist parseCaselist(const std::string& text, const std::string& path);
// Reads and parses the file; InputError when it cannot be read.
Caselist readCaselist(const std::string& path);

// The line parseCaselist reads back as `c` (SCENE as c.scene), without a newline.
std::string caselistLine(const SuiteCase& c);
// A whole list: a header comment, the version line when `corpusVersion` is not empty, and one
// line per case, in order; ends with a newline.
std::string formatCaselist(const std::vector<SuiteCase>& cases, const std::string& corpusVersion);

}  // namespace shadelab
