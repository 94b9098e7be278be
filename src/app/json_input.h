// Reading JSON that tethersim wrote and a user may have edited or damaged (a
// run folder's scene.json and summary.json, a sweep folder's plan.json and
// error.json): every failure is an InputError naming the file and the key.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace tethersim {

using Json = nlohmann::ordered_json;

// The deepest nesting of objects and lists a JSON input may have.
constexpr int kMaxJsonDepth = 64;

// text parsed as JSON; a syntax error is an InputError at its line and
// column, nesting deeper than kMaxJsonDepth an InputError naming the file.
Json ParseJson(const std::string& text, const std::string& file);

// A value inside a parsed JSON document, with the file and the key path
// ("tethers[1].end.robot_index") that every error names. Accessors check the
// type and throw InputError ("<file>: <path>: must be a number (got a
// string)"); numbers must be finite.
class JsonIn {
 public:
  JsonIn(const Json& value, std::string file, std::string path = "");

  // A member of an object (the value must be an object and have it).
  JsonIn At(const std::string& key) const;
  // Whether the value is an object with that member.
  bool Has(const std::string& key) const;
  // An element of an array (Size() checks that the value is an array).
  JsonIn At(std::size_t i) const;
  std::size_t Size() const;

  bool IsNull() const { return v_->is_null(); }
  void RequireObject() const;
  double Number() const;
  // A finite number, or null (the writer's form of a value that was not finite).
  bool NumberOrNull(double* out) const;
  // A whole number in [lo, hi].
  long long Integer(long long lo, long long hi) const;
  std::string String() const;
  bool Bool() const;

  const Json& json() const { return *v_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  [[noreturn]] void Fail(const std::string& problem) const;

 private:
  std::string Got() const;
  const Json* v_;
  std::string file_, path_;
};

}  // namespace tethersim
