// Radio frames off a socket (demir::comms::decode_prefix / decode, as zmq_radio reads them).
// The input is read as back-to-back frames the way a receiver walks one message; every frame
// found must lie inside the input and survive encode -> decode unchanged.
#include "fuzz_check.hpp"

#include <demir/comms/frame.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace {

// Small enough that the fuzzer reaches the "oversized" refusal with short inputs.
constexpr std::size_t kMaxPayload = 4096;

bool same(const demir::comms::FrameView& v, const demir::comms::Frame& f) {
  return v.kind == f.kind && v.seq == f.seq && v.time == f.time && v.from == f.from && v.to == f.to &&
         v.payload == f.payload;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);

  std::string why;
  const auto whole = demir::comms::decode(all, kMaxPayload, why);
  DEMIR_FUZZ_CHECK(whole.has_value() || !why.empty());

  std::string_view rest = all;
  std::size_t frames = 0;
  while (!rest.empty()) {
    std::size_t used = 0;
    why.clear();
    const auto v = demir::comms::decode_prefix(rest, kMaxPayload, why, used);
    if (!v) {
      DEMIR_FUZZ_CHECK(!why.empty());
      break;
    }
    DEMIR_FUZZ_CHECK(used >= demir::comms::kFrameHeaderSize && used <= rest.size());
    DEMIR_FUZZ_CHECK(!v->from.empty() && v->payload.size() <= kMaxPayload);
    // The views point into this frame's bytes, not past them.
    DEMIR_FUZZ_CHECK(v->from.data() >= rest.data() && v->payload.data() + v->payload.size() <= rest.data() + used);

    const demir::comms::Frame f{v->kind, v->seq, v->time, std::string(v->from), std::string(v->to),
                                std::string(v->payload)};
    const std::string re = demir::comms::encode(f);
    DEMIR_FUZZ_CHECK(re.size() == used);
    std::string why_again;
    const auto back = demir::comms::decode(re, kMaxPayload, why_again);
    DEMIR_FUZZ_CHECK(back.has_value() && why_again.empty());
    DEMIR_FUZZ_CHECK(same(*v, *back));
    // A single frame decoded whole is the same frame decode_prefix found.
    if (frames == 0 && used == all.size()) DEMIR_FUZZ_CHECK(whole.has_value() && same(*v, *whole));
    rest.remove_prefix(used);
    ++frames;
  }
  return 0;
}
