// Agent messages off the network (demir::protocol::decode). Any input must be either refused with
// a reason or decoded into a message that survives encode -> decode unchanged; a crash, a
// sanitizer report, an exception or a broken round trip is a finding.
//
// Each input is decoded twice: as received, and "resealed" (its last 4 bytes replaced by the
// CRC-32 of the rest). Almost every mutation breaks the checksum, so without resealing the
// fuzzer would never get past it into the protobuf parse and the field checks behind it.
#include "fuzz_check.hpp"

#include <demir/protocol/codec.hpp>

#include <boost/crc.hpp>
#include <google/protobuf/stubs/logging.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace {

void check(std::string_view bytes) {
  const demir::protocol::Decoded d = demir::protocol::decode(bytes);
  if (!d) {
    DEMIR_FUZZ_CHECK(!d.error.empty());  // every refusal says why
    return;
  }
  const demir::protocol::Message& m = *d.message;
  DEMIR_FUZZ_CHECK(!m.sender.empty());
  DEMIR_FUZZ_CHECK(m.protocol_version == demir::protocol::kProtocolVersion);
  const demir::protocol::Decoded again = demir::protocol::decode(demir::protocol::encode(m));
  DEMIR_FUZZ_CHECK(again.message.has_value());
  DEMIR_FUZZ_CHECK(*again.message == m);
}

// The codec's trailer: CRC-32 of the protobuf bytes, 4 bytes little-endian (codec.hpp).
std::string reseal(std::string_view bytes) {
  std::string out(bytes.substr(0, bytes.size() - 4));
  boost::crc_32_type crc;
  crc.process_bytes(out.data(), out.size());
  const std::uint32_t sum = crc.checksum();
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((sum >> (8 * i)) & 0xffu));
  return out;
}

}  // namespace

// libprotobuf logs every string field with invalid UTF-8 to stderr before the parse is refused:
// hundreds of thousands of lines per minute that slow the fuzzer and hide its own report.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  google::protobuf::SetLogHandler(nullptr);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  check(bytes);
  if (size >= 4) check(reseal(bytes));
  return 0;
}
