#include "src/core/scene/caselist.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "src/core/util/error.h"

namespace shadelab {
namespace {

constexpr const char* kVersionKey = "shadelab-corpus-version:";

bool validName(const std::string& s) {
  if (s.empty()) return false;
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (!std::isalnum(c) && c != '.' && c != '_' && c != '-') return false;
  }
  return true;
}

// "WxH" with 1 <= W, H <= 16384; false when malformed.
bool parseSize(const std::string& s, int& w, int& h) {
  const std::size_t x = s.find('x');
  if (x == std::string::npos || x == 0 || x + 1 == s.size()) return false;
  auto number = [](const std::string& t, int& out) {
    if (t.size() > 5) return false;
    for (const char c : t)
      if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    out = std::stoi(t);
    return out >= 1 && out <= 16384;
  };
  return number(s.substr(0, x), w) && number(s.substr(x + 1), h);
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

}  // namespace

Caselist parseCaselist(const std::string& text, const std::string& path) {
  Caselist list;
  list.path = path;
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::set<std::string> names;
  std::istringstream in(text);
  std::string raw;
  int lineNo = 0;
  bool sawVersion = false;
  while (std::getline(in, raw)) {
    ++lineNo;
    const std::string where = "line " + std::to_string(lineNo);
    const std::string line = trim(raw);
    if (line.empty()) continue;
    if (line[0] == '#') {
      const std::string body = trim(line.substr(1));
      if (body.rfind(kVersionKey, 0) == 0) {
        if (sawVersion)
          throw InputError(path, where, "a second corpus version line; a caselist states its version once");
        const std::string v = trim(body.substr(std::string(kVersionKey).size()));
        if (v.empty() || v.find_first_of(" \t") != std::string::npos)
          throw InputError(path, where,
                           "the corpus version line needs one word after '" + std::string(kVersionKey) + "'");
        list.corpusVersion = v;
        sawVersion = true;
      }
      continue;
    }
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string w; fields >> w;) f.push_back(w);
    if (f.size() != 4)
      throw InputError(
          path, where,
          "expected 4 fields 'NAME SCENE WIDTHxHEIGHT METHOD', found " + std::to_string(f.size()));
    SuiteCase c;
    c.name = f[0];
    c.scene = f[1];
    c.method = f[3];
    c.line = lineNo;
    if (!validName(c.name))
      throw InputError(path, where,
                       "case name '" + c.name + "' may hold only letters, digits, '.', '_' and '-'");
    if (!names.insert(c.name).second)
      throw InputError(path, where, "case '" + c.name + "' is listed twice; case names are unique");
    if (!parseSize(f[2], c.width, c.height))
      throw InputError(path, where, "size '" + f[2] + "' is not WIDTHxHEIGHT with each 1 to 16384");
    if (c.method != "flat" && c.method != "gouraud")
      throw InputError(path, where, "method '" + c.method + "' is not 'flat' or 'gouraud'");
    const std::filesystem::path scene(c.scene);
    c.scenePath = scene.is_absolute() || folder.empty() ? scene.string() : (folder / scene).string();
    list.cases.push_back(std::move(c));
  }
  return list;
}

Caselist readCaselist(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot read the caselist (does the file exist?)");
  std::ostringstream text;
  text << in.rdbuf();
  return parseCaselist(text.str(), path);
}

std::string caselistLine(const SuiteCase& c) {
  return c.name + " " + c.scene + " " + std::to_string(c.width) + "x" + std::to_string(c.height) + " " +
         c.method;
}

std::string formatCaselist(const std::vector<SuiteCase>& cases, const std::string& corpusVersion) {
  std::string out = "# shadelab caselist: NAME SCENE WIDTHxHEIGHT METHOD (docs/SUITE.md)\n";
  if (!corpusVersion.empty()) out += "# " + std::string(kVersionKey) + " " + corpusVersion + "\n";
  for (const SuiteCase& c : cases) out += caselistLine(c) + "\n";
  return out;
}

}  // namespace shadelab
