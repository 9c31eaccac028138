// Writes the seed corpora of fuzz_protocol and fuzz_frame: one valid encoding of every agent
// message type, and radio frames of every kind (alone and back to back). Run by scripts/fuzz.sh;
// the files in tests/fuzz/corpus/ were written by it.
//   fuzz_seed_corpus protocol DIR | fuzz_seed_corpus frame DIR
#include <demir/comms/frame.hpp>
#include <demir/protocol/codec.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace demir::protocol;

Message make(Body body, std::uint64_t seq) {
  Message m;
  m.sender = "r1";
  m.seq = seq;
  m.time = 12.5;
  m.body = std::move(body);
  return m;
}

std::vector<Message> one_of_each() {
  Status st{1.5, -2.0, 0.3, "t2", true, {}, {"t0"}};
  st.tasks.push_back({"t2", 1, 40.0, std::numeric_limits<double>::infinity(), 2, {"r1", "r3"}});
  st.tasks.push_back({"t3", 0, 0.0, 7.5, 1, {}});
  return {make(Announce{"t1", 3, 2, 4.25, {"r1"}, 0.5}, 1),
          make(Bid{"t1", 3, "r2", 6.0, true}, 2),
          make(Award{"t1", 3, {"r1", "r2"}, 6.0, 2}, 3),
          make(Reply{"t1", 3, "r1", false, "busy"}, 4),
          make(Cancel{"t1", 3, "same-task conflict"}, 5),
          make(Ready{"t1", "r1"}, 6),
          make(Start{"t1", {"r1", "r2"}}, 7),
          make(Stop{"t1", {"r1", "r2"}, "member lost"}, 8),
          make(Achieved{"t1", {"r1", "r2"}}, 9),
          make(Failed{"t1", {"r1"}, "object lost"}, 10),
          make(ReqnoChange{"t1", 3, 2}, 11),
          make(Yield{"t1", "t4"}, 12),
          make(st, 13)};
}

void write(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

void protocol(const fs::path& dir) {
  for (const auto& m : one_of_each()) write(dir / (std::string(type_name(m.body)) + ".bin"), encode(m));
}

void frame(const fs::path& dir) {
  using demir::comms::Frame;
  using demir::comms::FrameKind;
  const std::string announce = encode(one_of_each().front());
  const Frame data{FrameKind::data, 0, 1.25, "r1", "", announce};
  const Frame delivery{FrameKind::delivery, 41, 3.5, "r2", "r1", "payload"};
  const Frame hello{FrameKind::hello, 0, 0.0, "r3", "", ""};
  write(dir / "data.bin", demir::comms::encode(data));
  write(dir / "delivery.bin", demir::comms::encode(delivery));
  write(dir / "hello.bin", demir::comms::encode(hello));
  std::string batch;
  for (const Frame& f : {data, delivery, hello}) demir::comms::encode(f, batch);
  write(dir / "batch.bin", batch);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string usage = "usage: fuzz_seed_corpus protocol|frame DIR\n";
  if (argc != 3) {
    std::fputs(usage.c_str(), stderr);
    return 2;
  }
  const std::string what = argv[1];
  const fs::path dir = argv[2];
  try {
    fs::create_directories(dir);
    if (what == "protocol") {
      protocol(dir);
    } else if (what == "frame") {
      frame(dir);
    } else {
      std::fputs(usage.c_str(), stderr);
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_seed_corpus: %s\n", e.what());
    return 1;
  }
  return 0;
}
