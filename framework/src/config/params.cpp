#include <demir/config/params.hpp>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <sstream>
#include <unordered_map>

namespace demir {

namespace {

SourceLocation mark_of(const YAML::Node& n, const std::string& file) {
  if (!n.IsDefined()) return {file, 0, 0};
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

const char* type_name(const YAML::Node& n) {
  if (!n.IsDefined()) return "nothing";  // Type() of a missing key's node would throw
  switch (n.Type()) {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    default: return "nothing";
  }
}

std::string unit_suffix(const char* unit) { return (unit && *unit) ? std::string(" (") + unit + ")" : std::string(); }

}  // namespace

struct Params::Memo {
  std::mutex lock;
  std::unordered_map<std::string, std::optional<double>> numbers;  // nullopt: absent or null
  std::unordered_map<std::string, std::optional<Vec2>> points;
};

Params::Params(YAML::Node node, std::string file) : node_(std::move(node)), file_(std::move(file)) {
  if (node_.IsMap()) memo_ = std::make_shared<Memo>();
}

bool Params::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }
bool Params::empty() const { return !node_.IsDefined() || node_.IsNull() || (node_.size() == 0 && !node_.IsScalar()); }
bool Params::is_map() const { return node_.IsMap(); }
bool Params::is_sequence() const { return node_.IsSequence(); }
const char* Params::kind() const { return type_name(node_); }
std::size_t Params::size() const { return (node_.IsMap() || node_.IsSequence()) ? node_.size() : 0; }

YAML::Node Params::value(const std::string& key) const {
  if (!node_.IsDefined() || node_.IsNull()) return YAML::Node(YAML::NodeType::Undefined);
  if (!node_.IsMap()) fail("expected a mapping with key '" + key + "', found " + type_name(node_));
  const YAML::Node& self = node_;  // const lookup never inserts
  return self[key];
}

SourceLocation Params::location() const { return mark_of(node_, file_); }
SourceLocation Params::location(const std::string& key) const {
  if (node_.IsMap()) {
    const YAML::Node& self = node_;
    const YAML::Node v = self[key];
    if (v.IsDefined()) return mark_of(v, file_);
  }
  return location();
}

void Params::fail(const std::string& key, const std::string& message) const {
  throw InputError(location(key), message);
}
void Params::fail(const std::string& message) const { throw InputError(location(), message); }

static double to_number(const YAML::Node& v, const Params& p, const std::string& key, const char* unit,
                        bool allow_negative) {
  double x = 0;
  if (!v.IsScalar() || !YAML::convert<double>::decode(v, x))
    p.fail(key, "'" + key + "': expected a number" + unit_suffix(unit) + ", found " +
                    (v.IsScalar() ? "'" + v.Scalar() + "'" : std::string(type_name(v))));
  if (!std::isfinite(x)) p.fail(key, "'" + key + "': expected a finite number" + unit_suffix(unit) + ", found " + v.Scalar());
  if (!allow_negative && x < 0)
    p.fail(key, "'" + key + "': expected a non-negative number" + unit_suffix(unit) + ", found " + v.Scalar());
  return x;
}

double Params::number(const std::string& key, double fallback, const char* unit, bool allow_negative) const {
  if (memo_) {
    const std::lock_guard<std::mutex> g(memo_->lock);
    if (const auto it = memo_->numbers.find(key); it != memo_->numbers.end()) {
      if (!it->second) return fallback;
      if (allow_negative || *it->second >= 0) return *it->second;  // else: fail below, with its message
    }
  }
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) {
    if (memo_) {
      const std::lock_guard<std::mutex> g(memo_->lock);
      memo_->numbers.emplace(key, std::nullopt);
    }
    return fallback;
  }
  const double x = to_number(v, *this, key, unit, true);  // throws for what is not a finite number
  if (memo_) {
    const std::lock_guard<std::mutex> g(memo_->lock);
    memo_->numbers.emplace(key, x);
  }
  return allow_negative ? x : to_number(v, *this, key, unit, false);
}

double Params::required_number(const std::string& key, const char* unit, bool allow_negative) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) fail("missing required field '" + key + "': expected a number" + unit_suffix(unit));
  return to_number(v, *this, key, unit, allow_negative);
}

static long to_integer(const YAML::Node& v, const Params& p, const std::string& key) {
  long x = 0;
  if (!v.IsScalar() || !YAML::convert<long>::decode(v, x))
    p.fail(key, "'" + key + "': expected an integer, found " +
                    (v.IsScalar() ? "'" + v.Scalar() + "'" : std::string(type_name(v))));
  return x;
}

long Params::integer(const std::string& key, long fallback) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) return fallback;
  return to_integer(v, *this, key);
}
long Params::required_integer(const std::string& key) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) fail("missing required field '" + key + "': expected an integer");
  return to_integer(v, *this, key);
}

std::string Params::string(const std::string& key, const std::string& fallback) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) return fallback;
  if (!v.IsScalar()) fail(key, "'" + key + "': expected a string, found " + type_name(v));
  return v.Scalar();
}
std::string Params::required_string(const std::string& key) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) fail("missing required field '" + key + "': expected a string");
  if (!v.IsScalar()) fail(key, "'" + key + "': expected a string, found " + type_name(v));
  return v.Scalar();
}

bool Params::boolean(const std::string& key, bool fallback) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) return fallback;
  bool b = false;
  if (!v.IsScalar() || !YAML::convert<bool>::decode(v, b))
    fail(key, "'" + key + "': expected true or false, found " + (v.IsScalar() ? "'" + v.Scalar() + "'" : std::string(type_name(v))));
  return b;
}

std::vector<std::string> Params::strings(const std::string& key) const {
  const YAML::Node v = value(key);
  std::vector<std::string> out;
  if (!v.IsDefined() || v.IsNull()) return out;
  if (v.IsScalar()) return {v.Scalar()};
  if (!v.IsSequence()) fail(key, "'" + key + "': expected a string or a list of strings, found " + type_name(v));
  for (const auto& e : v) {
    if (!e.IsScalar()) throw InputError(mark_of(e, file_), "'" + key + "': expected a string, found " + type_name(e));
    out.push_back(e.Scalar());
  }
  return out;
}

static Vec2 to_vec2(const YAML::Node& v, const std::string& file, const std::string& what) {
  if (!v.IsSequence() || v.size() != 2)
    throw InputError(mark_of(v, file), what + ": expected [x, y] in metres, found " + type_name(v));
  Vec2 out;
  for (int i = 0; i < 2; ++i) {
    double x = 0;
    if (!v[i].IsScalar() || !YAML::convert<double>::decode(v[i], x) || !std::isfinite(x))
      throw InputError(mark_of(v[i], file), what + ": expected a finite number (m)");
    out[i] = x;
  }
  return out;
}

std::optional<Vec2> Params::vec2(const std::string& key) const {
  if (memo_) {
    const std::lock_guard<std::mutex> g(memo_->lock);
    if (const auto it = memo_->points.find(key); it != memo_->points.end()) return it->second;
  }
  const YAML::Node v = value(key);
  std::optional<Vec2> p;
  if (v.IsDefined() && !v.IsNull()) p = to_vec2(v, file_, "'" + key + "'");  // throws when malformed
  if (memo_) {
    const std::lock_guard<std::mutex> g(memo_->lock);
    memo_->points.emplace(key, p);
  }
  return p;
}
Vec2 Params::required_vec2(const std::string& key) const {
  auto v = vec2(key);
  if (!v) fail("missing required field '" + key + "': expected [x, y] in metres");
  return *v;
}

Params Params::child(const std::string& key) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined()) return Params(YAML::Node(YAML::NodeType::Undefined), file_);
  return Params(v, file_);
}
Params Params::at(std::size_t index) const {
  if (!node_.IsSequence() || index >= node_.size()) fail("expected a list with at least " + std::to_string(index + 1) + " elements");
  return Params(node_[index], file_);
}
std::vector<std::string> Params::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

double Params::as_number(const char* unit, bool allow_negative) const {
  double x = 0;
  if (!node_.IsScalar() || !YAML::convert<double>::decode(node_, x))
    fail(std::string("expected a number") + unit_suffix(unit) + ", found " + type_name(node_));
  if (!std::isfinite(x)) fail(std::string("expected a finite number") + unit_suffix(unit));
  if (!allow_negative && x < 0) fail(std::string("expected a non-negative number") + unit_suffix(unit));
  return x;
}
std::string Params::as_string() const {
  if (!node_.IsScalar()) fail(std::string("expected a string, found ") + type_name(node_));
  return node_.Scalar();
}
Vec2 Params::as_vec2() const { return to_vec2(node_, file_, "value"); }

void Params::allow(const std::vector<std::string>& known) const {
  auto errors = unknown_keys(known);
  if (!errors.empty()) throw errors.front();
}

std::vector<InputError> Params::unknown_keys(const std::vector<std::string>& known) const {
  std::vector<InputError> errors;
  if (!node_.IsDefined() || node_.IsNull()) return errors;
  if (!node_.IsMap()) {
    errors.emplace_back(location(), std::string("expected a mapping, found ") + type_name(node_));
    return errors;
  }
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (std::find(known.begin(), known.end(), k) != known.end()) continue;
    std::string msg = "unknown key '" + k + "'";
    const std::string near = nearest(k, known);
    if (!near.empty()) msg += "; did you mean '" + near + "'?";
    else {
      msg += "; expected one of:";
      for (const auto& c : known) msg += " " + c;
    }
    errors.emplace_back(mark_of(kv.first, file_), msg);
  }
  return errors;
}

std::string Params::dump() const {
  if (!node_.IsDefined()) return {};
  YAML::Emitter e;
  e << node_;
  return e.c_str();
}

}  // namespace demir
