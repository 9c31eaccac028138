#pragma once
// The "key=value;key=value" state the shipped task types' TaskExecution::save() writes
// (SavedStateWriter) and restore() reads back (SavedState). Header-only, so each plugin carries
// its own copy (no kernel ABI).
// Every getter marks its key read; ok() says the text parsed, every key asked for was there
// with a value of its kind, and no key was left unread (a state some other version wrote).
#include <charconv>
#include <map>
#include <string>
#include <string_view>

namespace demir {

class SavedState {
 public:
  explicit SavedState(std::string_view text) {
    while (!text.empty()) {
      const auto end = text.find(';');
      const std::string_view item = text.substr(0, end);
      const auto eq = item.find('=');
      if (eq == std::string_view::npos || eq == 0 || !values_.emplace(item.substr(0, eq), item.substr(eq + 1)).second)
        ok_ = false;
      if (end == std::string_view::npos) break;
      text.remove_prefix(end + 1);
    }
    ok_ = ok_ && !values_.empty();
  }

  // A finite number (0 when missing or malformed, and ok() is then false).
  double number(const std::string& key) {
    const std::string* v = take(key);
    double out = 0.0;
    if (v == nullptr) return out;
    const auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
    if (ec != std::errc() || end != v->data() + v->size() || !(out - out == 0.0)) ok_ = false, out = 0.0;
    return out;
  }
  // A count >= 0.
  long count(const std::string& key) {
    const std::string* v = take(key);
    long out = 0;
    if (v == nullptr) return out;
    const auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
    if (ec != std::errc() || end != v->data() + v->size() || out < 0) ok_ = false, out = 0;
    return out;
  }
  // 0 or 1.
  bool flag(const std::string& key) {
    const std::string* v = take(key);
    if (v != nullptr && *v != "0" && *v != "1") ok_ = false;
    return v != nullptr && *v == "1";
  }

  [[nodiscard]] bool ok() const { return ok_ && read_ == values_.size(); }

 private:
  const std::string* take(const std::string& key) {
    const auto it = values_.find(key);
    if (it == values_.end()) {
      ok_ = false;
      return nullptr;
    }
    ++read_;
    return &it->second;
  }

  std::map<std::string, std::string, std::less<>> values_;
  std::size_t read_{0};
  bool ok_{true};
};

// Writes numbers in the shortest text that reads back as the same double (std::to_chars): a
// coalition member's state goes into every status it sends, so no stream, no locale.
class SavedStateWriter {
 public:
  SavedStateWriter& number(std::string_view key, double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return put(key, std::string_view(buf, static_cast<std::size_t>(r.ptr - buf)));
  }
  SavedStateWriter& count(std::string_view key, long v) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return put(key, std::string_view(buf, static_cast<std::size_t>(r.ptr - buf)));
  }
  SavedStateWriter& flag(std::string_view key, bool v) { return put(key, v ? "1" : "0"); }
  // Hands the text over (the writer is left empty): it ends a chain of calls.
  [[nodiscard]] std::string str() { return std::move(text_); }

 private:
  SavedStateWriter& put(std::string_view key, std::string_view value) {
    if (!text_.empty()) text_ += ';';
    text_.append(key).append("=").append(value);
    return *this;
  }
  std::string text_;
};

}  // namespace demir
