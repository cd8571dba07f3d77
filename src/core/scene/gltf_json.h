// A path-aware, validating view of the glTF JSON document, for the loader only.
//
// Every read names its JSON path (`nodes[3].extensions.SHADELAB_fixed_function.surface.radius`),
// so a value that breaks the contract becomes an InputError with the file, that path and what
// to write instead. Numbers are always checked finite. An absent key gives an absent node
// whose `...Or(default)` reads return the default; reading a required value from an absent
// node fails with "missing".
//
// What this does not do: know anything about glTF semantics (the loader's files do:
// gltf_loader_state.h), or
// recurse over arbitrary JSON (depth is bounded when the document is parsed).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace shadelab::gltf {

using Json = nlohmann::json;

class JsonNode {
 public:
  JsonNode(const Json* value, std::string path, const std::string* file)
      : value_(value), path_(std::move(path)), file_(file) {}

  bool present() const { return value_ != nullptr; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }
  const Json* raw() const { return value_; }

  // Children. A missing key (or a node that is not an object) gives an absent node; type
  // errors are reported by the typed reads below, with the child's path.
  JsonNode operator[](const std::string& key) const;
  JsonNode operator[](std::size_t i) const;
  bool has(const std::string& key) const;

  [[noreturn]] void fail(const std::string& what) const;

  bool isObject() const { return value_ && value_->is_object(); }
  bool isArray() const { return value_ && value_->is_array(); }
  // Fails unless absent or an object.
  void expectObjectIfPresent() const;
  void expectObject() const;
  // Number of elements; fails unless an array (absent: 0).
  std::size_t arraySizeIfPresent() const;

  double number() const;
  double numberOr(double fallback) const { return present() ? number() : fallback; }
  // A finite number in [lo, hi], with `rule` saying so in the message ("a positive number").
  double numberIn(double lo, double hi, const char* rule) const;
  double positive() const;  // > 0
  bool boolean() const;
  bool booleanOr(bool fallback) const { return present() ? boolean() : fallback; }
  std::string string() const;
  std::string stringOr(const std::string& fallback) const { return present() ? string() : fallback; }
  // A non-negative integer (JSON integer, or a number with no fraction) up to `max`.
  std::uint64_t unsignedInteger(std::uint64_t max = (std::uint64_t(1) << 53)) const;
  // An index into an array of `count` elements named `arrayName` ("accessors").
  std::size_t index(std::size_t count, const char* arrayName) const;
  // One of `names`; returns its position. The message lists the allowed values.
  int enumeration(std::initializer_list<const char*> names) const;

  // Arrays of exactly N finite numbers.
  glm::dvec2 vec2() const;
  glm::dvec3 vec3() const;
  glm::dvec4 vec4() const;
  glm::dvec2 vec2Or(const glm::dvec2& f) const { return present() ? vec2() : f; }
  glm::dvec3 vec3Or(const glm::dvec3& f) const { return present() ? vec3() : f; }
  glm::dvec4 vec4Or(const glm::dvec4& f) const { return present() ? vec4() : f; }
  std::vector<double> numbers(std::size_t n) const;

  // Appends one warning naming keys of this object that are not in `known` (a likely typo).
  void warnUnknownKeys(std::initializer_list<const char*> known, std::vector<std::string>& warnings) const;

 private:
  const Json* value_;
  std::string path_;
  const std::string* file_;
};

// A short description of a JSON value's type for messages ("a string", "an array").
std::string jsonTypeName(const Json& value);

}  // namespace shadelab::gltf
