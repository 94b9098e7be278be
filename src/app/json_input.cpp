#include "json_input.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tethersim/scenario/input_error.h"

namespace tethersim {

Json ParseJson(const std::string& text, const std::string& file) {
  // Deeper nesting than tethersim writes (4 levels) is refused as it is read:
  // a document nested a million deep would exhaust the stack when destroyed.
  const auto depth_limit = [&](int depth, Json::parse_event_t event, Json&) {
    if ((event == Json::parse_event_t::object_start || event == Json::parse_event_t::array_start) && depth >= kMaxJsonDepth)
      throw InputError(Origin{file, 0, 0}, "", "nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    return true;
  };
  try {
    return Json::parse(text, depth_limit);
  } catch (const Json::parse_error& e) {
    const std::size_t at = std::min(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const std::size_t nl = at == 0 ? std::string::npos : text.rfind('\n', at - 1);
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    const int col = 1 + static_cast<int>(at - (nl == std::string::npos ? 0 : nl + 1));
    std::string why = e.what();
    const auto colon = why.find(": ", why.find("parse error"));
    if (colon != std::string::npos && why.find("parse error") != std::string::npos) why = why.substr(colon + 2);
    throw InputError(Origin{file, line, col}, "", "invalid JSON: " + why);
  } catch (const Json::out_of_range& e) {
    throw InputError(Origin{file, 0, 0}, "", e.id == 406 ? "invalid JSON: a number is too large for a double"
                                                         : std::string("invalid JSON: ") + e.what());
  } catch (const Json::exception& e) {
    throw InputError(Origin{file, 0, 0}, "", std::string("invalid JSON: ") + e.what());
  }
}

JsonIn::JsonIn(const Json& value, std::string file, std::string path)
    : v_(&value), file_(std::move(file)), path_(std::move(path)) {}

void JsonIn::Fail(const std::string& problem) const {
  throw InputError(Origin{file_, 0, 0}, path_.empty() ? "(the whole file)" : path_, problem);
}

std::string JsonIn::Got() const {
  if (v_->is_number()) return "a number";
  return std::string(v_->is_object() ? "an " : "a ") + v_->type_name();
}

void JsonIn::RequireObject() const {
  if (!v_->is_object()) Fail("must be an object of keys (got " + Got() + ")");
}

bool JsonIn::Has(const std::string& key) const { return v_->is_object() && v_->contains(key); }

JsonIn JsonIn::At(const std::string& key) const {
  RequireObject();
  const std::string sub = path_.empty() ? key : path_ + "." + key;
  const auto it = v_->find(key);
  if (it == v_->end()) JsonIn(*v_, file_, sub).Fail("is missing");
  return JsonIn(*it, file_, sub);
}

std::size_t JsonIn::Size() const {
  if (!v_->is_array()) Fail("must be a list (got " + Got() + ")");
  return v_->size();
}

JsonIn JsonIn::At(std::size_t i) const {
  if (i >= Size()) Fail("has no item " + std::to_string(i));
  return JsonIn((*v_)[i], file_, path_ + "[" + std::to_string(i) + "]");
}

double JsonIn::Number() const {
  if (!v_->is_number()) Fail("must be a number (got " + Got() + ")");
  const double v = v_->get<double>();
  if (!std::isfinite(v)) Fail("must be a finite number");
  return v;
}

bool JsonIn::NumberOrNull(double* out) const {
  if (v_->is_null()) return false;
  if (!v_->is_number()) Fail("must be a number or null (got " + Got() + ")");
  *out = Number();
  return true;
}

long long JsonIn::Integer(long long lo, long long hi) const {
  const double v = Number();
  if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi))
    Fail("must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
  return static_cast<long long>(v);
}

std::string JsonIn::String() const {
  if (!v_->is_string()) Fail("must be a string (got " + Got() + ")");
  return v_->get<std::string>();
}

bool JsonIn::Bool() const {
  if (!v_->is_boolean()) Fail("must be true or false (got " + Got() + ")");
  return v_->get<bool>();
}

}  // namespace tethersim
