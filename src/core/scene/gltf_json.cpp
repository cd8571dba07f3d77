#include "src/core/scene/gltf_json.h"

#include <cmath>

#include "src/core/util/error.h"

namespace shadelab::gltf {

std::string jsonTypeName(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

JsonNode JsonNode::operator[](const std::string& key) const {
  std::string p = path_.empty() ? key : path_ + "." + key;
  if (!value_ || !value_->is_object()) return JsonNode(nullptr, std::move(p), file_);
  auto it = value_->find(key);
  return JsonNode(it == value_->end() ? nullptr : &*it, std::move(p), file_);
}

JsonNode JsonNode::operator[](std::size_t i) const {
  std::string p = path_ + "[" + std::to_string(i) + "]";
  if (!value_ || !value_->is_array() || i >= value_->size()) return JsonNode(nullptr, std::move(p), file_);
  return JsonNode(&(*value_)[i], std::move(p), file_);
}

bool JsonNode::has(const std::string& key) const {
  return value_ && value_->is_object() && value_->contains(key);
}

void JsonNode::fail(const std::string& what) const {
  throw InputError(*file_, path_, what);
}

void JsonNode::expectObjectIfPresent() const {
  if (value_ && !value_->is_object()) fail("must be an object, not " + jsonTypeName(*value_));
}

void JsonNode::expectObject() const {
  if (!value_) fail("missing; it must be an object");
  expectObjectIfPresent();
}

std::size_t JsonNode::arraySizeIfPresent() const {
  if (!value_) return 0;
  if (!value_->is_array()) fail("must be an array, not " + jsonTypeName(*value_));
  return value_->size();
}

double JsonNode::number() const {
  if (!value_) fail("missing; a number is required");
  if (!value_->is_number()) fail("must be a number, not " + jsonTypeName(*value_));
  const double d = value_->get<double>();
  if (!std::isfinite(d)) fail("must be a finite number");
  return d;
}

double JsonNode::numberIn(double lo, double hi, const char* rule) const {
  const double d = number();
  if (!(d >= lo && d <= hi)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", d);
    fail(std::string("is ") + buf + "; it must be " + rule);
  }
  return d;
}

double JsonNode::positive() const {
  const double d = number();
  if (!(d > 0.0)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", d);
    fail(std::string("is ") + buf + "; it must be a positive number");
  }
  return d;
}

bool JsonNode::boolean() const {
  if (!value_) fail("missing; true or false is required");
  if (!value_->is_boolean()) fail("must be true or false, not " + jsonTypeName(*value_));
  return value_->get<bool>();
}

std::string JsonNode::string() const {
  if (!value_) fail("missing; a string is required");
  if (!value_->is_string()) fail("must be a string, not " + jsonTypeName(*value_));
  return value_->get<std::string>();
}

std::uint64_t JsonNode::unsignedInteger(std::uint64_t max) const {
  if (!value_) fail("missing; a non-negative integer is required");
  if (value_->is_number_unsigned()) {
    const std::uint64_t u = value_->get<std::uint64_t>();
    if (u > max) fail("is " + std::to_string(u) + "; at most " + std::to_string(max) + " is allowed");
    return u;
  }
  if (value_->is_number_integer()) {
    const std::int64_t i = value_->get<std::int64_t>();
    if (i < 0) fail("is " + std::to_string(i) + "; it must be a non-negative integer");
    if (std::uint64_t(i) > max)
      fail("is " + std::to_string(i) + "; at most " + std::to_string(max) + " is allowed");
    return std::uint64_t(i);
  }
  if (value_->is_number_float()) {
    const double d = value_->get<double>();
    if (std::isfinite(d) && d >= 0.0 && d <= double(max) && d == std::floor(d)) return std::uint64_t(d);
    fail("must be a non-negative integer (at most " + std::to_string(max) + ")");
  }
  fail("must be a non-negative integer, not " + jsonTypeName(*value_));
}

std::size_t JsonNode::index(std::size_t count, const char* arrayName) const {
  if (!value_) fail(std::string("missing; an index into ") + arrayName + " is required");
  if (!value_->is_number())
    fail(std::string("must be an index into ") + arrayName + ", not " + jsonTypeName(*value_));
  bool ok = false;
  std::uint64_t u = 0;
  if (value_->is_number_unsigned()) {
    u = value_->get<std::uint64_t>();
    ok = true;
  } else if (value_->is_number_integer()) {
    const std::int64_t i = value_->get<std::int64_t>();
    ok = i >= 0;
    u = ok ? std::uint64_t(i) : 0;
  } else {
    const double d = value_->get<double>();
    ok = std::isfinite(d) && d >= 0.0 && d < 9e15 && d == std::floor(d);
    u = ok ? std::uint64_t(d) : 0;
  }
  if (!ok || u >= count) {
    const std::string shown = value_->dump();
    if (count == 0) fail("is " + shown + ", but the file has no " + arrayName);
    fail("is " + shown + ", but " + arrayName + " has " + std::to_string(count) + " entries (valid: 0 to " +
         std::to_string(count - 1) + ")");
  }
  return std::size_t(u);
}

int JsonNode::enumeration(std::initializer_list<const char*> names) const {
  std::string allowed;
  for (const char* n : names) allowed += (allowed.empty() ? "\"" : ", \"") + std::string(n) + "\"";
  if (!value_) fail("missing; allowed values: " + allowed);
  if (!value_->is_string())
    fail("must be a string, not " + jsonTypeName(*value_) + "; allowed values: " + allowed);
  const std::string s = value_->get<std::string>();
  int i = 0;
  for (const char* n : names) {
    if (s == n) return i;
    ++i;
  }
  fail("\"" + s + "\" is not allowed; allowed values: " + allowed);
}

std::vector<double> JsonNode::numbers(std::size_t n) const {
  if (!value_) fail("missing; an array of " + std::to_string(n) + " numbers is required");
  if (!value_->is_array() || value_->size() != n)
    fail("must be an array of " + std::to_string(n) + " numbers, not " +
         (value_->is_array() ? "an array of " + std::to_string(value_->size()) + " values"
                             : jsonTypeName(*value_)));
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = (*this)[i].number();
  return out;
}

glm::dvec2 JsonNode::vec2() const {
  const auto v = numbers(2);
  return {v[0], v[1]};
}
glm::dvec3 JsonNode::vec3() const {
  const auto v = numbers(3);
  return {v[0], v[1], v[2]};
}
glm::dvec4 JsonNode::vec4() const {
  const auto v = numbers(4);
  return {v[0], v[1], v[2], v[3]};
}

void JsonNode::warnUnknownKeys(std::initializer_list<const char*> known,
                               std::vector<std::string>& warnings) const {
  if (!isObject()) return;
  std::string unknown;
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    bool found = false;
    for (const char* k : known) found = found || it.key() == k;
    if (!found) unknown += (unknown.empty() ? "'" : ", '") + it.key() + "'";
  }
  if (unknown.empty()) return;
  std::string allowed;
  for (const char* k : known) allowed += (allowed.empty() ? "" : ", ") + std::string(k);
  warnings.push_back(*file_ + ": " + path_ + ": unknown key(s) " + unknown +
                     " ignored (known keys: " + allowed + ")");
}

}  // namespace shadelab::gltf
