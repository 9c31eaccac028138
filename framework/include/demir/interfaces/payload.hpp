#pragma once
// The encoded bytes of one message, immutable and shared: every receiver's copy of a broadcast
// points at one buffer, so fanning a message out to a team of 200 copies no bytes, and the
// runner decodes the buffer once for all of them (docs/transport.md, Payloads).
#include <memory>
#include <ostream>
#include <string>
#include <string_view>

namespace demir {

class Payload {
 public:
  Payload() = default;
  Payload(std::string bytes) : bytes_(std::make_shared<const std::string>(std::move(bytes))) {}  // NOLINT: implicit
  Payload(const char* bytes) : Payload(std::string(bytes)) {}                                   // NOLINT: implicit

  [[nodiscard]] const std::string& str() const { return bytes_ ? *bytes_ : none(); }
  operator const std::string&() const { return str(); }  // NOLINT: implicit, reads like the string it was
  operator std::string_view() const { return str(); }    // NOLINT
  [[nodiscard]] std::size_t size() const { return str().size(); }
  [[nodiscard]] bool empty() const { return str().empty(); }
  [[nodiscard]] const char* data() const { return str().data(); }
  // The buffer itself: equal for the copies of one send (nullptr for an empty payload).
  [[nodiscard]] const void* buffer() const { return bytes_.get(); }

  friend bool operator==(const Payload& a, std::string_view b) { return a.str() == b; }
  friend std::ostream& operator<<(std::ostream& o, const Payload& p) { return o << p.str(); }

 private:
  static const std::string& none() {
    static const std::string empty;
    return empty;
  }
  std::shared_ptr<const std::string> bytes_;
};

}  // namespace demir
