#include <demir/comms/frame.hpp>
#include <demir/core/error.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace demir::comms {

namespace {

// Header layout (little-endian), kFrameHeaderSize bytes:
//   0 'D'  1 'R'  2 version  3 kind  4 sender length  5 receiver length  6..7 reserved (0)
//   8..15 seq (u64)  16..23 time (IEEE-754 f64)  24..27 payload length (u32)
constexpr char kMagic0 = 'D', kMagic1 = 'R';

// The wire is little-endian: on a little-endian host a field is one memcpy (the codec is on the
// radio's hot path), elsewhere it is assembled byte by byte.
constexpr bool kLittle = std::endian::native == std::endian::little;

template <class T>
void put(char* p, T v) {
  if constexpr (kLittle) {
    std::memcpy(p, &v, sizeof v);
  } else {
    for (std::size_t i = 0; i < sizeof v; ++i) p[i] = static_cast<char>((v >> (8 * i)) & 0xFF);
  }
}
template <class T>
T get(const char* p) {
  T v = 0;
  if constexpr (kLittle) {
    std::memcpy(&v, p, sizeof v);
  } else {
    for (std::size_t i = 0; i < sizeof v; ++i) v |= static_cast<T>(static_cast<unsigned char>(p[i])) << (8 * i);
  }
  return v;
}
void put_u64(char* p, std::uint64_t v) { put(p, v); }
void put_u32(char* p, std::uint32_t v) { put(p, v); }
std::uint64_t get_u64(const char* p) { return get<std::uint64_t>(p); }
std::uint32_t get_u32(const char* p) { return get<std::uint32_t>(p); }

}  // namespace

void encode(FrameKind kind, std::uint64_t seq, double time, std::string_view from, std::string_view to,
            std::string_view payload, std::string& out) {
  if (from.size() > kMaxRobotIdSize || to.size() > kMaxRobotIdSize)
    throw InputError("radio frame: robot id longer than " + std::to_string(kMaxRobotIdSize) + " bytes");
  if (payload.size() > 0xFFFFFFFFULL) throw InputError("radio frame: payload above 4 GiB");
  const std::size_t start = out.size();
  // One allocation for the whole frame; growth is geometric, so appending frames stays linear.
  const std::size_t total = kFrameHeaderSize + from.size() + to.size() + payload.size();
  if (out.capacity() < start + total) out.reserve(std::max(start + total, 2 * out.capacity()));
  char h[kFrameHeaderSize];  // appended, not resized into: resize would zero what is then overwritten
  h[0] = kMagic0;
  h[1] = kMagic1;
  h[2] = static_cast<char>(kFrameVersion);
  h[3] = static_cast<char>(kind);
  h[4] = static_cast<char>(from.size());
  h[5] = static_cast<char>(to.size());
  h[6] = h[7] = 0;
  put_u64(h + 8, seq);
  std::uint64_t t;
  static_assert(sizeof t == sizeof time);
  std::memcpy(&t, &time, sizeof t);
  put_u64(h + 16, t);
  put_u32(h + 24, static_cast<std::uint32_t>(payload.size()));
  out.append(h, kFrameHeaderSize).append(from).append(to).append(payload);
}

void encode(const Frame& f, std::string& out) { encode(f.kind, f.seq, f.time, f.from, f.to, f.payload, out); }

std::string encode(const Frame& f) {
  std::string out;
  out.reserve(kFrameHeaderSize + f.from.size() + f.to.size() + f.payload.size());
  encode(f, out);
  return out;
}

std::optional<FrameView> decode_prefix(std::string_view b, std::size_t max_payload, std::string& why,
                                       std::size_t& size) {
  if (b.size() < kFrameHeaderSize) {
    why = "truncated: " + std::to_string(b.size()) + " bytes, shorter than the " +
          std::to_string(kFrameHeaderSize) + "-byte header";
    return std::nullopt;
  }
  const char* h = b.data();
  if (h[0] != kMagic0 || h[1] != kMagic1) {
    why = "bad magic (not a demir radio frame)";
    return std::nullopt;
  }
  const auto version = static_cast<std::uint8_t>(h[2]);
  if (version != kFrameVersion) {
    why = "unknown protocol version " + std::to_string(version) + " (this build speaks " +
          std::to_string(kFrameVersion) + ")";
    return std::nullopt;
  }
  const auto kind = static_cast<std::uint8_t>(h[3]);
  if (kind < static_cast<std::uint8_t>(FrameKind::data) || kind > static_cast<std::uint8_t>(FrameKind::hello)) {
    why = "unknown frame kind " + std::to_string(kind);
    return std::nullopt;
  }
  const std::size_t from_len = static_cast<unsigned char>(h[4]);
  const std::size_t to_len = static_cast<unsigned char>(h[5]);
  const std::size_t payload_len = get_u32(h + 24);
  if (payload_len > max_payload) {
    why = "oversized: payload of " + std::to_string(payload_len) + " bytes above the limit of " +
          std::to_string(max_payload);
    return std::nullopt;
  }
  const std::size_t want = kFrameHeaderSize + from_len + to_len + payload_len;
  if (b.size() < want) {
    why = "truncated: " + std::to_string(b.size()) + " bytes where the header announces " + std::to_string(want);
    return std::nullopt;
  }
  if (from_len == 0) {
    why = "empty sender id";
    return std::nullopt;
  }
  FrameView f;
  f.kind = static_cast<FrameKind>(kind);
  f.seq = get_u64(h + 8);
  const std::uint64_t t = get_u64(h + 16);
  std::memcpy(&f.time, &t, sizeof t);
  if (!std::isfinite(f.time) || f.time < 0.0) {
    why = "time is not a finite, non-negative number of seconds";
    return std::nullopt;
  }
  const char* p = h + kFrameHeaderSize;
  f.from = std::string_view(p, from_len);
  f.to = std::string_view(p + from_len, to_len);
  f.payload = std::string_view(p + from_len + to_len, payload_len);
  size = want;
  return f;
}

std::optional<Frame> decode(std::string_view b, std::size_t max_payload, std::string& why) {
  std::size_t size = 0;
  const auto v = decode_prefix(b, max_payload, why, size);
  if (!v) return std::nullopt;
  if (size != b.size()) {
    why = "trailing bytes: " + std::to_string(b.size()) + " bytes where the header announces " + std::to_string(size);
    return std::nullopt;
  }
  return Frame{v->kind, v->seq, v->time, std::string(v->from), std::string(v->to), std::string(v->payload)};
}

}  // namespace demir::comms
